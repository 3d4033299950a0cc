#include "common/time.h"

#include "gtest/gtest.h"

namespace thermal_slam {
namespace common {
namespace {

TEST(TimeTest, RosRoundTrip) {
  const Time time = FromRos(1700000000u, 123456789u);
  uint32_t sec = 0, nsec = 0;
  ToRos(time, &sec, &nsec);
  EXPECT_EQ(sec, 1700000000u);
  EXPECT_EQ(nsec, 123456789u);
  EXPECT_EQ(ToNanoseconds(time), int64_t{1700000000123456789});
}

TEST(TimeTest, SecondsConversions) {
  EXPECT_EQ(FromSeconds(1.5).count(), 1500000000);
  EXPECT_DOUBLE_EQ(ToSeconds(FromSeconds(-0.25)), -0.25);
  const Time time = TimeFromSeconds(1234.000000001);
  EXPECT_NEAR(ToSeconds(time), 1234.000000001, 1e-9);
  EXPECT_EQ(FromNanoseconds(ToNanoseconds(time)), time);
}

TEST(TimeTest, ToStringHasNanosecondPrecision) {
  EXPECT_EQ(ToString(FromRos(12, 5)), "12.000000005");
  EXPECT_EQ(ToString(FromNanoseconds(-1)), "-1.999999999");
}

TEST(TimeTest, ArithmeticIsInNanoseconds) {
  const Time a = FromRos(10, 0);
  const Time b = a + FromSeconds(0.1);
  EXPECT_EQ((b - a).count(), 100000000);
  EXPECT_LT(a, b);
}

}  // namespace
}  // namespace common
}  // namespace thermal_slam
