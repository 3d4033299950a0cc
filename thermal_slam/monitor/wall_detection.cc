#include "thermal_slam/monitor/wall_detection.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "Eigen/Eigenvalues"
#include "absl/strings/str_cat.h"
#include "common/math.h"

namespace thermal_slam {
namespace monitor {
namespace {

// Percentiles of the z of a wall's points that give its bottom and top (robust
// to a few stray points above or below).
constexpr double kBottomPercentile = 0.02;
constexpr double kTopPercentile = 0.98;

double Percentile(std::vector<double> values, double fraction) {
  const size_t index = static_cast<size_t>(
      std::lround(fraction * static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + index, values.end());
  return values[index];
}

double NormalAngle(const Eigen::Vector2d& n) {
  return std::atan2(n.y(), n.x());
}

// Points compatible with the line (unit normal n, offset d = n . p).
std::vector<int> Collect(const registration::WallCloud& cloud,
                         const std::vector<bool>& assigned,
                         const Eigen::Vector2d& n, double d,
                         double max_distance, double min_cosine) {
  std::vector<int> members;
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (assigned[i]) continue;
    if (cloud.normals[i].dot(n) < min_cosine) continue;
    if (std::abs(n.dot(cloud.points[i]) - d) > max_distance) continue;
    members.push_back(static_cast<int>(i));
  }
  return members;
}

// Total least squares line through the members: the normal is the principal
// axis of least spread, oriented like 'reference'.
void FitLine(const registration::WallCloud& cloud,
             const std::vector<int>& members, const Eigen::Vector2d& reference,
             Eigen::Vector2d* n, double* d) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int i : members) mean += cloud.points[i];
  mean /= static_cast<double>(members.size());
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (int i : members) {
    const Eigen::Vector2d q = cloud.points[i] - mean;
    covariance += q * q.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
  Eigen::Vector2d normal = solver.eigenvectors().col(0);  // smallest
  if (normal.dot(reference) < 0.) normal = -normal;
  *n = normal;
  *d = normal.dot(mean);
}

}  // namespace

absl::Status ValidateMeasurementGridOptions(
    const proto::MonitorMeasurementGridOptions& o) {
  const std::pair<const char*, double> positive[] = {
      {"detection_voxel_size", o.detection_voxel_size()},
      {"angle_bin_degrees", o.angle_bin_degrees()},
      {"offset_bin", o.offset_bin()},
      {"line_inlier_distance", o.line_inlier_distance()},
      {"max_normal_angle_degrees", o.max_normal_angle_degrees()},
      {"max_gap", o.max_gap()},
      {"min_wall_length", o.min_wall_length()},
      {"spacing", o.spacing()},
      {"coverage_distance", o.coverage_distance()}};
  for (const auto& [key, value] : positive) {
    if (!(value > 0.) || !std::isfinite(value)) {
      return absl::InvalidArgumentError(
          absl::StrCat("measurement_grid.", key,
                       ": expected a finite number > 0, got ", value));
    }
  }
  if (!(o.min_wall_height() >= 0.) || !std::isfinite(o.min_wall_height())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "measurement_grid.min_wall_height: expected a finite number >= 0, got ",
        o.min_wall_height()));
  }
  if (!(o.coverage_margin() >= 0.)) {
    return absl::InvalidArgumentError(
        absl::StrCat("measurement_grid.coverage_margin: expected >= 0, got ",
                     o.coverage_margin()));
  }
  if (o.min_wall_points() < 2) {
    return absl::InvalidArgumentError(
        absl::StrCat("measurement_grid.min_wall_points: expected >= 2, got ",
                     o.min_wall_points()));
  }
  return absl::OkStatus();
}

