#ifndef THERMAL_SLAM_THERMAL_SLAM_APP_OPTIONS_VALIDATION_H_
#define THERMAL_SLAM_THERMAL_SLAM_APP_OPTIONS_VALIDATION_H_

#include "absl/status/status.h"
#include "proto/thermal_slam_options.pb.h"

namespace thermal_slam {
namespace app {

// The one validation pass over a loaded robot configuration, before anything
// is built: what the map builder uses (mapping::ValidateMapBuilderOptions:
// "sensors.", "trajectory_builder.", "pose_graph.") and the thermal plugin's
// options ("thermal."). InvalidArgument naming the full Lua key path, the
// value and what is allowed, e.g. "trajectory_builder.submaps.num_range_data:
// expected >= 1, got 0".
absl::Status ValidateThermalSlamOptions(
    const proto::ThermalSlamOptions& options);

}  // namespace app
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_APP_OPTIONS_VALIDATION_H_
