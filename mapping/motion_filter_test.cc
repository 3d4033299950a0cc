#include "mapping/motion_filter.h"

#include <cmath>
#include <limits>
#include <string>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace mapping {
namespace {

TEST(MotionFilterTest, AcceptsOnlyDifferentPoses) {
  proto::MotionFilterOptions options;
  options.set_max_time_seconds(5.);
  options.set_max_distance_meters(0.2);
  options.set_max_angle_radians(0.1);
  MotionFilter filter(options);
  const common::Time t0 = common::TimeFromSeconds(100.);
  EXPECT_FALSE(
      filter.IsSimilar(t0, common::Rigid3d::Identity()));  // first is kept
  EXPECT_TRUE(filter.IsSimilar(t0 + common::FromSeconds(1.),
                               common::Rigid3d::Translation({0.1, 0., 0.})));
  EXPECT_FALSE(filter.IsSimilar(t0 + common::FromSeconds(2.),
                                common::Rigid3d::Translation({0.3, 0., 0.})));
  EXPECT_FALSE(filter.IsSimilar(
      t0 + common::FromSeconds(3.),
      common::Rigid3d::FromRollPitchYaw({0.3, 0., 0.}, 0., 0., 0.2)));
  EXPECT_FALSE(filter.IsSimilar(
      t0 + common::FromSeconds(9.),
      common::Rigid3d::FromRollPitchYaw({0.3, 0., 0.}, 0., 0., 0.2)));
  EXPECT_EQ(filter.num_total(), 5);
  EXPECT_EQ(filter.num_different(), 4);
}

TEST(MotionFilterTest, ValidatesOptions) {
  proto::MotionFilterOptions options;
  options.set_max_time_seconds(5.);
  options.set_max_distance_meters(0.2);
  options.set_max_angle_radians(0.1);
  EXPECT_TRUE(ValidateMotionFilterOptions(options).ok());
  options.set_max_time_seconds(std::numeric_limits<double>::infinity());
  EXPECT_TRUE(ValidateMotionFilterOptions(options).ok());  // no time limit
  options.set_max_distance_meters(-0.2);
  EXPECT_EQ(ValidateMotionFilterOptions(options).message(),
            "motion_filter.max_distance_meters: expected a number >= 0 "
            "(math.huge: no limit), got -0.2");
  options.set_max_distance_meters(0.2);
  options.set_max_angle_radians(std::nan(""));
  EXPECT_NE(ValidateMotionFilterOptions(options).message().find(
                "motion_filter.max_angle_radians"),
            std::string::npos);
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
