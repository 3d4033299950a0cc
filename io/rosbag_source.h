#ifndef THERMAL_SLAM_IO_ROSBAG_SOURCE_H_
#define THERMAL_SLAM_IO_ROSBAG_SOURCE_H_

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "io/ros_topic_converter.h"
#include "io/rosbag_file.h"
#include "proto/thermal_slam_options.pb.h"
#include "sensor/sensor_source.h"

namespace thermal_slam {
namespace io {

// A SensorSource over one or more ROS 1 bags (format 2.0, uncompressed, bz2 or
// lz4 chunks) read in the given order. Topics come from options.sensors():
//   laser.topic                 sensor_msgs/LaserScan or MultiEchoLaserScan
//   imu.topic                   sensor_msgs/Imu
//   odometry.topic              nav_msgs/Odometry
//   thermal_camera.image_topic  sensor_msgs/Image (16UC1, mono16, 32FC1,
//                               mono8, 8UC1)
//   thermal_camera.camera_info_topic  sensor_msgs/CameraInfo
// (a leading '/' does not matter; messages carry the configured name as their
// sensor id). Messages on other topics are skipped, or counted as rejected
// when source.rosbag.ignore_unknown_topics is false.
//
// Rejected and counted per topic (SourceReport): wrong message type, header
// stamp zero, time going backwards on a topic (all but camera_info), scans
// without a valid beam, images of other encodings, unsupported distortion
// models. Beams dropped from delivered scans are counted per reason.
//
// A damaged part of a bag (a chunk, its index, a truncated tail, a message
// that does not decode) is skipped and listed in the report's damaged_parts
// (file, byte offset, size, messages lost, why); reading goes on at the next
// intact chunk and with the next bag, and once everything else was delivered
// the source ends with a DataLoss error naming the first damaged part. A file
// that is not a ROS bag, or one of format 1.2, is an error naming the file
// where it comes.
class RosbagSource : public sensor::SensorSource {
 public:
  static absl::StatusOr<std::unique_ptr<RosbagSource>> Create(
      const proto::ThermalSlamOptions& options,
      const std::vector<std::string>& bag_paths);

  absl::StatusOr<std::optional<sensor::SensorMessage>> Next() override;
  double Progress() const override;
  const sensor::SourceReport& report() const override {
    return converter_.report();
  }

 private:
  RosbagSource(const proto::ThermalSlamOptions& options,
               std::vector<std::string> bag_paths);

  // Converts one message; nullopt when it was rejected (and counted), an
  // error when the bag is damaged.
  absl::StatusOr<std::optional<sensor::SensorMessage>> Convert(
      const RawBagMessage& raw);

  proto::ThermalSlamOptions options_;
  std::vector<std::string> bag_paths_;
  RosTopicConverter converter_;
  size_t bag_index_ = 0;
  std::unique_ptr<BagMessageReader> reader_;
  int64_t read_in_bag_ = 0;
  absl::Status error_;
  bool finished_ = false;
};

// Registers RosbagSource as the source type "rosbag" (source.type in Lua).
void RegisterRosbagSource();

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_ROSBAG_SOURCE_H_
