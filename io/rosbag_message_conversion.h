#ifndef THERMAL_SLAM_IO_ROSBAG_MESSAGE_CONVERSION_H_
#define THERMAL_SLAM_IO_ROSBAG_MESSAGE_CONVERSION_H_

#include <cstdint>
#include <map>
#include <string>

#include "absl/status/statusor.h"
#include "nav_msgs/Odometry.h"
#include "proto/sensor_options.pb.h"
#include "sensor/camera_calibration.h"
#include "sensor/imu_data.h"
#include "sensor/laser_scan.h"
#include "sensor/odometry_data.h"
#include "sensor/thermal_image.h"
#include "sensor_msgs/CameraInfo.h"
#include "sensor_msgs/Image.h"
#include "sensor_msgs/Imu.h"
#include "sensor_msgs/LaserScan.h"
#include "sensor_msgs/MultiEchoLaserScan.h"

namespace thermal_slam {
namespace io {

// ROS 1 messages -> sensor types. A message that cannot be used gives an error
// whose message is the short reason the source counts it under (e.g. "no
// valid beams", "unsupported encoding 'rgb8'").

// Beam i is at angle_min + i * angle_increment, measured i * time_increment
// after the stamp. Beams that are NaN, inf, outside [range_min, range_max] or
// outside the sensor setup's [min_range, max_range] are dropped and added to
// 'dropped_beams' per reason; a scan with no beam left is an error.
absl::StatusOr<sensor::LaserScan> ConvertLaserScan(
    const sensor_msgs::LaserScan& message, const proto::LaserOptions& laser,
    std::map<std::string, int64_t>* dropped_beams);

// The first echo of every beam (a beam without echoes is dropped as "no
// echo").
absl::StatusOr<sensor::LaserScan> ConvertMultiEchoLaserScan(
    const sensor_msgs::MultiEchoLaserScan& message,
    const proto::LaserOptions& laser,
    std::map<std::string, int64_t>* dropped_beams);

// The orientation is absent when orientation_covariance[0] == -1 or when the
// quaternion is not finite or its norm is off 1 by more than
// 'orientation_norm_tolerance'; otherwise it is normalized.
absl::StatusOr<sensor::ImuData> ConvertImu(const sensor_msgs::Imu& message,
                                           double orientation_norm_tolerance);

// 16UC1, mono16 (CV_16UC1), 32FC1 (CV_32FC1), mono8, 8UC1 (CV_8UC1); big
// endian data is swapped to the host's order.
absl::StatusOr<sensor::ThermalImage> ConvertImage(
    const sensor_msgs::Image& message);

// plumb_bob and equidistant; rational_polynomial and other models are errors.
absl::StatusOr<sensor::CameraCalibration> ConvertCameraInfo(
    const sensor_msgs::CameraInfo& message);

absl::StatusOr<sensor::OdometryData> ConvertOdometry(
    const nav_msgs::Odometry& message, double orientation_norm_tolerance);

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_ROSBAG_MESSAGE_CONVERSION_H_
