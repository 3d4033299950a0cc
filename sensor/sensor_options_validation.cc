#include "sensor/sensor_options_validation.h"

#include <cmath>
#include <string>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/options_checks.h"
#include "sensor/camera_model.h"
#include "sensor/thermal_decoding.h"

namespace thermal_slam {
namespace sensor {
namespace {

// Tolerance on the norm of a rotation quaternion given in Lua.
constexpr double kQuaternionNormTolerance = 1e-3;
// A camera's latency is tens of milliseconds; more than a second is a unit
// mistake (milliseconds given as seconds) or another clock.
constexpr double kMaxCameraTimeOffsetS = 1.;

absl::Status NonNegativeFinite(const std::string& key, const double value) {
  return common::CheckFinite(key, {{"", value}}, /*positive=*/false);
}

}  // namespace

absl::Status ValidateRigid3dOptions(const proto::Rigid3d& transform,
                                    const std::string& key) {
  const proto::Vector3d& t = transform.translation();
  if (!std::isfinite(t.x()) || !std::isfinite(t.y()) || !std::isfinite(t.z())) {
    return absl::InvalidArgumentError(
        absl::StrCat(key, ".translation: expected finite x, y, z, got (", t.x(),
                     ", ", t.y(), ", ", t.z(), ")"));
  }
  const proto::Quaterniond& q = transform.rotation();
  const double norm =
      std::sqrt(q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  if (!(std::abs(norm - 1.) <= kQuaternionNormTolerance)) {
    return absl::InvalidArgumentError(
        absl::StrCat(key, ".rotation: expected a unit quaternion (norm 1 +- ",
                     kQuaternionNormTolerance, "), got w=", q.w(), " x=", q.x(),
                     " y=", q.y(), " z=", q.z(), " (norm ", norm, ")"));
  }
  return absl::OkStatus();
}

absl::Status ValidateSensorSetupOptions(
    const proto::SensorSetupOptions& options) {
  const proto::LaserOptions& laser = options.laser();
  if (absl::Status status =
          NonNegativeFinite("sensors.laser.min_range", laser.min_range());
      !status.ok()) {
    return status;
  }
  if (!(laser.max_range() > laser.min_range()) ||
      !std::isfinite(laser.max_range())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "sensors.laser.max_range: expected a finite number of metres > "
        "sensors.laser.min_range (",
        laser.min_range(), "), got ", laser.max_range()));
  }
  if (absl::Status status =
          NonNegativeFinite("sensors.laser.no_return_code_tolerance",
                            laser.no_return_code_tolerance());
      !status.ok()) {
    return status;
  }
  for (int i = 0; i < laser.no_return_codes_size(); ++i) {
    const double code = laser.no_return_codes(i);
    if (!(code > 0.) || !std::isfinite(code)) {
      return absl::InvalidArgumentError(
          absl::StrCat("sensors.laser.no_return_codes[", i + 1,
                       "]: expected a finite range in metres > 0, got ", code));
    }
  }
  for (const auto& [key, value] :
       {std::pair<const char*, double>{"sensors.laser_height_above_floor",
                                       options.laser_height_above_floor()},
        std::pair<const char*, double>{"sensors.floor_to_ceiling_height",
                                       options.floor_to_ceiling_height()}}) {
    if (absl::Status status = NonNegativeFinite(key, value); !status.ok()) {
      return status;
    }
  }
  if (options.floor_to_ceiling_height() > 0. &&
      !(options.floor_to_ceiling_height() >
        options.laser_height_above_floor())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "sensors.floor_to_ceiling_height: expected 0 (unknown) or more than "
        "sensors.laser_height_above_floor (",
        options.laser_height_above_floor(), " m), got ",
        options.floor_to_ceiling_height()));
  }
  if (absl::Status status = ValidateRigid3dOptions(
          options.imu().laser_from_imu(), "sensors.imu.laser_from_imu");
      !status.ok()) {
    return status;
  }
  const proto::ThermalCameraOptions& camera = options.thermal_camera();
  if (absl::Status status =
          ValidateRigid3dOptions(camera.laser_from_camera(),
                                 "sensors.thermal_camera.laser_from_camera");
      !status.ok()) {
    return status;
  }
  if (!(std::abs(camera.time_offset()) <= kMaxCameraTimeOffsetS)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "sensors.thermal_camera.time_offset: expected seconds within [-",
        kMaxCameraTimeOffsetS, ", ", kMaxCameraTimeOffsetS,
        "] (added to "
        "the image stamps), got ",
        camera.time_offset()));
  }
  if (camera.image_topic().empty()) return absl::OkStatus();
  if (absl::Status status = CheckThermalEncodingOptions(camera.encoding());
      !status.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("sensors.thermal_camera.encoding: ", status.message()));
  }
  if (camera.has_intrinsics()) {
    const absl::StatusOr<CameraCalibration> calibration =
        CameraCalibrationFromOptions(camera.intrinsics(), "thermal_camera");
    if (!calibration.ok()) {
      // The message starts with "intrinsics...".
      return absl::InvalidArgumentError(absl::StrCat(
          "sensors.thermal_camera.", calibration.status().message()));
    }
  }
  return absl::OkStatus();
}

}  // namespace sensor
}  // namespace thermal_slam
