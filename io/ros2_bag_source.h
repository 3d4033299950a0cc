#ifndef THERMAL_SLAM_IO_ROS2_BAG_SOURCE_H_
#define THERMAL_SLAM_IO_ROS2_BAG_SOURCE_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/time.h"
#include "io/ros_topic_converter.h"
#include "proto/thermal_slam_options.pb.h"
#include "sensor/sensor_source.h"

namespace thermal_slam {
namespace io {

// One serialized message of a ROS 2 recording.
struct Ros2RawMessage {
  std::string topic;
  std::string type;      // e.g. "sensor_msgs/msg/Imu"
  std::string encoding;  // "cdr"
  common::Time time;     // log time / rosbag2 timestamp
  std::vector<uint8_t> data;
};

// Reads the messages of one ROS 2 storage file in time order.
class Ros2FileReader {
 public:
  virtual ~Ros2FileReader() = default;
  // The next message, nullopt at the end; an error names the file and the
  // position of the damage (after every intact message was delivered).
  virtual absl::StatusOr<std::optional<Ros2RawMessage>> Next() = 0;
  virtual double Progress() const = 0;
};

// Opens an MCAP or rosbag2 SQLite file, told apart by its first bytes.
absl::StatusOr<std::unique_ptr<Ros2FileReader>> OpenRos2File(
    const std::string& path);

// True for what is read as a ROS 2 recording when given by file: a .mcap or
// .db3 file, or a folder (a rosbag2 bag: metadata.yaml, .db3 or .mcap files).
bool IsRos2Recording(const std::string& path);

// A SensorSource over ROS 2 recordings read in the given order: MCAP files,
// rosbag2 SQLite files (.db3) and rosbag2 folders (the files metadata.yaml
// lists, or without it the folder's .db3/.mcap files by name). Messages come
// out in time order within each file.
//
// The same topics, conversions, rejections and counts as the ROS 1 source
// (io/rosbag_source.h, options in source.rosbag), with the ROS 2 types
// (sensor_msgs/msg/LaserScan, MultiEchoLaserScan, Imu, Image, CameraInfo,
// nav_msgs/msg/Odometry) in CDR (io/ros2_messages.h). A message of another
// type or encoding is rejected and counted; one that does not decode is damage
// and ends the source with a DataLoss error naming the file, the message and
// the field.
class Ros2BagSource : public sensor::SensorSource {
 public:
  static absl::StatusOr<std::unique_ptr<Ros2BagSource>> Create(
      const proto::ThermalSlamOptions& options,
      const std::vector<std::string>& inputs);

  absl::StatusOr<std::optional<sensor::SensorMessage>> Next() override;
  double Progress() const override;
  const sensor::SourceReport& report() const override {
    return converter_.report();
  }

 private:
  Ros2BagSource(const proto::ThermalSlamOptions& options,
                std::vector<std::string> files);
  absl::StatusOr<std::optional<sensor::SensorMessage>> Convert(
      const Ros2RawMessage& raw);

  proto::ThermalSlamOptions options_;
  std::vector<std::string> files_;
  RosTopicConverter converter_;
  size_t file_index_ = 0;
  std::unique_ptr<Ros2FileReader> reader_;
  int64_t read_in_file_ = 0;
  absl::Status error_;
  bool finished_ = false;
};

// Registers Ros2BagSource as the source types "mcap" and "rosbag2".
void RegisterRos2BagSources();

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_ROS2_BAG_SOURCE_H_
