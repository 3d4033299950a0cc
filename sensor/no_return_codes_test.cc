#include "sensor/no_return_codes.h"

#include "gtest/gtest.h"

namespace thermal_slam {
namespace sensor {
namespace {

TEST(NoReturnCodesTest, MatchesOnlyWithinTheTolerance) {
  proto::LaserOptions laser;
  EXPECT_FALSE(IsNoReturnCode(laser, 32.767f));  // no codes: nothing matches
  laser.add_no_return_codes(32.763);
  laser.add_no_return_codes(32.767);
  laser.set_no_return_code_tolerance(0.0005);
  EXPECT_TRUE(IsNoReturnCode(laser, 32.767f));
  EXPECT_TRUE(IsNoReturnCode(laser, 32.763f));
  EXPECT_TRUE(IsNoReturnCode(laser, 32.7672f));
  // A centimetre-resolution scanner's real 32.76 m and the codes' neighbours.
  EXPECT_FALSE(IsNoReturnCode(laser, 32.76f));
  EXPECT_FALSE(IsNoReturnCode(laser, 32.765f));
  EXPECT_FALSE(IsNoReturnCode(laser, 1.f));
}

}  // namespace
}  // namespace sensor
}  // namespace thermal_slam
