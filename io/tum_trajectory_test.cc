#include "io/tum_trajectory.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace io {
namespace {

using ::testing::HasSubstr;

TEST(TumTrajectoryTest, RoundTripsWithNanosecondStamps) {
  const std::vector<TimedPose> poses = {
      {common::FromNanoseconds(1780387200123456789LL),
       common::Rigid3d::FromRollPitchYaw({1.5, -2.25, 0.4}, 0.02, -0.03, 1.2)},
      {common::FromNanoseconds(1780387200128456789LL),
       common::Rigid3d::Identity()},
  };
  const std::string path = ::testing::TempDir() + "/trajectory.tum";
  ASSERT_TRUE(WriteTumTrajectory(path, poses).ok());
  const auto read = ReadTumTrajectory(path);
  ASSERT_TRUE(read.ok()) << read.status();
  ASSERT_EQ(read->size(), 2u);
  EXPECT_EQ((*read)[0].time, poses[0].time);
  EXPECT_EQ((*read)[1].time, poses[1].time);
  EXPECT_LT(
      ((*read)[0].pose.translation() - poses[0].pose.translation()).norm(),
      1e-8);
  EXPECT_LT(
      (*read)[0].pose.rotation().angularDistance(poses[0].pose.rotation()),
      1e-8);
  EXPECT_EQ(ToTumLine(poses[1]).substr(0, 21), "1780387200.128456789 ");
}

TEST(TumTrajectoryTest, CommentsAndOtherStampFormats) {
  const auto poses = ParseTumTrajectory(
      "# t x y z qx qy qz qw\n\n1.5 0 0 0 0 0 0 1\n2 1 2 3 0 0 0.7071068 "
      "0.7071068\n"
      "1e1 0 0 0 0 0 0 1\n",
      "f.tum");
  ASSERT_TRUE(poses.ok()) << poses.status();
  ASSERT_EQ(poses->size(), 3u);
  EXPECT_EQ(common::ToNanoseconds((*poses)[0].time), 1500000000);
  EXPECT_EQ(common::ToNanoseconds((*poses)[2].time), 10000000000);
}

TEST(TumTrajectoryTest, MalformedLinesNameTheirLineNumber) {
  const auto fields =
      ParseTumTrajectory("1 0 0 0 0 0 0 1\n2 0 0 0 0 0 1\n", "f.tum");
  ASSERT_FALSE(fields.ok());
  EXPECT_THAT(fields.status().message(),
              AllOf(HasSubstr("f.tum:2"), HasSubstr("expected 8 fields"),
                    HasSubstr("found 7")));
  const auto number = ParseTumTrajectory("# c\n1 0 x 0 0 0 0 1\n", "g.tum");
  ASSERT_FALSE(number.ok());
  EXPECT_THAT(number.status().message(),
              AllOf(HasSubstr("g.tum:2"), HasSubstr("'x'")));
  const auto nan = ParseTumTrajectory("1 0 nan 0 0 0 0 1\n", "h.tum");
  EXPECT_FALSE(nan.ok());
  const auto quaternion = ParseTumTrajectory("1 0 0 0 0 0 0 0.5\n", "q.tum");
  ASSERT_FALSE(quaternion.ok());
  EXPECT_THAT(quaternion.status().message(), HasSubstr("quaternion norm 0.5"));
  const auto stamp = ParseTumTrajectory("-3 0 0 0 0 0 0 1\n", "s.tum");
  ASSERT_FALSE(stamp.ok());
  EXPECT_THAT(stamp.status().message(), HasSubstr("bad time stamp"));
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
