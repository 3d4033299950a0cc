// Fuzzes the conversion of ROS messages into sensor data
// (io/rosbag_message_conversion.h). The messages are decoded from CDR
// (io/ros2_messages.h; inputs as in tests/fuzz/ros2_message_types.h), which
// checks every length, so any field values reach the conversion; ROS 1 bags
// convert the same structs.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <type_traits>

#include "io/ros2_messages.h"
#include "io/rosbag_message_conversion.h"
#include "proto/sensor_options.pb.h"
#include "tests/fuzz/ros2_message_types.h"

namespace {

namespace io = thermal_slam::io;

template <typename T>
void Convert(const T& message) {
  thermal_slam::proto::LaserOptions laser;
  laser.set_min_range(0.1);
  laser.set_max_range(30.);
  std::map<std::string, int64_t> dropped;
  if constexpr (std::is_same_v<T, sensor_msgs::LaserScan>) {
    (void)io::ConvertLaserScan(message, laser, &dropped);
  } else if constexpr (std::is_same_v<T, sensor_msgs::MultiEchoLaserScan>) {
    (void)io::ConvertMultiEchoLaserScan(message, laser, &dropped);
  } else if constexpr (std::is_same_v<T, sensor_msgs::Imu>) {
    (void)io::ConvertImu(message, 0.01);
  } else if constexpr (std::is_same_v<T, sensor_msgs::Image>) {
    (void)io::ConvertImage(message);
  } else if constexpr (std::is_same_v<T, sensor_msgs::CameraInfo>) {
    (void)io::ConvertCameraInfo(message);
  } else if constexpr (std::is_same_v<T, nav_msgs::Odometry>) {
    (void)io::ConvertOdometry(message, 0.01);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return -1;
  thermal_slam::fuzz::VisitRos2Type(data[0], [&](auto* message) {
    if (io::DecodeRos2(data + 1, size - 1, message).ok()) Convert(*message);
  });
  return 0;
}
