#include "thermal_slam/live/internal/message_checks.h"

#include <cmath>
#include <string>
#include <variant>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "common/time.h"

namespace thermal_slam {
namespace live {
namespace {

// The type a sensor's messages must have, by topic.
enum class Kind { kLaser, kImu, kOdometry, kImage, kCameraInfo };

const char* KindName(const Kind kind) {
  switch (kind) {
    case Kind::kLaser:
      return "sensor::LaserScan";
    case Kind::kImu:
      return "sensor::ImuData";
    case Kind::kOdometry:
      return "sensor::OdometryData";
    case Kind::kImage:
      return "sensor::ThermalImage";
    case Kind::kCameraInfo:
      return "sensor::CameraCalibration";
  }
  return "?";
}

Kind KindOf(const sensor::SensorData& data) {
  switch (data.index()) {
    case 0:
      return Kind::kLaser;
    case 1:
      return Kind::kImu;
    case 2:
      return Kind::kImage;
    case 3:
      return Kind::kCameraInfo;
    default:
      return Kind::kOdometry;
  }
}

bool Finite(const Eigen::Vector3d& v) { return v.allFinite(); }
bool Finite(const common::Rigid3d& pose) {
  return pose.translation().allFinite() && pose.rotation().coeffs().allFinite();
}

}  // namespace

MessageChecker::MessageChecker(const proto::SensorSetupOptions& sensors)
    : sensors_(sensors) {
  static_assert(
      std::is_same_v<std::variant_alternative_t<0, sensor::SensorData>,
                     sensor::LaserScan> &&
      std::is_same_v<std::variant_alternative_t<4, sensor::SensorData>,
                     sensor::OdometryData>);
  const proto::ThermalCameraOptions& camera = sensors.thermal_camera();
  if (camera.has_intrinsics() && camera.intrinsics().width() > 0 &&
      camera.intrinsics().height() > 0) {
    camera_size_ =
        Size{camera.intrinsics().width(), camera.intrinsics().height()};
  }
}

absl::Status MessageChecker::Check(const sensor::SensorMessage& message) {
  const std::string& id = message.sensor_id;
  const proto::ThermalCameraOptions& camera = sensors_.thermal_camera();
  std::optional<Kind> expected;
  if (id.empty()) {
  } else if (id == sensors_.laser().topic()) {
    expected = Kind::kLaser;
  } else if (id == sensors_.imu().topic()) {
    expected = Kind::kImu;
  } else if (id == sensors_.odometry().topic()) {
    expected = Kind::kOdometry;
  } else if (id == camera.image_topic()) {
    expected = Kind::kImage;
  } else if (id == camera.camera_info_topic()) {
    expected = Kind::kCameraInfo;
  }
  const std::string what = absl::StrCat(
      "message on '", id, "' at ", common::ToString(sensor::GetTime(message)));
  if (!expected.has_value()) {
    std::vector<std::string> known;
    for (const std::string& topic :
         {sensors_.laser().topic(), sensors_.imu().topic(),
          sensors_.odometry().topic(), camera.image_topic(),
          camera.camera_info_topic()}) {
      if (!topic.empty()) known.push_back(absl::StrCat("'", topic, "'"));
    }
    return absl::InvalidArgumentError(
        absl::StrCat(what, ": unknown sensor id (the sensor setup has ",
                     absl::StrJoin(known, ", "), ")"));
  }
  if (KindOf(message.data) != *expected) {
    return absl::InvalidArgumentError(
        absl::StrCat(what, ": expected ", KindName(*expected), ", got ",
                     KindName(KindOf(message.data))));
  }
  if (const auto* scan = std::get_if<sensor::LaserScan>(&message.data)) {
    for (size_t i = 0; i < scan->beams.size(); ++i) {
      const sensor::LaserBeam& beam = scan->beams[i];
      if (!std::isfinite(beam.angle) || !std::isfinite(beam.range) ||
          !std::isfinite(beam.time_offset) || beam.range < 0.f) {
        return absl::InvalidArgumentError(absl::StrCat(
            what, ": beam ", i, " of ", scan->beams.size(), " has angle ",
            beam.angle, ", range ", beam.range, ", time offset ",
            beam.time_offset,
            " (expected finite numbers and a range >= 0; leave invalid "
            "returns out)"));
      }
    }
  } else if (const auto* imu = std::get_if<sensor::ImuData>(&message.data)) {
    if (!Finite(imu->linear_acceleration) || !Finite(imu->angular_velocity) ||
        (imu->orientation.has_value() &&
         !imu->orientation->coeffs().allFinite())) {
      return absl::InvalidArgumentError(
          absl::StrCat(what, ": non-finite IMU values"));
    }
  } else if (const auto* odometry =
                 std::get_if<sensor::OdometryData>(&message.data)) {
    if (!Finite(odometry->pose)) {
      return absl::InvalidArgumentError(
          absl::StrCat(what, ": non-finite odometry pose"));
    }
  } else if (const auto* image =
                 std::get_if<sensor::ThermalImage>(&message.data)) {
    if (image->pixels.empty()) {
      return absl::InvalidArgumentError(absl::StrCat(what, ": empty image"));
    }
    if (camera_size_.has_value() &&
        (image->pixels.cols != camera_size_->width ||
         image->pixels.rows != camera_size_->height)) {
      return absl::InvalidArgumentError(absl::StrCat(
          what, ": the image is ", image->pixels.cols, "x", image->pixels.rows,
          " pixels but the camera calibration is ", camera_size_->width, "x",
          camera_size_->height));
    }
  } else if (const auto* calibration =
                 std::get_if<sensor::CameraCalibration>(&message.data)) {
    if (calibration->width <= 0 || calibration->height <= 0 ||
        !calibration->K.allFinite()) {
      return absl::InvalidArgumentError(
          absl::StrCat(what, ": camera calibration of ", calibration->width,
                       "x", calibration->height, " pixels",
                       calibration->K.allFinite() ? "" : " with a non-finite K",
                       " (expected a positive size and a finite K)"));
    }
    camera_size_ = Size{calibration->width, calibration->height};
  }
  return absl::OkStatus();
}

}  // namespace live
}  // namespace thermal_slam
