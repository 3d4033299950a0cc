#include "io/ros_topic_converter.h"

#include "io/rosbag_message_conversion.h"

namespace thermal_slam {
namespace io {
namespace {

std::string Normalize(const std::string& topic) {
  return !topic.empty() && topic[0] == '/' ? topic.substr(1) : topic;
}

}  // namespace

RosTopicConverter::RosTopicConverter(const proto::ThermalSlamOptions& options)
    : options_(options) {
  const proto::SensorSetupOptions& sensors = options_.sensors();
  const std::pair<Role, std::string> roles[] = {
      {Role::kLaser, sensors.laser().topic()},
      {Role::kImu, sensors.imu().topic()},
      {Role::kOdometry, sensors.odometry().topic()},
      {Role::kImage, sensors.thermal_camera().image_topic()},
      {Role::kCameraInfo, sensors.thermal_camera().camera_info_topic()},
  };
  for (const auto& [role, topic] : roles) {
    if (!topic.empty())
      topics_.emplace(Normalize(topic), std::pair(role, topic));
  }
}

std::optional<std::pair<RosTopicConverter::Role, std::string>>
RosTopicConverter::Lookup(const std::string& topic) const {
  const auto it = topics_.find(Normalize(topic));
  if (it == topics_.end()) return std::nullopt;
  return it->second;
}

absl::StatusOr<std::optional<sensor::SensorMessage>> RosTopicConverter::Convert(
    const std::string& topic, const bool multi_echo_scan,
    const Decoder& decode) {
  const auto role = Lookup(topic);
  if (!role) {
    report_.CountRejected(topic, "topic not in the sensor setup");
    return std::nullopt;
  }
  const std::string& sensor_id = role->second;
  const double tolerance =
      options_.source().rosbag().orientation_norm_tolerance();
  std::string reason;
  std::optional<sensor::SensorData> data;
  // Decodes a T and converts it with 'convert'; damage is returned.
  const auto run = [&](auto message, auto convert) -> absl::Status {
    const absl::Status decoded = decode(&message);
    if (absl::IsInvalidArgument(decoded)) {
      reason = std::string(decoded.message());
      return absl::OkStatus();
    }
    if (!decoded.ok()) return decoded;
    auto converted = convert(message);
    if (!converted.ok()) {
      reason = std::string(converted.status().message());
    } else {
      data = std::move(*converted);
    }
    return absl::OkStatus();
  };
  std::map<std::string, int64_t> dropped;
  absl::Status damage;
  switch (role->first) {
    case Role::kLaser:
      if (multi_echo_scan) {
        damage = run(sensor_msgs::MultiEchoLaserScan(), [&](const auto& m) {
          return ConvertMultiEchoLaserScan(m, options_.sensors().laser(),
                                           &dropped);
        });
      } else {
        damage = run(sensor_msgs::LaserScan(), [&](const auto& m) {
          return ConvertLaserScan(m, options_.sensors().laser(), &dropped);
        });
      }
      break;
    case Role::kImu:
      damage = run(sensor_msgs::Imu(),
                   [&](const auto& m) { return ConvertImu(m, tolerance); });
      break;
    case Role::kOdometry:
      damage = run(nav_msgs::Odometry(), [&](const auto& m) {
        return ConvertOdometry(m, tolerance);
      });
      break;
    case Role::kImage:
      damage = run(sensor_msgs::Image(),
                   [&](const auto& m) { return ConvertImage(m); });
      break;
    case Role::kCameraInfo:
      damage = run(sensor_msgs::CameraInfo(),
                   [&](const auto& m) { return ConvertCameraInfo(m); });
      break;
  }
  if (!damage.ok()) return damage;
  for (const auto& [why, count] : dropped) {
    report_.CountDroppedBeams(sensor_id, why, count);
  }
  if (!data) {
    report_.CountRejected(sensor_id, reason);
    return std::nullopt;
  }
  if (role->first != Role::kCameraInfo) {
    const common::Time time = sensor::GetTime(*data);
    const auto last = last_time_.find(sensor_id);
    if (last != last_time_.end() && time < last->second) {
      report_.CountRejected(sensor_id, "time went backwards");
      return std::nullopt;
    }
    last_time_[sensor_id] = time;
  }
  report_.CountMessage(sensor_id);
  return sensor::SensorMessage{sensor_id, std::move(*data)};
}

}  // namespace io
}  // namespace thermal_slam
