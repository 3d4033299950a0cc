#include "mapping/pose_graph/fixed_ratio_sampler.h"

#include "gtest/gtest.h"

namespace thermal_slam {
namespace mapping {
namespace {

TEST(FixedRatioSamplerTest, TakesTheRatio) {
  FixedRatioSampler sampler(0.3);
  int taken = 0;
  for (int i = 0; i < 1000; ++i) taken += sampler.Pulse() ? 1 : 0;
  EXPECT_NEAR(taken, 300, 1);
}

TEST(FixedRatioSamplerTest, AllAndNothing) {
  FixedRatioSampler first(0.01);
  EXPECT_TRUE(first.Pulse());
  EXPECT_FALSE(first.Pulse());
  FixedRatioSampler all(1.);
  FixedRatioSampler none(0.);
  for (int i = 0; i < 10; ++i) {
    EXPECT_TRUE(all.Pulse());
    EXPECT_FALSE(none.Pulse());
  }
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
