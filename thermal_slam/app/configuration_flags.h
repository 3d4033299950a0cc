#ifndef THERMAL_SLAM_THERMAL_SLAM_APP_CONFIGURATION_FLAGS_H_
#define THERMAL_SLAM_THERMAL_SLAM_APP_CONFIGURATION_FLAGS_H_

#include "absl/status/statusor.h"
#include "gflags/gflags.h"
#include "proto/thermal_slam_options.pb.h"

DECLARE_string(configuration_directory);
DECLARE_string(configuration_basename);

namespace thermal_slam {
namespace app {

// Loads the robot's options from --configuration_directory and
// --configuration_basename (the shipped configuration_files/ are searched
// second) and validates them (ValidateThermalSlamOptions): an error names the
// file, the key path, the value and what is allowed.
absl::StatusOr<proto::ThermalSlamOptions> LoadOptionsFromFlags();

}  // namespace app
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_APP_CONFIGURATION_FLAGS_H_
