#include "io/rosbag_writer.h"

#include <cstring>
#include <filesystem>

#include "absl/strings/str_cat.h"
#include "nav_msgs/Odometry.h"
#include "rosbag/bag.h"
#include "sensor_msgs/CameraInfo.h"
#include "sensor_msgs/Image.h"
#include "sensor_msgs/Imu.h"
#include "sensor_msgs/LaserScan.h"

namespace thermal_slam {
namespace io {
namespace {

constexpr char kActiveSuffix[] = ".active";

ros::Time ToRosTime(common::Time time) {
  uint32_t sec, nsec;
  common::ToRos(time, &sec, &nsec);
  return ros::Time(sec, nsec);
}

std_msgs::Header MakeHeader(common::Time time, const std::string& frame_id,
                            uint32_t seq) {
  std_msgs::Header header;
  header.seq = seq;
  header.stamp = ToRosTime(time);
  header.frame_id = frame_id;
  return header;
}

}  // namespace

RosbagWriter::RosbagWriter(const std::string& path,
                           std::unique_ptr<rosbag::Bag> bag)
    : path_(path), bag_(std::move(bag)) {}

RosbagWriter::~RosbagWriter() {
  if (bag_ != nullptr) {
    try {
      bag_->close();
    } catch (const std::exception&) {
    }
    std::error_code ignored;
    std::filesystem::remove(path_ + kActiveSuffix, ignored);
  }
}

absl::StatusOr<std::unique_ptr<RosbagWriter>> RosbagWriter::Open(
    const std::string& path, Compression compression) {
  auto bag = std::make_unique<rosbag::Bag>();
  try {
    bag->open(path + kActiveSuffix, rosbag::bagmode::Write);
    switch (compression) {
      case Compression::kNone:
        bag->setCompression(rosbag::compression::Uncompressed);
        break;
      case Compression::kLz4:
        bag->setCompression(rosbag::compression::LZ4);
        break;
      case Compression::kBz2:
        bag->setCompression(rosbag::compression::BZ2);
        break;
    }
  } catch (const std::exception& e) {
    return absl::UnavailableError(
        absl::StrCat("cannot create the bag '", path, "': ", e.what()));
  }
  return std::unique_ptr<RosbagWriter>(new RosbagWriter(path, std::move(bag)));
}

template <typename Message>
absl::Status RosbagWriter::Write(const std::string& topic,
                                 const Message& message) {
  if (bag_ == nullptr) {
    return absl::FailedPreconditionError(
        absl::StrCat("the bag '", path_, "' is closed"));
  }
  if (message.header.stamp.isZero()) {
    return absl::InvalidArgumentError(
        absl::StrCat("bag '", path_, "' topic '", topic,
                     "': a zero stamp cannot be stored"));
  }
  try {
    bag_->write(topic, message.header.stamp, message);
  } catch (const std::exception& e) {
    return absl::DataLossError(absl::StrCat("writing topic '", topic, "' to '",
                                            path_, "' failed: ", e.what()));
  }
  ++messages_written_;
  return absl::OkStatus();
}

sensor_msgs::LaserScan ToLaserScanMessage(
    const sensor::simulation::SimulatedLaserScan& scan, uint32_t seq) {
  sensor_msgs::LaserScan message;
  message.header = MakeHeader(scan.time, scan.frame_id, seq);
  message.angle_min = scan.angle_min;
  message.angle_max = scan.angle_max;
  message.angle_increment = scan.angle_increment;
  message.time_increment = scan.time_increment;
  message.scan_time = scan.scan_time;
  message.range_min = scan.range_min;
  message.range_max = scan.range_max;
  message.ranges = scan.ranges;
  return message;
}

sensor_msgs::Imu ToImuMessage(const sensor::ImuData& imu, uint32_t seq) {
  sensor_msgs::Imu message;
  message.header = MakeHeader(imu.time, imu.frame_id, seq);
  if (imu.orientation.has_value()) {
    message.orientation.x = imu.orientation->x();
    message.orientation.y = imu.orientation->y();
    message.orientation.z = imu.orientation->z();
    message.orientation.w = imu.orientation->w();
  } else {
    message.orientation.w = 1.;
    message.orientation_covariance[0] = -1.;
  }
  message.angular_velocity.x = imu.angular_velocity.x();
  message.angular_velocity.y = imu.angular_velocity.y();
  message.angular_velocity.z = imu.angular_velocity.z();
  message.linear_acceleration.x = imu.linear_acceleration.x();
  message.linear_acceleration.y = imu.linear_acceleration.y();
  message.linear_acceleration.z = imu.linear_acceleration.z();
  return message;
}

absl::StatusOr<sensor_msgs::Image> ToImageMessage(
    const std::string& topic, const sensor::ThermalImage& image, uint32_t seq) {
  sensor_msgs::Image message;
  message.header = MakeHeader(image.time, image.frame_id, seq);
  const cv::Mat& pixels = image.pixels;
  int bytes_per_pixel = 0;
  switch (pixels.type()) {
    case CV_16UC1:
      bytes_per_pixel = 2;
      message.encoding = image.encoding.empty() ? "16UC1" : image.encoding;
      break;
    case CV_32FC1:
      bytes_per_pixel = 4;
      message.encoding = image.encoding.empty() ? "32FC1" : image.encoding;
      break;
    case CV_8UC1:
      bytes_per_pixel = 1;
      message.encoding = image.encoding.empty() ? "mono8" : image.encoding;
      break;
    default:
      return absl::InvalidArgumentError(absl::StrCat(
          "topic '", topic, "': cannot write an image of OpenCV type ",
          pixels.type(), " (expected CV_8UC1, CV_16UC1 or CV_32FC1)"));
  }
  message.height = pixels.rows;
  message.width = pixels.cols;
  message.is_bigendian = 0;
  message.step = pixels.cols * bytes_per_pixel;
  message.data.resize(static_cast<size_t>(message.step) * pixels.rows);
  for (int row = 0; row < pixels.rows; ++row) {
    std::memcpy(message.data.data() + static_cast<size_t>(row) * message.step,
                pixels.ptr(row), message.step);
  }
  return message;
}

sensor_msgs::CameraInfo ToCameraInfoMessage(
    const sensor::CameraCalibration& calibration, uint32_t seq) {
  sensor_msgs::CameraInfo message;
  message.header = MakeHeader(calibration.time, calibration.frame_id, seq);
  message.width = calibration.width;
  message.height = calibration.height;
  switch (calibration.distortion_model) {
    case sensor::DistortionModel::kNone:
    case sensor::DistortionModel::kPlumbBob:
      message.distortion_model = "plumb_bob";
      break;
    case sensor::DistortionModel::kEquidistant:
      message.distortion_model = "equidistant";
      break;
  }
  message.D = calibration.distortion_coefficients;
  if (calibration.distortion_model == sensor::DistortionModel::kNone) {
    message.D.assign(5, 0.);
  }
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      message.K[3 * r + c] = calibration.K(r, c);
      message.R[3 * r + c] = r == c ? 1. : 0.;
      message.P[4 * r + c] = calibration.K(r, c);
    }
  }
  return message;
}

