#include "thermal_slam/thermal/thermal_map.h"

#include <algorithm>
#include <cmath>

namespace thermal_slam {
namespace thermal {

ThermalMap::ThermalMap(const proto::ThermalMapOptions& options)
    : options_(options) {}

void ThermalMap::AddCloud(const ThermalCloud& cloud,
                          const common::Rigid3d& map_from_node,
                          const double offset) {
  const int64_t cloud_index = num_clouds_++;
  const Eigen::Matrix3d rotation = map_from_node.rotation().matrix();
  const Eigen::Vector3d translation = map_from_node.translation();
  const Eigen::Vector2f camera =
      (map_from_node * cloud.camera_position.cast<double>())
          .head<2>()
          .cast<float>();
  const double inverse_voxel = 1. / options_.voxel_size();
  const double reference_range = options_.reference_range();
  for (const ThermalPoint& point : cloud.points) {
    const Eigen::Vector3d p =
        rotation * point.position.cast<double>() + translation;
    const Key key = VoxelIndex(p, inverse_voxel);
    Voxel& voxel = voxels_[key];
    const double r = point.range / reference_range;
    const double w = std::cos(point.incidence) / (1. + r * r);
    if (!(w > 0.)) continue;
    // West's weighted incremental mean and variance.
    const double new_weight = voxel.weight + w;
    const double delta = point.temperature - offset - voxel.mean;
    const double r_delta = delta * w / new_weight;
    voxel.mean += r_delta;
    voxel.m2 += voxel.weight * delta * r_delta;
    voxel.weight = new_weight;
    voxel.weighted_position += w * p;
    voxel.weighted_normal +=
        w * (rotation.topLeftCorner<2, 2>() * point.normal.cast<double>());
    if (voxel.last_cloud != cloud_index) {
      voxel.last_cloud = cloud_index;
      ++voxel.num_views;
      voxel.first_time = std::min(voxel.first_time, cloud.image_time);
      voxel.last_time = std::max(voxel.last_time, cloud.image_time);
      voxel.camera_min = voxel.camera_min.cwiseMin(camera);
      voxel.camera_max = voxel.camera_max.cwiseMax(camera);
    }
  }
}

std::vector<ThermalMapPoint> ThermalMap::ExtractPoints() const {
  std::vector<std::pair<Key, const Voxel*>> sorted;
  sorted.reserve(voxels_.size());
  for (const auto& [key, voxel] : voxels_) {
    if (voxel.weight > 0. && voxel.num_views >= options_.min_views()) {
      sorted.emplace_back(key, &voxel);
    }
  }
  std::sort(sorted.begin(), sorted.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<ThermalMapPoint> points;
  points.reserve(sorted.size());
  for (const auto& [key, voxel] : sorted) {
    ThermalMapPoint point;
    point.position = (voxel->weighted_position / voxel->weight).cast<float>();
    const Eigen::Vector2d n = voxel->weighted_normal;
    point.normal = Eigen::Vector2f::Zero();
    if (n.norm() > 0.) point.normal = n.normalized().cast<float>();
    point.temperature = static_cast<float>(voxel->mean);
    point.standard_deviation =
        static_cast<float>(std::sqrt(std::max(0., voxel->m2 / voxel->weight)));
    point.num_views = voxel->num_views;
    point.first_time = voxel->first_time;
    point.last_time = voxel->last_time;
    point.viewpoint_baseline = (voxel->camera_max - voxel->camera_min).norm();
    points.push_back(point);
  }
  return points;
}

}  // namespace thermal
}  // namespace thermal_slam
