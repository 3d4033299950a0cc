#include "io/rosbag_writer.h"

#include <filesystem>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace io {
namespace {

using ::testing::HasSubstr;

// Reading the bags back is checked by Python's rosbag in
// tests/simulate_command_test.cc; here: the writer's own contract.
TEST(RosbagWriterTest, BagAppearsOnlyWhenClosed) {
  const std::string path = ::testing::TempDir() + "/writer_test.bag";
  std::filesystem::remove(path);
  auto writer = RosbagWriter::Open(path, RosbagWriter::Compression::kLz4);
  ASSERT_TRUE(writer.ok()) << writer.status();
  sensor::ImuData imu;
  imu.time = common::FromNanoseconds(1780387200000000000LL);
  imu.frame_id = "imu";
  ASSERT_TRUE((*writer)->WriteImu("/imu", imu).ok());
  EXPECT_FALSE(std::filesystem::exists(path));
  ASSERT_TRUE((*writer)->Close().ok());
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_EQ((*writer)->messages_written(), 1);
  EXPECT_EQ((*writer)->WriteImu("/imu", imu).code(),
            absl::StatusCode::kFailedPrecondition);
}

TEST(RosbagWriterTest, RejectsWhatROSCannotHold) {
  const std::string path = ::testing::TempDir() + "/writer_reject.bag";
  auto writer = RosbagWriter::Open(path, RosbagWriter::Compression::kNone);
  ASSERT_TRUE(writer.ok()) << writer.status();
  sensor::ThermalImage image;
  image.time = common::FromNanoseconds(1780387200000000000LL);
  image.pixels = cv::Mat(2, 2, CV_8UC3);
  EXPECT_THAT((*writer)->WriteThermalImage("/thermal", image).message(),
              HasSubstr("cannot write an image of OpenCV type"));
  sensor::ImuData imu;  // stamp 0
  EXPECT_THAT((*writer)->WriteImu("/imu", imu).message(),
              HasSubstr("zero stamp"));
  writer->reset();  // an unclosed bag is discarded
  EXPECT_FALSE(std::filesystem::exists(path + ".active"));
}

TEST(RosbagWriterTest, UnwritableDirectoryIsAnError) {
  const auto writer = RosbagWriter::Open("/nonexistent/dir/x.bag",
                                         RosbagWriter::Compression::kNone);
  ASSERT_FALSE(writer.ok());
  EXPECT_THAT(writer.status().message(), HasSubstr("/nonexistent/dir/x.bag"));
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
