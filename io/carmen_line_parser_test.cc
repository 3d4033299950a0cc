#include "io/carmen_line_parser.h"

#include <cmath>
#include <string>

#include "common/math.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace io {
namespace {

int64_t StampOf(const std::string& text) {
  const absl::StatusOr<CarmenStamp> stamp = ParseCarmenStamp(text);
  EXPECT_TRUE(stamp.ok()) << text << ": " << stamp.status();
  if (!stamp.ok() || !stamp->nanoseconds.has_value()) return -12345;
  return *stamp->nanoseconds;
}

TEST(ParseCarmenStampTest, KeepsEveryDecimalDigit) {
  EXPECT_EQ(StampOf("1134864629.895182"), int64_t{1134864629895182000});
  EXPECT_EQ(StampOf("1134864629.895183"), int64_t{1134864629895183000});
  EXPECT_EQ(StampOf("0.000246"), 246000);
  EXPECT_EQ(StampOf("156.315"), int64_t{156315000000});
  EXPECT_EQ(StampOf("0"), 0);
  EXPECT_EQ(StampOf("-0.042"), -42000000);
  EXPECT_EQ(StampOf("+2.5"), 2500000000);
  EXPECT_EQ(StampOf("7."), 7000000000);
  EXPECT_EQ(StampOf(".5"), 500000000);
}

TEST(ParseCarmenStampTest, ScientificNotationAndRounding) {
  EXPECT_EQ(StampOf("1.01893e+09"), int64_t{1018930000000000000});
  EXPECT_EQ(StampOf("4.29497e+09"), int64_t{4294970000000000000});
  EXPECT_EQ(StampOf("2E3"), int64_t{2000000000000});
  EXPECT_EQ(StampOf("3.44361e-86"), 0);
  EXPECT_EQ(StampOf("5.45506e-312"), 0);
  EXPECT_EQ(StampOf("0.0000000005"), 1);  // half a nanosecond rounds up
  EXPECT_EQ(StampOf("0.0000000004"), 0);
  EXPECT_EQ(StampOf("-0.0000000015"), -2);  // away from zero
  EXPECT_EQ(StampOf("1.9999999999"), 2000000000);
}

TEST(ParseCarmenStampTest, OutOfRangeIsNotAnError) {
  const absl::StatusOr<CarmenStamp> stamp = ParseCarmenStamp("1e30");
  ASSERT_TRUE(stamp.ok());
  EXPECT_FALSE(stamp->nanoseconds.has_value());
  const absl::StatusOr<CarmenStamp> big = ParseCarmenStamp("9300000000");
  ASSERT_TRUE(big.ok());
  EXPECT_FALSE(big->nanoseconds.has_value());
}

TEST(ParseCarmenStampTest, RejectsWhatIsNotADecimalNumber) {
  for (const char* text : {"", "-", "abc", "1.2.3", "nan", "inf", "1e", "1e+",
                           "12x", "0x10", "pippo", "1e5.5"}) {
    EXPECT_FALSE(ParseCarmenStamp(text).ok()) << text;
  }
}

TEST(SplitCarmenFieldsTest, DropsRepeatedBlanks) {
  const auto fields = SplitCarmenFields("  ODOM 1\t2  3 ");
  ASSERT_EQ(fields.size(), 4u);
  EXPECT_EQ(fields[0], "ODOM");
  EXPECT_EQ(fields[3], "3");
}

TEST(OldFormatGeometryTest, MatchesCarmensAssumption) {
  // 181 and 361 beams span -90..+90 degrees; 180 and 360 beams stop one step
  // short (carmen_laser_get_fov: 179 and 179.5 degrees).
  EXPECT_NEAR(kOldFormatStartAngle, -common::kPi / 2., 1e-15);
  EXPECT_NEAR(OldFormatAngularResolution(181) * 180, common::kPi, 1e-12);
  EXPECT_NEAR(OldFormatAngularResolution(180) * 179, common::DegToRad(179.),
              1e-12);
  EXPECT_NEAR(OldFormatAngularResolution(361) * 360, common::kPi, 1e-12);
  EXPECT_NEAR(OldFormatAngularResolution(360) * 359, common::DegToRad(179.5),
              1e-12);
  EXPECT_NEAR(OldFormatAngularResolution(401), common::DegToRad(0.25), 1e-12);
  EXPECT_NEAR(OldFormatAngularResolution(5), common::kPi / 4., 1e-12);
}

std::vector<absl::string_view> Fields(const std::string& line) {
  return SplitCarmenFields(line);
}

TEST(ParseOldFormatLaserLineTest, ReadsEveryField) {
  const std::string text =
      "FLASER 3 1.5 nan 2.25 10 20 0.5 11 21 0.25 1134864629.895182 b21 "
      "0.086295";
  const absl::StatusOr<CarmenLaserLine> line =
      ParseOldFormatLaserLine(Fields(text));
  ASSERT_TRUE(line.ok()) << line.status();
  EXPECT_EQ(line->message, "FLASER");
  ASSERT_EQ(line->ranges.size(), 3u);
  EXPECT_FLOAT_EQ(line->ranges[0], 1.5f);
  EXPECT_TRUE(std::isnan(line->ranges[1]));
  EXPECT_FLOAT_EQ(line->ranges[2], 2.25f);
  EXPECT_DOUBLE_EQ(line->laser_pose.x, 10.);
  EXPECT_DOUBLE_EQ(line->laser_pose.theta, 0.5);
  EXPECT_DOUBLE_EQ(line->robot_pose.y, 21.);
  EXPECT_DOUBLE_EQ(line->robot_pose.theta, 0.25);
  EXPECT_EQ(*line->ipc_timestamp.nanoseconds, int64_t{1134864629895182000});
  EXPECT_FALSE(line->maximum_range.has_value());
  EXPECT_NEAR(line->angular_resolution, common::kPi / 2., 1e-12);
}

TEST(ParseOldFormatLaserLineTest, RejectsBadLines) {
  // One range missing.
  auto short_line = ParseOldFormatLaserLine(
      Fields("FLASER 3 1.5 2.25 10 20 0.5 11 21 0.25 17.5 host 17.5"));
  ASSERT_FALSE(short_line.ok());
  EXPECT_NE(short_line.status().message().find("has 13 fields, expected 14"),
            std::string::npos)
      << short_line.status();
  // A pose that is not a number.
  auto bad_pose = ParseOldFormatLaserLine(
      Fields("FLASER 1 1.5 10 abc 0.5 11 21 0.25 17.5 host 17.5"));
  ASSERT_FALSE(bad_pose.ok());
  EXPECT_NE(bad_pose.status().message().find("laser pose y"), std::string::npos)
      << bad_pose.status();
  // A NaN pose is not accepted either.
  EXPECT_FALSE(ParseOldFormatLaserLine(
                   Fields("FLASER 1 1.5 10 nan 0.5 11 21 0.25 17.5 host 17.5"))
                   .ok());
  // A negative or non-integral count.
  EXPECT_FALSE(
      ParseOldFormatLaserLine(Fields("FLASER -1 0 0 0 0 0 0 1 h 1")).ok());
  EXPECT_FALSE(
      ParseOldFormatLaserLine(Fields("FLASER 1.5 0 0 0 0 0 0 0 1 h 1")).ok());
  EXPECT_FALSE(ParseOldFormatLaserLine(Fields("FLASER")).ok());
  // A range that is text.
  EXPECT_FALSE(ParseOldFormatLaserLine(
                   Fields("FLASER 1 far 10 20 0.5 11 21 0.25 17.5 host 17.5"))
                   .ok());
}

TEST(ParseRobotLaserLineTest, ReadsGeometryRemissionsAndPoses) {
  const std::string text =
      "ROBOTLASER1 0 -1.0 1.0 0.5 4.0 0.01 1 3 1 2 3 3 10 20 30 "
      "1.1 2.1 0.1 1.0 2.0 0.0 0.3 0.1 0.5 0.4 100000 42.000001 host 42.1";
  const absl::StatusOr<CarmenLaserLine> line =
      ParseRobotLaserLine(Fields(text));
  ASSERT_TRUE(line.ok()) << line.status();
  EXPECT_DOUBLE_EQ(line->start_angle, -1.0);
  EXPECT_DOUBLE_EQ(line->angular_resolution, 0.5);
  EXPECT_DOUBLE_EQ(*line->maximum_range, 4.0);
  ASSERT_EQ(line->remissions.size(), 3u);
  EXPECT_FLOAT_EQ(line->remissions[2], 30.f);
  EXPECT_DOUBLE_EQ(line->laser_pose.x, 1.1);
  EXPECT_DOUBLE_EQ(line->robot_pose.y, 2.0);
  EXPECT_EQ(*line->ipc_timestamp.nanoseconds, int64_t{42000001000});

  // Without remissions.
  const absl::StatusOr<CarmenLaserLine> plain = ParseRobotLaserLine(
      Fields("ROBOTLASER1 0 -1.0 1.0 0.5 4.0 0.01 0 2 1 2 0 1 2 0 1 2 0 0 0 0 "
             "0 0 7.5 host 7.5"));
  ASSERT_TRUE(plain.ok()) << plain.status();
  EXPECT_TRUE(plain->remissions.empty());
  // Zero angular resolution with several beams is not a scan.
  const auto zero_step = ParseRobotLaserLine(
      Fields("ROBOTLASER1 0 -1.0 1.0 0 4.0 0.01 0 2 1 2 0 1 2 0 1 2 0 0 0 0 "
             "0 0 7.5 host 7.5"));
  ASSERT_FALSE(zero_step.ok());
  EXPECT_NE(zero_step.status().message().find("angular_resolution"),
            std::string::npos);
  // A field missing.
  EXPECT_FALSE(ParseRobotLaserLine(
                   Fields("ROBOTLASER1 0 -1.0 1.0 0.5 4.0 0.01 0 2 1 2 0 1 2 "
                          "0 1 2 0 0 0 0 0 7.5 host 7.5"))
                   .ok());
}

TEST(ParseOdometryLineTest, ReadsAndRejects) {
  const auto line =
      ParseOdometryLine(Fields("ODOM 1 2 0.5 0.3 0.1 0 0.313517 pippo 0.3"));
  ASSERT_TRUE(line.ok()) << line.status();
  EXPECT_DOUBLE_EQ(line->pose.x, 1.);
  EXPECT_DOUBLE_EQ(line->pose.theta, 0.5);
  EXPECT_DOUBLE_EQ(line->translational_velocity, 0.3);
  EXPECT_EQ(*line->ipc_timestamp.nanoseconds, 313517000);
  EXPECT_FALSE(ParseOdometryLine(Fields("ODOM 1 2 0.5 0.3 0.1 0 0.3 p")).ok());
  const auto bad = ParseOdometryLine(Fields("ODOM 1 2 0.5 0.3 0.1 0 x p 0.3"));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("ipc_timestamp"), std::string::npos);
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
