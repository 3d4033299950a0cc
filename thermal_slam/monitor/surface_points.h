#ifndef THERMAL_SLAM_THERMAL_SLAM_MONITOR_SURFACE_POINTS_H_
#define THERMAL_SLAM_THERMAL_SLAM_MONITOR_SURFACE_POINTS_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/rigid_transform.h"
#include "common/time.h"
#include "proto/state.pb.h"
#include "thermal_slam/registration/wall_cloud.h"

namespace thermal_slam {
namespace monitor {

// A fused wall point of a session's thermal map (state file thermal_map
// record), in the session's map frame or, once moved, the site frame.
struct SurfacePoint {
  Eigen::Vector3d position;
  Eigen::Vector2d normal;  // horizontal, unit
  float temperature;       // degC
  float standard_deviation;
  int32_t num_views;
  // Stamps of the first and last view (unset in a state without them): the
  // time a probe's drift is fitted at.
  common::Time first_time{};
  common::Time last_time{};
};

// The points of a ThermalMapState; InvalidArgument naming 'source_name', the
// column and the point index for columns of inconsistent length, non-finite
// values, a zero normal or a negative view count.
absl::StatusOr<std::vector<SurfacePoint>> SurfacePointsFromThermalMap(
    const proto::ThermalMapState& thermal_map, const std::string& source_name);

// Positions and normals rotated/translated in the plane (z unchanged).
std::vector<SurfacePoint> TransformSurfacePoints(
    const std::vector<SurfacePoint>& points, const common::Rigid2d& transform);

// x, y and normals, for registration.
registration::WallCloud ToWallCloud(const std::vector<SurfacePoint>& points);

}  // namespace monitor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_MONITOR_SURFACE_POINTS_H_