nav_msgs::Odometry ToOdometryMessage(const sensor::OdometryData& odometry,
                                     const std::string& child_frame_id,
                                     uint32_t seq) {
  nav_msgs::Odometry message;
  message.header = MakeHeader(odometry.time, odometry.frame_id, seq);
  message.child_frame_id = child_frame_id;
  const Eigen::Vector3d& t = odometry.pose.translation();
  const Eigen::Quaterniond& q = odometry.pose.rotation();
  message.pose.pose.position.x = t.x();
  message.pose.pose.position.y = t.y();
  message.pose.pose.position.z = t.z();
  message.pose.pose.orientation.x = q.x();
  message.pose.pose.orientation.y = q.y();
  message.pose.pose.orientation.z = q.z();
  message.pose.pose.orientation.w = q.w();
  return message;
}

absl::Status RosbagWriter::WriteLaserScan(
    const std::string& topic,
    const sensor::simulation::SimulatedLaserScan& scan) {
  return Write(topic, ToLaserScanMessage(scan, NextSeq(topic)));
}

absl::Status RosbagWriter::WriteImu(const std::string& topic,
                                    const sensor::ImuData& imu) {
  return Write(topic, ToImuMessage(imu, NextSeq(topic)));
}

absl::Status RosbagWriter::WriteThermalImage(
    const std::string& topic, const sensor::ThermalImage& image) {
  absl::StatusOr<sensor_msgs::Image> message =
      ToImageMessage(topic, image, NextSeq(topic));
  if (!message.ok()) return message.status();
  return Write(topic, *message);
}

absl::Status RosbagWriter::WriteCameraInfo(
    const std::string& topic, const sensor::CameraCalibration& calibration) {
  return Write(topic, ToCameraInfoMessage(calibration, NextSeq(topic)));
}

absl::Status RosbagWriter::WriteOdometry(const std::string& topic,
                                         const sensor::OdometryData& odometry,
                                         const std::string& child_frame_id) {
  return Write(topic,
               ToOdometryMessage(odometry, child_frame_id, NextSeq(topic)));
}

absl::Status RosbagWriter::Close() {
  if (bag_ == nullptr) return absl::OkStatus();
  try {
    bag_->close();
  } catch (const std::exception& e) {
    bag_.reset();
    return absl::DataLossError(
        absl::StrCat("closing the bag '", path_, "' failed: ", e.what()));
  }
  bag_.reset();
  std::error_code error;
  std::filesystem::rename(path_ + kActiveSuffix, path_, error);
  if (error) {
    return absl::UnavailableError(absl::StrCat("renaming '", path_,
                                               kActiveSuffix, "' to '", path_,
                                               "' failed: ", error.message()));
  }
  return absl::OkStatus();
}

}  // namespace io
}  // namespace thermal_slam
