#ifndef THERMAL_SLAM_IO_ROS2_BAG_WRITER_H_
#define THERMAL_SLAM_IO_ROS2_BAG_WRITER_H_

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "io/mcap_writer.h"
#include "io/ros2_messages.h"
#include "io/rosbag2_db3.h"
#include "sensor/camera_calibration.h"
#include "sensor/imu_data.h"
#include "sensor/odometry_data.h"
#include "sensor/simulation/laser_model.h"
#include "sensor/thermal_image.h"

namespace thermal_slam {
namespace io {

// Writes ROS 2 messages (CDR) into an MCAP file (profile ros2, schemas in
// ros2msg) or a rosbag2 bag folder with one SQLite file. The sensor data
// methods write the messages RosbagWriter writes (io/rosbag_writer.h), at the
// same stamps: log time (MCAP) or timestamp (rosbag2) = header stamp.
class Ros2BagWriter {
 public:
  enum class Format { kMcap, kDb3 };

  // kMcap: 'path' is the .mcap file. kDb3: 'path' is the bag folder (created;
  // it must not hold a bag yet), written as FOLDER/NAME_0.db3 and
  // FOLDER/metadata.yaml (NAME: the folder's name), metadata.yaml last.
  static absl::StatusOr<std::unique_ptr<Ros2BagWriter>> Open(
      const std::string& path, Format format,
      const McapWriter::Options& mcap_options = McapWriter::Options());

  // Any message type of io/ros2_messages.h, at its header stamp.
  template <typename T>
  absl::Status WriteMessage(const std::string& topic, const T& message) {
    return WriteSerialized(topic, Ros2TypeName<T>(), Ros2Definition<T>(),
                           message.header.stamp, EncodeRos2(message));
  }

  absl::Status WriteLaserScan(
      const std::string& topic,
      const sensor::simulation::SimulatedLaserScan& scan);
  absl::Status WriteImu(const std::string& topic, const sensor::ImuData& imu);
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
  Ros2BagWriter(std::string path, Format format)
      : path_(std::move(path)), format_(format) {}
  absl::Status WriteSerialized(const std::string& topic,
                               const std::string& type,
                               const std::string& definition, ros::Time stamp,
                               const std::vector<uint8_t>& data);

  std::string path_;
  Format format_;
  std::unique_ptr<McapWriter> mcap_;
  std::unique_ptr<Db3Writer> db3_;
  std::string db3_name_;
  std::map<std::string, int64_t> topic_ids_;
  int64_t messages_written_ = 0;
};

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_ROS2_BAG_WRITER_H_
