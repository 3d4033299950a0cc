#ifndef THERMAL_SLAM_SENSOR_SENSOR_OPTIONS_VALIDATION_H_
#define THERMAL_SLAM_SENSOR_SENSOR_OPTIONS_VALIDATION_H_

#include <string>

#include "absl/status/status.h"
#include "proto/sensor_options.pb.h"
#include "proto/transform.pb.h"

namespace thermal_slam {
namespace sensor {

// OK if 'transform' has a finite translation and a unit rotation quaternion
// (within 1e-3: it is used as given, a longer one would scale the points);
// otherwise InvalidArgument naming 'key'.
absl::Status ValidateRigid3dOptions(const proto::Rigid3d& transform,
                                    const std::string& key);

// The robot's sensor setup, checked once before anything is built: laser
// ranges (0 <= min_range < max_range, finite), finite heights >= 0 (the
// ceiling above the laser when both are given), the IMU's and the camera's
// extrinsics, and, when there is a thermal camera, its encoding and Lua
// intrinsics. InvalidArgument naming "sensors.<key path>", the value and what
// is allowed.
absl::Status ValidateSensorSetupOptions(
    const proto::SensorSetupOptions& options);

}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_SENSOR_OPTIONS_VALIDATION_H_
