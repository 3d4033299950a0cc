#include "io/ros2_messages.h"

#include <cstring>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/cdr.h"

namespace thermal_slam {
namespace io {
namespace {

using ::testing::HasSubstr;

std_msgs::Header Header(const std::string& frame_id) {
  std_msgs::Header header;
  header.stamp = ros::Time(1700000000, 250000000);
  header.frame_id = frame_id;
  return header;
}

double DoubleAt(const std::vector<uint8_t>& bytes, size_t offset) {
  double value;
  std::memcpy(&value, bytes.data() + offset, sizeof(value));
  return value;
}

sensor_msgs::Imu TestImu() {
  sensor_msgs::Imu imu;
  imu.header = Header("imu");
  imu.orientation.x = 0.125;
  imu.orientation.y = -0.25;
  imu.orientation.z = 0.5;
  imu.orientation.w = 0.8;
  imu.orientation_covariance[0] = -1.;
  imu.angular_velocity.z = 0.3;
  imu.linear_acceleration.z = 9.81;
  imu.linear_acceleration_covariance[8] = 0.01;
  return imu;
}

nav_msgs::Odometry TestOdometry() {
  nav_msgs::Odometry odometry;
  odometry.header = Header("odom");
  odometry.child_frame_id = "base_link";
  odometry.pose.pose.position.x = 1.5;
  odometry.pose.pose.position.y = -2.5;
  odometry.pose.pose.orientation.w = 1.;
  odometry.pose.covariance[35] = 0.2;
  odometry.twist.twist.angular.z = 0.1;
  return odometry;
}

sensor_msgs::Image TestImage() {
  sensor_msgs::Image image;
  image.header = Header("thermal");
  image.height = 2;
  image.width = 3;
  image.encoding = "16UC1";
  image.is_bigendian = 0;
  image.step = 6;
  image.data = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  return image;
}

// The offsets ../shared/notes/ros2.md gives: alignment counts from the byte
// after the 4-byte encapsulation header.
TEST(Ros2MessagesTest, AlignmentCountsFromAfterTheHeader) {
  const std::vector<uint8_t> imu = EncodeRos2(TestImu());
  ASSERT_GE(imu.size(), 4u + 24);
  EXPECT_EQ(imu[0], 0);
  EXPECT_EQ(imu[1], 1);                     // little endian
  EXPECT_EQ(DoubleAt(imu, 4 + 16), 0.125);  // orientation.x
  const std::vector<uint8_t> odometry = EncodeRos2(TestOdometry());
  // frame_id "odom" ends at 17, child_frame_id "base_link" at 34, 6 bytes of
  // padding, then the pose.
  EXPECT_EQ(DoubleAt(odometry, 4 + 40), 1.5);
  for (size_t i = 34; i < 40; ++i) EXPECT_EQ(odometry[4 + i], 0) << i;
}

TEST(Ros2MessagesTest, StringsCountTheirNul) {
  const std::vector<uint8_t> image = EncodeRos2(TestImage());
  uint32_t length;
  std::memcpy(&length, image.data() + 4 + 8, 4);
  EXPECT_EQ(length, 8u);  // "thermal" and its NUL
  EXPECT_EQ(image[4 + 12 + 7], 0);
}

template <typename T>
T RoundTrip(const T& message, bool big_endian) {
  const std::vector<uint8_t> bytes = EncodeRos2(message, big_endian);
  EXPECT_EQ(bytes[1], big_endian ? 0 : 1);
  T decoded;
  const absl::Status status = DecodeRos2(bytes.data(), bytes.size(), &decoded);
  EXPECT_TRUE(status.ok()) << status;
  return decoded;
}

class Ros2MessagesEndianTest : public ::testing::TestWithParam<bool> {};

TEST_P(Ros2MessagesEndianTest, RoundTripsEveryType) {
  const bool big_endian = GetParam();
  const sensor_msgs::Imu imu = RoundTrip(TestImu(), big_endian);
  EXPECT_EQ(imu, TestImu());
  EXPECT_EQ(RoundTrip(TestOdometry(), big_endian), TestOdometry());
  EXPECT_EQ(RoundTrip(TestImage(), big_endian), TestImage());

  sensor_msgs::LaserScan scan;
  scan.header = Header("laser");
  scan.angle_min = -2.f;
  scan.angle_increment = 0.01f;
  scan.range_max = 30.f;
  scan.ranges = {1.f, 2.f, std::numeric_limits<float>::infinity()};
  EXPECT_EQ(RoundTrip(scan, big_endian), scan);
  scan.intensities = {5.f, 6.f, 7.f};
  EXPECT_EQ(RoundTrip(scan, big_endian), scan);

  sensor_msgs::MultiEchoLaserScan multi;
  multi.header = Header("laser");
  multi.angle_increment = 0.5f;
  multi.ranges.resize(3);
  multi.ranges[0].echoes = {1.f, 1.5f};
  multi.ranges[2].echoes = {3.f};
  multi.intensities.resize(1);
  multi.intensities[0].echoes = {100.f};
  EXPECT_EQ(RoundTrip(multi, big_endian), multi);

  sensor_msgs::CameraInfo info;
  info.header = Header("thermal");
  info.width = 160;
  info.height = 120;
  info.distortion_model = "plumb_bob";
  info.D = {0.1, -0.2, 0., 0., 0.01};
  info.K = {100., 0., 80., 0., 100., 60., 0., 0., 1.};
  info.P[11] = 2.;
  info.roi.do_rectify = 1;
  info.roi.width = 7;
  EXPECT_EQ(RoundTrip(info, big_endian), info);

  geometry_msgs::PoseStamped pose;
  pose.header = Header("map");
  pose.pose.position.z = 0.45;
  pose.pose.orientation.w = 1.;
  EXPECT_EQ(RoundTrip(pose, big_endian), pose);

  nav_msgs::OccupancyGrid grid;
  grid.header = Header("map");
  grid.info.map_load_time = ros::Time(5, 6);
  grid.info.resolution = 0.05f;
  grid.info.width = 2;
  grid.info.height = 2;
  grid.info.origin.position.x = -3.;
  grid.data = {-1, 0, 100, 50};
  EXPECT_EQ(RoundTrip(grid, big_endian), grid);

  sensor_msgs::PointCloud2 cloud;
  cloud.header = Header("map");
  cloud.height = 1;
  cloud.width = 1;
  cloud.fields.resize(2);
  cloud.fields[0].name = "x";
  cloud.fields[0].datatype = 7;
  cloud.fields[0].count = 1;
  cloud.fields[1].name = "temperature";
  cloud.fields[1].offset = 4;
  cloud.fields[1].datatype = 7;
  cloud.fields[1].count = 1;
  cloud.point_step = 8;
  cloud.row_step = 8;
  cloud.data = {0, 0, 128, 63, 0, 0, 200, 65};
  cloud.is_dense = 1;
  EXPECT_EQ(RoundTrip(cloud, big_endian), cloud);
}

INSTANTIATE_TEST_SUITE_P(Endianness, Ros2MessagesEndianTest,
                         ::testing::Values(false, true));

TEST(Ros2MessagesTest, EveryTruncationIsAnErrorNamingTheField) {
  const std::vector<uint8_t> bytes = EncodeRos2(TestOdometry());
  for (size_t size = 0; size + 1 < bytes.size(); ++size) {
    nav_msgs::Odometry decoded;
    const absl::Status status = DecodeRos2(bytes.data(), size, &decoded);
    ASSERT_TRUE(absl::IsDataLoss(status)) << size << ": " << status;
    if (size >= 4) {
      EXPECT_THAT(status.message(), HasSubstr("nav_msgs/msg/Odometry"));
      EXPECT_THAT(status.message(), HasSubstr("payload byte"));
    }
  }
}

TEST(Ros2MessagesTest, DamagedLengthsAreErrorsWithoutAllocating) {
  std::vector<uint8_t> bytes = EncodeRos2(TestImage());
  // The data sequence's count is the 4 bytes before its 12 bytes.
  const size_t count_at = bytes.size() - 12 - 4;
  const uint32_t huge = 0xfffffff0u;
  std::memcpy(bytes.data() + count_at, &huge, 4);
  sensor_msgs::Image decoded;
  absl::Status status = DecodeRos2(bytes.data(), bytes.size(), &decoded);
  EXPECT_TRUE(absl::IsDataLoss(status)) << status;
  EXPECT_THAT(status.message(), HasSubstr("'data'"));
  EXPECT_THAT(status.message(), HasSubstr("4294967280 elements"));

  bytes = EncodeRos2(TestImage());
  bytes[4 + 12 + 7] = 'x';  // frame_id's NUL
  status = DecodeRos2(bytes.data(), bytes.size(), &decoded);
  EXPECT_THAT(status.message(), HasSubstr("does not end with a NUL"));
}

TEST(Ros2MessagesTest, HeaderAndTrailingBytes) {
  std::vector<uint8_t> bytes = EncodeRos2(TestImu());
  sensor_msgs::Imu decoded;
  std::vector<uint8_t> bad = bytes;
  bad[0] = 0x80;
  EXPECT_THAT(DecodeRos2(bad.data(), bad.size(), &decoded).message(),
              HasSubstr("encapsulation header"));
  bad = bytes;
  bad.insert(bad.end(), {0, 0, 0});  // end padding
  EXPECT_TRUE(DecodeRos2(bad.data(), bad.size(), &decoded).ok());
  bad.push_back(7);
  EXPECT_THAT(DecodeRos2(bad.data(), bad.size(), &decoded).message(),
              HasSubstr("non-zero byte"));
  bad.insert(bad.end(), 8, 0);
  EXPECT_THAT(DecodeRos2(bad.data(), bad.size(), &decoded).message(),
              HasSubstr("bytes left after the last field"));
}

TEST(Ros2MessagesTest, NegativeStampIsARejection) {
  std::vector<uint8_t> bytes = EncodeRos2(TestImu());
  const int32_t sec = -5;
  std::memcpy(bytes.data() + 4, &sec, 4);
  sensor_msgs::Imu decoded;
  const absl::Status status = DecodeRos2(bytes.data(), bytes.size(), &decoded);
  EXPECT_TRUE(absl::IsInvalidArgument(status)) << status;
}

TEST(Ros2MessagesTest, EmptyStringOfLengthZeroIsAccepted) {
  CdrWriter writer;
  writer.Value("sec", int32_t{3});
  writer.Value("nanosec", uint32_t{4});
  writer.Value("frame_id", uint32_t{0});  // length 0: some writers do this
  std::vector<uint8_t> bytes = writer.Release();
  const std::vector<uint8_t> rest = EncodeRos2(TestImu());
  bytes.insert(bytes.end(), 4, 0);  // orientation.x aligns to 16
  // Everything after the frame_id "imu\0" of the full message.
  bytes.insert(bytes.end(), rest.begin() + 4 + 16, rest.end());
  sensor_msgs::Imu decoded;
  ASSERT_TRUE(DecodeRos2(bytes.data(), bytes.size(), &decoded).ok());
  EXPECT_EQ(decoded.header.frame_id, "");
  EXPECT_EQ(decoded.orientation.x, 0.125);
}

TEST(Ros2MessagesTest, DefinitionsNameTheirDependencies) {
  EXPECT_STREQ(Ros2TypeName<nav_msgs::Odometry>(), "nav_msgs/msg/Odometry");
  const std::string odometry = Ros2Definition<nav_msgs::Odometry>();
  EXPECT_THAT(odometry, HasSubstr("\nMSG: geometry_msgs/PoseWithCovariance\n"));
  EXPECT_THAT(odometry, HasSubstr("\nMSG: std_msgs/Header\n"));
  EXPECT_THAT(Ros2Definition<sensor_msgs::CameraInfo>(),
              HasSubstr("float64[9] k\n"));
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
