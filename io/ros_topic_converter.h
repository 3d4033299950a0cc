#ifndef THERMAL_SLAM_IO_ROS_TOPIC_CONVERTER_H_
#define THERMAL_SLAM_IO_ROS_TOPIC_CONVERTER_H_

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <variant>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/time.h"
#include "nav_msgs/Odometry.h"
#include "proto/thermal_slam_options.pb.h"
#include "sensor/sensor_message.h"
#include "sensor/source_report.h"
#include "sensor_msgs/CameraInfo.h"
#include "sensor_msgs/Image.h"
#include "sensor_msgs/Imu.h"
#include "sensor_msgs/LaserScan.h"
#include "sensor_msgs/MultiEchoLaserScan.h"

namespace thermal_slam {
namespace io {

// The part of a ROS recording source that does not depend on the container
// (ROS 1 bag, MCAP, rosbag2 SQLite): which sensor each topic feeds, the
// conversion of decoded messages into sensor data (io/rosbag_message_
// conversion.h), the stamps-going-backwards check and the per-topic counts.
// Topics come from options.sensors() (a leading '/' does not matter; messages
// carry the configured name as their sensor id).
class RosTopicConverter {
 public:
  enum class Role { kLaser, kImu, kOdometry, kImage, kCameraInfo };

  // A message of the type the topic's role needs, to be filled by a decoder.
  using MessagePointer =
      std::variant<sensor_msgs::LaserScan*, sensor_msgs::MultiEchoLaserScan*,
                   sensor_msgs::Imu*, sensor_msgs::Image*,
                   sensor_msgs::CameraInfo*, nav_msgs::Odometry*>;
  // Fills the message it is given. InvalidArgument (its message the short
  // reason) rejects the message, e.g. for a wrong type; any other error is
  // damage and ends the source.
  using Decoder = std::function<absl::Status(MessagePointer)>;

  explicit RosTopicConverter(const proto::ThermalSlamOptions& options);

  // True when the sensor setup names no topic at all.
  bool empty() const { return topics_.empty(); }
  // The role and configured name of a recorded topic, if the setup names it.
  std::optional<std::pair<Role, std::string>> Lookup(
      const std::string& topic) const;

  // Decodes the message recorded on 'topic' with 'decode' (a laser topic as a
  // MultiEchoLaserScan when 'multi_echo_scan') and converts it. nullopt when it
  // was rejected (and counted), an error when 'decode' found damage.
  absl::StatusOr<std::optional<sensor::SensorMessage>> Convert(
      const std::string& topic, bool multi_echo_scan, const Decoder& decode);

  const sensor::SourceReport& report() const { return report_; }
  sensor::SourceReport* mutable_report() { return &report_; }

 private:
  proto::ThermalSlamOptions options_;
  // Normalized topic (no leading '/') -> role and configured topic name.
  std::map<std::string, std::pair<Role, std::string>> topics_;
  std::map<std::string, common::Time> last_time_;
  sensor::SourceReport report_;
};

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_ROS_TOPIC_CONVERTER_H_
