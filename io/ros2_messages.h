#ifndef THERMAL_SLAM_IO_ROS2_MESSAGES_H_
#define THERMAL_SLAM_IO_ROS2_MESSAGES_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "geometry_msgs/PoseStamped.h"
#include "nav_msgs/OccupancyGrid.h"
#include "nav_msgs/Odometry.h"
#include "sensor_msgs/CameraInfo.h"
#include "sensor_msgs/Image.h"
#include "sensor_msgs/Imu.h"
#include "sensor_msgs/LaserScan.h"
#include "sensor_msgs/MultiEchoLaserScan.h"
#include "sensor_msgs/PointCloud2.h"

namespace thermal_slam {
namespace io {

// ROS 2 messages in CDR (io/cdr.h) to and from the ROS 1 message structs, so
// that ROS 2 recordings go through the same conversion and checks as ROS 1
// bags (io/rosbag_message_conversion.h). The fields are ROS 2's: the header
// has no seq (decoded as 0), builtin_interfaces/Time has an int32 sec (a
// negative one is rejected), CameraInfo's d/k/r/p are ROS 1's D/K/R/P.
//
// Supported types T: sensor_msgs::LaserScan, MultiEchoLaserScan, Imu, Image,
// CameraInfo, PointCloud2, nav_msgs::Odometry, OccupancyGrid,
// geometry_msgs::PoseStamped.

// The ROS 2 type name, e.g. "sensor_msgs/msg/LaserScan".
template <typename T>
const char* Ros2TypeName();

// The message definition as ros2 bag writes it into MCAP ("ros2msg"): the
// .msg text, then each type it uses after a line of '=' and "MSG: pkg/msg/T".
template <typename T>
const char* Ros2Definition();

// Decodes a CDR payload (encapsulation header included). Bytes that do not
// decode are DataLoss naming the field and the payload byte; a stamp with a
// negative sec is InvalidArgument.
template <typename T>
absl::Status DecodeRos2(const uint8_t* data, size_t size, T* message);

// Encodes 'message' as little-endian CDR (or big endian, for tests).
template <typename T>
std::vector<uint8_t> EncodeRos2(const T& message, bool big_endian = false);

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_ROS2_MESSAGES_H_
