#include "thermal_slam/monitor/surface_points.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace thermal_slam {
namespace monitor {
namespace {

// A stored normal must be unit within this tolerance (it is written
// normalised; anything else is damage).
constexpr double kNormalTolerance = 1e-2;

}  // namespace

absl::StatusOr<std::vector<SurfacePoint>> SurfacePointsFromThermalMap(
    const proto::ThermalMapState& map, const std::string& source_name) {
  if (map.xyz_size() % 3 != 0) {
    return absl::InvalidArgumentError(
        absl::StrCat(source_name, ": thermal_map.xyz has ", map.xyz_size(),
                     " values, expected 3 per point"));
  }
  const int n = map.xyz_size() / 3;
  const auto check = [&](const char* column, int size,
                         int per_point) -> absl::Status {
    if (size != n * per_point) {
      return absl::InvalidArgumentError(
          absl::StrCat(source_name, ": thermal_map.", column, " has ", size,
                       " values, expected ", n * per_point, " (", per_point,
                       " for each of ", n, " points)"));
    }
    return absl::OkStatus();
  };
  for (const absl::Status& status :
       {check("normal_xy", map.normal_xy_size(), 2),
        check("temperature", map.temperature_size(), 1),
        check("standard_deviation", map.standard_deviation_size(), 1),
        check("num_views", map.num_views_size(), 1)}) {
    if (!status.ok()) return status;
  }
  std::vector<SurfacePoint> points;
  points.reserve(n);
  for (int i = 0; i < n; ++i) {
    SurfacePoint p;
    p.position =
        Eigen::Vector3d(map.xyz(3 * i), map.xyz(3 * i + 1), map.xyz(3 * i + 2));
    p.normal = Eigen::Vector2d(map.normal_xy(2 * i), map.normal_xy(2 * i + 1));
    p.temperature = map.temperature(i);
    p.standard_deviation = map.standard_deviation(i);
    p.num_views = map.num_views(i);
    if (map.first_time_ns_size() == n && map.last_time_ns_size() == n) {
      p.first_time = common::FromNanoseconds(map.first_time_ns(i));
      p.last_time = common::FromNanoseconds(map.last_time_ns(i));
    }
    if (!p.position.allFinite() || !std::isfinite(p.temperature) ||
        !std::isfinite(p.standard_deviation) || p.standard_deviation < 0.f) {
      return absl::InvalidArgumentError(absl::StrCat(
          source_name, ": thermal_map point ", i,
          " has a non-finite position, temperature or standard deviation"));
    }
    if (!p.normal.allFinite() ||
        std::abs(p.normal.norm() - 1.) > kNormalTolerance) {
      return absl::InvalidArgumentError(absl::StrCat(
          source_name, ": thermal_map point ", i, " has normal (", p.normal.x(),
          ", ", p.normal.y(), "), expected a unit vector"));
    }
    if (p.num_views < 0) {
      return absl::InvalidArgumentError(
          absl::StrCat(source_name, ": thermal_map point ", i,
                       " has num_views ", p.num_views, ", expected >= 0"));
    }
    p.normal.normalize();
    points.push_back(p);
  }
  return points;
}

std::vector<SurfacePoint> TransformSurfacePoints(
    const std::vector<SurfacePoint>& points, const common::Rigid2d& transform) {
  std::vector<SurfacePoint> moved = points;
  for (SurfacePoint& p : moved) {
    const Eigen::Vector2d xy = transform * p.position.head<2>();
    p.position.head<2>() = xy;
    p.normal = transform.rotation() * p.normal;
  }
  return moved;
}

registration::WallCloud ToWallCloud(const std::vector<SurfacePoint>& points) {
  registration::WallCloud cloud;
  cloud.points.reserve(points.size());
  cloud.normals.reserve(points.size());
  for (const SurfacePoint& p : points) {
    cloud.points.push_back(p.position.head<2>());
    cloud.normals.push_back(p.normal);
  }
  return cloud;
}

}  // namespace monitor
}  // namespace thermal_slam