std::vector<WallFace> DetectWalls(
    const std::vector<SurfacePoint>& points,
    const proto::MonitorMeasurementGridOptions& options) {
  const registration::WallCloud cloud = registration::ThinWallCloud(
      ToWallCloud(points), options.detection_voxel_size());
  const double angle_bin = common::DegToRad(options.angle_bin_degrees());
  const double min_cosine =
      std::cos(common::DegToRad(options.max_normal_angle_degrees()));
  std::vector<bool> assigned(cloud.size(), false);
  std::vector<WallFace> walls;
  while (true) {
    // The most populated (angle, offset) bin of the unassigned points.
    std::map<std::pair<int64_t, int64_t>, std::vector<int>> bins;
    for (size_t i = 0; i < cloud.size(); ++i) {
      if (assigned[i]) continue;
      const Eigen::Vector2d& n = cloud.normals[i];
      bins[{static_cast<int64_t>(std::floor(NormalAngle(n) / angle_bin)),
            static_cast<int64_t>(
                std::floor(n.dot(cloud.points[i]) / options.offset_bin()))}]
          .push_back(static_cast<int>(i));
    }
    const std::vector<int>* best = nullptr;
    for (const auto& [key, members] : bins) {
      if (best == nullptr || members.size() > best->size()) best = &members;
    }
    if (best == nullptr ||
        static_cast<int>(best->size()) < options.min_wall_points()) {
      break;
    }
    Eigen::Vector2d n = Eigen::Vector2d::Zero();
    for (int i : *best) n += cloud.normals[i];
    n.normalize();
    double d = 0.;
    for (int i : *best) d += n.dot(cloud.points[i]);
    d /= static_cast<double>(best->size());
    std::vector<int> members = *best;
    // Two refits: collect, fit the line, collect again.
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<int> collected = Collect(
          cloud, assigned, n, d, options.line_inlier_distance(), min_cosine);
      if (collected.size() < 2) break;
      members = std::move(collected);
      FitLine(cloud, members, n, &n, &d);
    }
    for (int i : *best) assigned[i] = true;
    for (int i : members) assigned[i] = true;

    // Along the line, normal to the left: t = (n.y, -n.x).
    const Eigen::Vector2d t(n.y(), -n.x());
    std::vector<std::pair<double, int>> along;
    for (int i : members) along.emplace_back(t.dot(cloud.points[i]), i);
    std::sort(along.begin(), along.end());
    size_t begin = 0;
    for (size_t k = 1; k <= along.size(); ++k) {
      if (k < along.size() &&
          along[k].first - along[k - 1].first <= options.max_gap()) {
        continue;
      }
      const double s0 = along[begin].first;
      const double s1 = along[k - 1].first;
      const int count = static_cast<int>(k - begin);
      if (s1 - s0 >= options.min_wall_length() &&
          count >= options.min_wall_points()) {
        WallFace wall;
        wall.normal = n;
        // Extend by half a thinning cell: the thinned points are cell means.
        const double half_cell = 0.5 * options.detection_voxel_size();
        wall.start = d * n + (s0 - half_cell) * t;
        wall.end = d * n + (s1 + half_cell) * t;
        std::vector<double> z;
        for (const SurfacePoint& p : points) {
          const Eigen::Vector2d xy = p.position.head<2>();
          const double s = t.dot(xy);
          if (s < s0 - half_cell || s > s1 + half_cell) continue;
          if (std::abs(n.dot(xy) - d) > options.line_inlier_distance()) {
            continue;
          }
          if (p.normal.dot(n) < min_cosine) continue;
          z.push_back(p.position.z());
        }
        if (!z.empty()) {
          wall.floor_z = Percentile(z, kBottomPercentile);
          wall.height = Percentile(z, kTopPercentile) - wall.floor_z;
          if (wall.height >= options.min_wall_height()) {
            walls.push_back(wall);
          }
        }
      }
      begin = k;
    }
  }
  return walls;
}

std::vector<GridPoint> LayMeasurementGrid(const WallFace& wall,
                                          const double spacing) {
  std::vector<GridPoint> grid;
  const int num_u = static_cast<int>(std::floor(wall.length() / spacing));
  const int num_v = static_cast<int>(std::floor(wall.height / spacing));
  const Eigen::Vector2d t = wall.direction();
  // Centre the grid on the wall so the leftover is split between both ends.
  const double u0 = 0.5 * (wall.length() - num_u * spacing);
  const double v0 = 0.5 * (wall.height - num_v * spacing);
  for (int j = 0; j < num_v; ++j) {
    for (int i = 0; i < num_u; ++i) {
      GridPoint point;
      point.u = u0 + (i + 0.5) * spacing;
      point.v = v0 + (j + 0.5) * spacing;
      const Eigen::Vector2d xy = wall.start + point.u * t;
      point.position = Eigen::Vector3d(xy.x(), xy.y(), wall.floor_z + point.v);
      grid.push_back(point);
    }
  }
  return grid;
}

bool IsCovered(const SurfacePoint& point, const std::vector<WallFace>& walls,
               const proto::MonitorMeasurementGridOptions& options) {
  const double min_cosine =
      std::cos(common::DegToRad(options.max_normal_angle_degrees()));
  const Eigen::Vector2d xy = point.position.head<2>();
  for (const WallFace& wall : walls) {
    if (point.normal.dot(wall.normal) < min_cosine) continue;
    const Eigen::Vector2d offset = xy - wall.start;
    if (std::abs(offset.dot(wall.normal)) > options.coverage_distance()) {
      continue;
    }
    const double s = offset.dot(wall.direction());
    if (s < -options.coverage_margin() ||
        s > wall.length() + options.coverage_margin()) {
      continue;
    }
    return true;
  }
  return false;
}

}  // namespace monitor
}  // namespace thermal_slam
