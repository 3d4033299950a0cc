#ifndef THERMAL_SLAM_IO_ROSBAG_WRITER_H_
#define THERMAL_SLAM_IO_ROSBAG_WRITER_H_

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "nav_msgs/Odometry.h"
#include "sensor/camera_calibration.h"
#include "sensor/imu_data.h"
#include "sensor/odometry_data.h"
#include "sensor/simulation/laser_model.h"
#include "sensor/thermal_image.h"
#include "sensor_msgs/CameraInfo.h"
#include "sensor_msgs/Image.h"
#include "sensor_msgs/Imu.h"
#include "sensor_msgs/LaserScan.h"

namespace rosbag {
class Bag;
}

namespace thermal_slam {
namespace io {

// Writes sensor data into a ROS 1 bag (format 2.0, rosbag::Bag) as
// sensor_msgs/LaserScan, Imu, Image, CameraInfo and nav_msgs/Odometry. Each
// message is stored at its header stamp. The bag is written to 'path'.active
// and renamed to 'path' by Close(), so 'path' never holds half a bag.
class RosbagWriter {
 public:
  enum class Compression { kNone, kLz4, kBz2 };

  static absl::StatusOr<std::unique_ptr<RosbagWriter>> Open(
      const std::string& path, Compression compression);
  ~RosbagWriter();  // discards an unclosed bag

  // Every beam as given (NaN, +-inf included, REP 117).
  absl::Status WriteLaserScan(
      const std::string& topic,
      const sensor::simulation::SimulatedLaserScan& scan);
  // Without an orientation, orientation_covariance[0] is -1 (REP 145).
  absl::Status WriteImu(const std::string& topic, const sensor::ImuData& imu);
  // CV_16UC1 as "16UC1"/"mono16" (the image's encoding), CV_32FC1 as "32FC1",
  // CV_8UC1 as "mono8"/"8UC1"; anything else is InvalidArgument.
  absl::Status WriteThermalImage(const std::string& topic,
                                 const sensor::ThermalImage& image);
  absl::Status WriteCameraInfo(const std::string& topic,
                               const sensor::CameraCalibration& calibration);
  absl::Status WriteOdometry(const std::string& topic,
                             const sensor::OdometryData& odometry,
                             const std::string& child_frame_id);

  absl::Status Close();
  int64_t messages_written() const { return messages_written_; }

 private:
  RosbagWriter(const std::string& path, std::unique_ptr<rosbag::Bag> bag);
  uint32_t NextSeq(const std::string& topic) { return seq_[topic]++; }
  template <typename Message>
  absl::Status Write(const std::string& topic, const Message& message);

  std::string path_;
  std::unique_ptr<rosbag::Bag> bag_;
  std::map<std::string, uint32_t> seq_;
  int64_t messages_written_ = 0;
};

// The messages RosbagWriter writes (and io/ros2_bag_writer.h, the same ones as
// ROS 2 messages), stamped with the data's time; 'seq' goes into the header.
sensor_msgs::LaserScan ToLaserScanMessage(
    const sensor::simulation::SimulatedLaserScan& scan, uint32_t seq);
sensor_msgs::Imu ToImuMessage(const sensor::ImuData& imu, uint32_t seq);
absl::StatusOr<sensor_msgs::Image> ToImageMessage(
    const std::string& topic, const sensor::ThermalImage& image, uint32_t seq);
sensor_msgs::CameraInfo ToCameraInfoMessage(
    const sensor::CameraCalibration& calibration, uint32_t seq);
nav_msgs::Odometry ToOdometryMessage(const sensor::OdometryData& odometry,
                                     const std::string& child_frame_id,
                                     uint32_t seq);

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_ROSBAG_WRITER_H_
