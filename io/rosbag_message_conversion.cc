#include "io/rosbag_message_conversion.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "absl/strings/str_cat.h"
#include "sensor/camera_model.h"
#include "sensor/no_return_codes.h"

namespace thermal_slam {
namespace io {
namespace {

absl::Status Reject(const std::string& reason) {
  return absl::InvalidArgumentError(reason);
}

absl::StatusOr<common::Time> StampOf(const std_msgs::Header& header) {
  if (header.stamp.sec == 0 && header.stamp.nsec == 0) {
    return Reject("header stamp is zero");
  }
  if (header.stamp.nsec >= 1000000000u) {
    return Reject("header stamp has nsec >= 1e9");
  }
  return common::FromRos(header.stamp.sec, header.stamp.nsec);
}

// The beam geometry shared by LaserScan and MultiEchoLaserScan.
struct ScanGeometry {
  float angle_min, angle_increment, time_increment, range_min, range_max;
};

absl::Status CheckGeometry(const ScanGeometry& g) {
  if (!std::isfinite(g.angle_min) || !std::isfinite(g.angle_increment) ||
      g.angle_increment == 0.f) {
    return Reject("invalid angle_min or angle_increment");
  }
  if (!std::isfinite(g.time_increment)) return Reject("invalid time_increment");
  if (std::isnan(g.range_min) || std::isnan(g.range_max) ||
      g.range_min > g.range_max) {
    return Reject("invalid range_min or range_max");
  }
  return absl::OkStatus();
}

// Appends beam i if its range is valid, else counts why it is not.
void AddBeam(const ScanGeometry& g, const proto::LaserOptions& laser, size_t i,
             float range, float intensity, sensor::LaserScan* scan,
             std::map<std::string, int64_t>* dropped) {
  const char* reason = nullptr;
  if (std::isnan(range)) {
    reason = "NaN";
  } else if (std::isinf(range)) {
    reason = "inf";
  } else if (range < g.range_min) {
    reason = "below range_min";
  } else if (range > g.range_max) {
    reason = "above range_max";
  } else if (range < laser.min_range()) {
    reason = "below laser.min_range";
  } else if (range > laser.max_range()) {
    reason = "above laser.max_range";
  } else if (sensor::IsNoReturnCode(laser, range)) {
    reason = "a no-return code (laser.no_return_codes)";
  }
  if (reason != nullptr) {
    ++(*dropped)[reason];
    return;
  }
  const float index = static_cast<float>(i);
  scan->beams.push_back(
      sensor::LaserBeam{g.angle_min + index * g.angle_increment, range,
                        intensity, index * g.time_increment});
}

}  // namespace

namespace {

// The part LaserScan and MultiEchoLaserScan share: stamp, geometry and size
// checks, then one beam per index. 'read_beam(i, &range, &intensity)' gives
// beam i's reading, or returns false (with the drop reason counted) when it has
// none.
template <typename ScanMessage, typename ReadBeam>
absl::StatusOr<sensor::LaserScan> ConvertScan(
    const ScanMessage& message, const proto::LaserOptions& laser,
    std::map<std::string, int64_t>* dropped_beams, ReadBeam read_beam) {
  absl::StatusOr<common::Time> time = StampOf(message.header);
  if (!time.ok()) return time.status();
  const ScanGeometry geometry{message.angle_min, message.angle_increment,
                              message.time_increment, message.range_min,
                              message.range_max};
  if (absl::Status s = CheckGeometry(geometry); !s.ok()) return s;
  if (message.ranges.empty()) return Reject("no beams");
  const bool has_intensities = !message.intensities.empty();
  if (has_intensities && message.intensities.size() != message.ranges.size()) {
    return Reject("intensities and ranges differ in size");
  }
  sensor::LaserScan scan;
  scan.time = *time;
  scan.frame_id = message.header.frame_id;
  scan.has_intensities = has_intensities;
  scan.num_beams = static_cast<int>(message.ranges.size());
  scan.beams.reserve(message.ranges.size());
  std::map<std::string, int64_t> dropped;
  for (size_t i = 0; i < message.ranges.size(); ++i) {
    float range = 0.f;
    float intensity = 0.f;
    if (!read_beam(i, has_intensities, &range, &intensity, &dropped)) continue;
    AddBeam(geometry, laser, i, range, intensity, &scan, &dropped);
  }
  for (const auto& [reason, count] : dropped) (*dropped_beams)[reason] += count;
  if (scan.beams.empty()) return Reject("no valid beams");
  return scan;
}

}  // namespace

absl::StatusOr<sensor::LaserScan> ConvertLaserScan(
    const sensor_msgs::LaserScan& message, const proto::LaserOptions& laser,
    std::map<std::string, int64_t>* dropped_beams) {
  return ConvertScan(
      message, laser, dropped_beams,
      [&message](size_t i, bool has_intensities, float* range, float* intensity,
                 std::map<std::string, int64_t>*) {
        *range = message.ranges[i];
        if (has_intensities) *intensity = message.intensities[i];
        return true;
      });
}

absl::StatusOr<sensor::LaserScan> ConvertMultiEchoLaserScan(
    const sensor_msgs::MultiEchoLaserScan& message,
    const proto::LaserOptions& laser,
    std::map<std::string, int64_t>* dropped_beams) {
  // The first echo of each beam.
  return ConvertScan(
      message, laser, dropped_beams,
      [&message](size_t i, bool has_intensities, float* range, float* intensity,
                 std::map<std::string, int64_t>* dropped) {
        if (message.ranges[i].echoes.empty()) {
          ++(*dropped)["no echo"];
          return false;
        }
        *range = message.ranges[i].echoes[0];
        if (has_intensities && !message.intensities[i].echoes.empty()) {
          *intensity = message.intensities[i].echoes[0];
        }
        return true;
      });
}

absl::StatusOr<sensor::ImuData> ConvertImu(const sensor_msgs::Imu& message,
                                           double orientation_norm_tolerance) {
  absl::StatusOr<common::Time> time = StampOf(message.header);
  if (!time.ok()) return time.status();
  sensor::ImuData imu;
  imu.time = *time;
  imu.frame_id = message.header.frame_id;
  imu.linear_acceleration = Eigen::Vector3d(message.linear_acceleration.x,
                                            message.linear_acceleration.y,
                                            message.linear_acceleration.z);
  imu.angular_velocity =
      Eigen::Vector3d(message.angular_velocity.x, message.angular_velocity.y,
                      message.angular_velocity.z);
  if (!imu.linear_acceleration.allFinite() ||
      !imu.angular_velocity.allFinite()) {
    return Reject("non-finite acceleration or angular velocity");
  }
  const Eigen::Quaterniond q(message.orientation.w, message.orientation.x,
                             message.orientation.y, message.orientation.z);
  if (message.orientation_covariance[0] != -1. && q.coeffs().allFinite() &&
      std::abs(q.norm() - 1.) <= orientation_norm_tolerance) {
    imu.orientation = q.normalized();
  }
  return imu;
}

absl::StatusOr<sensor::ThermalImage> ConvertImage(
    const sensor_msgs::Image& message) {
  absl::StatusOr<common::Time> time = StampOf(message.header);
  if (!time.ok()) return time.status();
  const std::string& encoding = message.encoding;
  int type, bytes_per_pixel;
  if (encoding == "16UC1" || encoding == "mono16") {
    type = CV_16UC1;
    bytes_per_pixel = 2;
  } else if (encoding == "32FC1") {
    type = CV_32FC1;
    bytes_per_pixel = 4;
  } else if (encoding == "mono8" || encoding == "8UC1") {
    type = CV_8UC1;
    bytes_per_pixel = 1;
  } else {
    return Reject(absl::StrCat("unsupported encoding '", encoding,
                               "' (expected 16UC1, mono16, 32FC1, mono8 or "
                               "8UC1)"));
  }
  if (message.width == 0 || message.height == 0) return Reject("empty image");
  const uint64_t row_bytes = uint64_t{message.width} * bytes_per_pixel;
  if (message.step < row_bytes) return Reject("step smaller than a row");
  if (message.data.size() != uint64_t{message.step} * message.height) {
    return Reject("data size is not step x height");
  }
  sensor::ThermalImage image;
  image.time = *time;
  image.frame_id = message.header.frame_id;
  image.encoding = encoding;
  image.pixels = cv::Mat(static_cast<int>(message.height),
                         static_cast<int>(message.width), type);
  for (uint32_t row = 0; row < message.height; ++row) {
    std::memcpy(image.pixels.ptr(static_cast<int>(row)),
                message.data.data() + uint64_t{row} * message.step, row_bytes);
  }
  const bool host_is_big_endian = false;  // x86-64 and arm64 Linux
  if (bytes_per_pixel > 1 &&
      (message.is_bigendian != 0) != host_is_big_endian) {
    for (int row = 0; row < image.pixels.rows; ++row) {
      uint8_t* p = image.pixels.ptr(row);
      for (uint64_t i = 0; i < row_bytes; i += bytes_per_pixel) {
        std::reverse(p + i, p + i + bytes_per_pixel);
      }
    }
  }
  return image;
}

absl::StatusOr<sensor::CameraCalibration> ConvertCameraInfo(
    const sensor_msgs::CameraInfo& message) {
  absl::StatusOr<common::Time> time = StampOf(message.header);
  if (!time.ok()) return time.status();
  sensor::CameraCalibration calibration;
  calibration.time = *time;
  calibration.frame_id = message.header.frame_id;
  calibration.width = static_cast<int>(message.width);
  calibration.height = static_cast<int>(message.height);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) calibration.K(r, c) = message.K[3 * r + c];
  }
  calibration.distortion_coefficients = message.D;
  const std::string& model = message.distortion_model;
  if (model == "plumb_bob") {
    calibration.distortion_model = sensor::DistortionModel::kPlumbBob;
  } else if (model == "equidistant") {
    calibration.distortion_model = sensor::DistortionModel::kEquidistant;
  } else if (model.empty()) {
    calibration.distortion_model = sensor::DistortionModel::kNone;
  } else {
    return Reject(absl::StrCat("unsupported distortion model '", model,
                               "' (expected plumb_bob or equidistant)"));
  }
  if (absl::Status s = sensor::CheckCameraCalibration(calibration); !s.ok()) {
    return Reject(absl::StrCat("invalid calibration: ", s.message()));
  }
  return calibration;
}

absl::StatusOr<sensor::OdometryData> ConvertOdometry(
    const nav_msgs::Odometry& message, double orientation_norm_tolerance) {
  absl::StatusOr<common::Time> time = StampOf(message.header);
  if (!time.ok()) return time.status();
  const auto& p = message.pose.pose.position;
  const auto& o = message.pose.pose.orientation;
  const Eigen::Vector3d translation(p.x, p.y, p.z);
  const Eigen::Quaterniond rotation(o.w, o.x, o.y, o.z);
  if (!translation.allFinite()) return Reject("non-finite position");
  if (!rotation.coeffs().allFinite() ||
      std::abs(rotation.norm() - 1.) > orientation_norm_tolerance) {
    return Reject("invalid orientation quaternion");
  }
  sensor::OdometryData odometry;
  odometry.time = *time;
  odometry.frame_id = message.header.frame_id;
  odometry.pose = common::Rigid3d(translation, rotation.normalized());
  return odometry;
}

}  // namespace io
}  // namespace thermal_slam
