#include "io/carmen_line_clock.h"

#include <vector>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace io {
namespace {

constexpr int64_t kMs = 1000000;
constexpr int64_t kS = 1000000000;

class CarmenLineClockTest : public ::testing::Test {
 protected:
  CarmenLineClockTest()
      : clock_(common::Duration(kMs), common::Duration(60 * kS)) {
    clock_.StartFile();
  }
  int64_t Stamp(std::optional<int64_t> raw, bool expect_trusted) {
    bool trusted = !expect_trusted;
    const int64_t time = common::ToNanoseconds(clock_.Stamp(raw, &trusted));
    EXPECT_EQ(trusted, expect_trusted) << (raw ? *raw : -1);
    return time;
  }
  CarmenLineClock clock_;
};

TEST_F(CarmenLineClockTest, IncreasingStampsAreKeptExactly) {
  EXPECT_EQ(Stamp(1134864629895182000, true), 1134864629895182000);
  EXPECT_EQ(Stamp(1134864630105179000, true), 1134864630105179000);
  EXPECT_EQ(Stamp(1134864630105179001, true), 1134864630105179001);
}

TEST_F(CarmenLineClockTest, EqualAndBackwardStampsStepForward) {
  EXPECT_EQ(Stamp(21 * kS, true), 21 * kS);
  EXPECT_EQ(Stamp(21 * kS, false), 21 * kS + kMs);  // same stamp
  EXPECT_EQ(Stamp(0, false), 21 * kS + 2 * kMs);    // backwards
  EXPECT_EQ(Stamp(-5 * kS, false), 21 * kS + 3 * kMs);
  EXPECT_EQ(Stamp(std::nullopt, false), 21 * kS + 4 * kMs);
  // The log's own difference to the last trusted stamp is kept.
  EXPECT_EQ(Stamp(21 * kS + 80 * kMs, true), 21 * kS + 80 * kMs);
  // ... unless that is not after the previous stamp.
  EXPECT_EQ(Stamp(21 * kS + 80 * kMs, false), 21 * kS + 81 * kMs);
  EXPECT_EQ(Stamp(21 * kS + 81 * kMs, true), 21 * kS + 82 * kMs);
}

TEST_F(CarmenLineClockTest, CoarseClockRestartsInsteadOfJumping) {
  // Stamps written with 6 significant digits: 1.01893e+09, then 1.01894e+09.
  const int64_t first = 1018930000 * kS;
  EXPECT_EQ(Stamp(first, true), first);
  for (int i = 1; i <= 100; ++i)
    EXPECT_EQ(Stamp(first, false), first + i * kMs);
  EXPECT_EQ(Stamp(first + 10000 * kS, false), first + 101 * kMs);
  EXPECT_EQ(Stamp(first + 10000 * kS, false), first + 102 * kMs);
  // A plausible step after the restart is kept again.
  EXPECT_EQ(Stamp(first + 10000 * kS + kS, true), first + 101 * kMs + kS);
}

TEST_F(CarmenLineClockTest, NextFileContinuesTheClock) {
  EXPECT_EQ(Stamp(100 * kS, true), 100 * kS);
  EXPECT_EQ(Stamp(130 * kS, true), 130 * kS);
  // A second log starting at 0 again.
  clock_.StartFile();
  EXPECT_EQ(Stamp(0, false), 130 * kS + kMs);
  EXPECT_EQ(Stamp(5 * kS, true), 135 * kS + kMs);
  // A third whose clock continues after the second's: kept as is.
  clock_.StartFile();
  EXPECT_EQ(Stamp(300 * kS, true), 300 * kS);
}

TEST(CarmenLineClockFirstStampTest, UnusableFirstStampStartsAtZero) {
  CarmenLineClock clock(common::Duration(kMs), common::Duration(60 * kS));
  clock.StartFile();
  bool trusted = true;
  EXPECT_EQ(common::ToNanoseconds(clock.Stamp(-42 * kMs, &trusted)), 0);
  EXPECT_FALSE(trusted);
  EXPECT_EQ(common::ToNanoseconds(clock.Stamp(3 * kS, &trusted)), 3 * kS);
  EXPECT_TRUE(trusted);
}

TEST(CarmenLineClockFirstStampTest, GarbageJumpAfterUnusableStampsSteps) {
  // infinite-corridor-corrected.log: negative stamps, then 4294967295 s (a
  // wrapped unsigned clock) for every later line.
  CarmenLineClock clock(common::Duration(kMs), common::Duration(60 * kS));
  clock.StartFile();
  bool trusted = true;
  EXPECT_EQ(common::ToNanoseconds(clock.Stamp(-446 * kMs, &trusted)), 0);
  EXPECT_EQ(common::ToNanoseconds(clock.Stamp(-913 * kMs, &trusted)), kMs);
  const int64_t wrapped = 4294967295 * kS;
  EXPECT_EQ(common::ToNanoseconds(clock.Stamp(wrapped, &trusted)), 2 * kMs);
  EXPECT_FALSE(trusted);
  EXPECT_EQ(common::ToNanoseconds(clock.Stamp(wrapped, &trusted)), 3 * kMs);
  // Its own steps are kept again.
  EXPECT_EQ(common::ToNanoseconds(clock.Stamp(wrapped + kS, &trusted)),
            2 * kMs + kS);
  EXPECT_TRUE(trusted);
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
