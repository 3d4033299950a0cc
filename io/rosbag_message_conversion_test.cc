#include "io/rosbag_message_conversion.h"

#include <cmath>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace io {
namespace {

proto::LaserOptions Laser() {
  proto::LaserOptions laser;
  laser.set_topic("/scan");
  laser.set_min_range(0.1);
  laser.set_max_range(30.);
  return laser;
}

TEST(RosbagMessageConversionTest,
     MultiEchoTakesTheFirstEchoAndCountsMissingOnes) {
  sensor_msgs::MultiEchoLaserScan message;
  message.header.stamp = ros::Time(100, 5);
  message.header.frame_id = "laser";
  message.angle_min = -1.f;
  message.angle_increment = 0.5f;
  message.time_increment = 0.01f;
  message.range_min = 0.05f;
  message.range_max = 20.f;
  message.ranges.resize(4);
  message.intensities.resize(4);
  message.ranges[0].echoes = {2.f, 3.f};
  message.intensities[0].echoes = {7.f, 8.f};
  // Beam 1 has no echo at all.
  message.ranges[2].echoes = {std::nanf("")};
  message.intensities[2].echoes = {1.f};
  message.ranges[3].echoes = {4.f};
  std::map<std::string, int64_t> dropped;
  const auto scan = ConvertMultiEchoLaserScan(message, Laser(), &dropped);
  ASSERT_TRUE(scan.ok()) << scan.status();
  ASSERT_EQ(scan->beams.size(), 2u);
  EXPECT_FLOAT_EQ(scan->beams[0].range, 2.f);
  EXPECT_FLOAT_EQ(scan->beams[0].intensity, 7.f);
  EXPECT_FLOAT_EQ(scan->beams[0].angle, -1.f);
  EXPECT_FLOAT_EQ(scan->beams[1].range, 4.f);
  EXPECT_FLOAT_EQ(scan->beams[1].intensity, 0.f);  // no intensity echo
  EXPECT_FLOAT_EQ(scan->beams[1].angle, 0.5f);
  EXPECT_FLOAT_EQ(scan->beams[1].time_offset, 0.03f);
  EXPECT_EQ(dropped.at("no echo"), 1);
  int64_t total = 0;
  for (const auto& [reason, count] : dropped) total += count;
  EXPECT_EQ(total, 2);  // the missing echo and the NaN
  EXPECT_TRUE(scan->has_intensities);
}

// A scan stamped at 100 s, its beams 0.1 rad apart from angle 0, ranges valid
// from 0.05 m to 'range_max'.
template <typename ScanMessage>
ScanMessage ScanAt100Seconds(const float range_max) {
  ScanMessage message;
  message.header.stamp = ros::Time(100, 0);
  message.angle_min = 0.f;
  message.angle_increment = 0.1f;
  message.range_min = 0.05f;
  message.range_max = range_max;
  return message;
}

TEST(RosbagMessageConversionTest, NoReturnCodesAreDropped) {
  auto message = ScanAt100Seconds<sensor_msgs::LaserScan>(40.f);
  message.ranges = {5.f, 32.767f, 6.f};
  proto::LaserOptions laser = Laser();
  laser.set_max_range(40.);
  laser.add_no_return_codes(32.767);
  laser.set_no_return_code_tolerance(0.0005);
  std::map<std::string, int64_t> dropped;
  const auto scan = ConvertLaserScan(message, laser, &dropped);
  ASSERT_TRUE(scan.ok()) << scan.status();
  ASSERT_EQ(scan->beams.size(), 2u);
  EXPECT_FLOAT_EQ(scan->beams[1].range, 6.f);
  EXPECT_FLOAT_EQ(scan->beams[1].angle, 0.2f);
  EXPECT_EQ(dropped.at("a no-return code (laser.no_return_codes)"), 1);
}

TEST(RosbagMessageConversionTest, MultiEchoWithoutValidBeamsIsRejected) {
  auto message = ScanAt100Seconds<sensor_msgs::MultiEchoLaserScan>(20.f);
  message.ranges.resize(3);
  std::map<std::string, int64_t> dropped;
  EXPECT_FALSE(ConvertMultiEchoLaserScan(message, Laser(), &dropped).ok());
  EXPECT_EQ(dropped.at("no echo"), 3);
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
