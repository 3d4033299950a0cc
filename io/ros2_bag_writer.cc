#include "io/ros2_bag_writer.h"

#include <filesystem>

#include "absl/strings/str_cat.h"
#include "io/rosbag_writer.h"

namespace thermal_slam {
namespace io {

absl::StatusOr<std::unique_ptr<Ros2BagWriter>> Ros2BagWriter::Open(
    const std::string& path, Format format,
    const McapWriter::Options& mcap_options) {
  auto writer = std::unique_ptr<Ros2BagWriter>(new Ros2BagWriter(path, format));
  if (format == Format::kMcap) {
    absl::StatusOr<std::unique_ptr<McapWriter>> mcap =
        McapWriter::Open(path, mcap_options);
    if (!mcap.ok()) return mcap.status();
    writer->mcap_ = std::move(*mcap);
    return writer;
  }
  const std::filesystem::path folder(path);
  std::error_code error;
  if (std::filesystem::exists(folder / "metadata.yaml", error)) {
    return absl::AlreadyExistsError(
        absl::StrCat(path, ": already holds a rosbag2 bag (metadata.yaml)"));
  }
  std::filesystem::create_directories(folder, error);
  if (error) {
    return absl::UnavailableError(absl::StrCat("cannot create the bag folder '",
                                               path, "': ", error.message()));
  }
  writer->db3_name_ = folder.filename().string() + "_0.db3";
  absl::StatusOr<std::unique_ptr<Db3Writer>> db3 =
      Db3Writer::Open((folder / writer->db3_name_).string());
  if (!db3.ok()) return db3.status();
  writer->db3_ = std::move(*db3);
  return writer;
}

absl::Status Ros2BagWriter::WriteSerialized(const std::string& topic,
                                            const std::string& type,
                                            const std::string& definition,
                                            ros::Time stamp,
                                            const std::vector<uint8_t>& data) {
  if (stamp.isZero()) {
    return absl::InvalidArgumentError(
        absl::StrCat("bag '", path_, "' topic '", topic,
                     "': a zero stamp cannot be stored"));
  }
  const int64_t time = static_cast<int64_t>(stamp.toNSec());
  absl::Status status;
  if (mcap_ != nullptr) {
    absl::StatusOr<uint16_t> channel =
        mcap_->AddChannel(topic, type, "ros2msg", definition, "cdr");
    if (!channel.ok()) return channel.status();
    status = mcap_->Write(*channel, time, time, data);
  } else if (db3_ != nullptr) {
    absl::StatusOr<int64_t> id = db3_->AddTopic(topic, type);
    if (!id.ok()) return id.status();
    status = db3_->Write(*id, time, data);
  } else {
    return absl::FailedPreconditionError(
        absl::StrCat("the bag '", path_, "' is closed"));
  }
  if (status.ok()) ++messages_written_;
  return status;
}

absl::Status Ros2BagWriter::WriteLaserScan(
    const std::string& topic,
    const sensor::simulation::SimulatedLaserScan& scan) {
  return WriteMessage(topic, ToLaserScanMessage(scan, 0));
}

absl::Status Ros2BagWriter::WriteImu(const std::string& topic,
                                     const sensor::ImuData& imu) {
  return WriteMessage(topic, ToImuMessage(imu, 0));
}

absl::Status Ros2BagWriter::WriteThermalImage(
    const std::string& topic, const sensor::ThermalImage& image) {
  absl::StatusOr<sensor_msgs::Image> message = ToImageMessage(topic, image, 0);
  if (!message.ok()) return message.status();
  return WriteMessage(topic, *message);
}

absl::Status Ros2BagWriter::WriteCameraInfo(
    const std::string& topic, const sensor::CameraCalibration& calibration) {
  return WriteMessage(topic, ToCameraInfoMessage(calibration, 0));
}

absl::Status Ros2BagWriter::WriteOdometry(const std::string& topic,
                                          const sensor::OdometryData& odometry,
                                          const std::string& child_frame_id) {
  return WriteMessage(topic, ToOdometryMessage(odometry, child_frame_id, 0));
}

absl::Status Ros2BagWriter::Close() {
  if (mcap_ != nullptr) {
    const absl::Status status = mcap_->Close();
    mcap_.reset();
    return status;
  }
  if (db3_ != nullptr) {
    absl::Status status = db3_->Close();
    if (status.ok()) status = WriteRosbag2Metadata(path_, db3_name_, *db3_);
    db3_.reset();
    return status;
  }
  return absl::OkStatus();
}

}  // namespace io
}  // namespace thermal_slam
