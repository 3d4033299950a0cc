#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_MAP_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_MAP_H_

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "Eigen/Core"
#include "absl/container/flat_hash_map.h"
#include "common/rigid_transform.h"
#include "common/time.h"
#include "proto/thermal_options.pb.h"
#include "thermal_slam/thermal/thermal_cloud.h"

namespace thermal_slam {
namespace thermal {

// One fused surface element of the thermal map (map frame).
struct ThermalMapPoint {
  Eigen::Vector3f position;  // weighted mean of the samples
  Eigen::Vector2f normal;    // horizontal, unit
  float temperature;         // weighted mean (degC)
  float standard_deviation;  // weighted, over all samples (degC)
  int32_t num_views;         // thermal clouds (views) that saw it
  // Stamps of the first and last view.
  common::Time first_time;
  common::Time last_time;
  // Diagonal of the box around the camera positions (xy) of its views (m).
  float viewpoint_baseline;
};

// The index of the voxel holding 'position' (map frame), 'inverse_voxel_size'
// = 1 / ThermalMapOptions::voxel_size: the one arithmetic for every user of
// the map's voxels.
inline std::array<int32_t, 3> VoxelIndex(const Eigen::Vector3d& position,
                                         const double inverse_voxel_size) {
  return {static_cast<int32_t>(std::floor(position.x() * inverse_voxel_size)),
          static_cast<int32_t>(std::floor(position.y() * inverse_voxel_size)),
          static_cast<int32_t>(std::floor(position.z() * inverse_voxel_size))};
}

// Fuses the thermal clouds of the nodes, placed with their (optimised) poses,
// into a voxel grid on the walls: per voxel a weighted mean temperature and
// variance (West 1979, weighted incremental), the number of views, the time
// span and the spread of the camera positions. A sample weighs
// cos(incidence) / (1 + (range / reference_range)^2): near, frontal views are
// sharper (smaller pixel footprint, less mixing with neighbours).
class ThermalMap {
 public:
  explicit ThermalMap(const proto::ThermalMapOptions& options);

  // 'offset' (degC) is subtracted from the cloud's temperatures (the frame's
  // offset, FrameOffsetEstimator).
  void AddCloud(const ThermalCloud& cloud, const common::Rigid3d& map_from_node,
                double offset = 0.);

  // Voxels with at least min_views views, ordered by voxel index.
  std::vector<ThermalMapPoint> ExtractPoints() const;

  size_t num_voxels() const { return voxels_.size(); }

 private:
  struct Voxel {
    Eigen::Vector3d weighted_position = Eigen::Vector3d::Zero();
    Eigen::Vector2d weighted_normal = Eigen::Vector2d::Zero();
    double weight = 0.;
    double mean = 0.;
    double m2 = 0.;  // weighted sum of squared deviations
    int32_t num_views = 0;
    int64_t last_cloud = -1;
    common::Time first_time = common::Time::max();
    common::Time last_time = common::Time::min();
    Eigen::Vector2f camera_min =
        Eigen::Vector2f::Constant(std::numeric_limits<float>::max());
    Eigen::Vector2f camera_max =
        Eigen::Vector2f::Constant(std::numeric_limits<float>::lowest());
  };
  using Key = std::array<int32_t, 3>;

  const proto::ThermalMapOptions options_;
  absl::flat_hash_map<Key, Voxel> voxels_;
  int64_t num_clouds_ = 0;
};

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_MAP_H_
