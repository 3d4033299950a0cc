#include "thermal_slam/curing/temperature_history.h"

#include <cmath>
#include <limits>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "thermal_slam/curing/curing_test_util.h"

namespace thermal_slam {
namespace curing {
namespace {

using testing::DefaultCuringOptions;
using ::testing::HasSubstr;
using testing::Hours;
using testing::MakeSample;

TEST(TemperatureHistoryTest, LinearAndPreviousInterpolation) {
  // 10 degC at 0 h, 20 degC at 10 h: at 4 h linear gives 10 + 0.4 * 10 = 14,
  // previous-value gives 10. The gap around 4 h is 10 h, 0 at a sample.
  proto::CuringOptions options = DefaultCuringOptions();
  const std::vector<Sample> samples = {MakeSample(1, 0., 10.),
                                       MakeSample(2, 10., 20.)};
  auto linear = BuildTemperatureHistory(samples, std::nullopt,
                                        options.interpolation(), "point 1");
  ASSERT_TRUE(linear.ok()) << linear.status();
  EXPECT_NEAR(*linear->TemperatureAt(Hours(4)), 14., 1e-6);
  EXPECT_NEAR(*linear->GapHoursAt(Hours(4)), 10., 1e-9);
  EXPECT_NEAR(*linear->GapHoursAt(Hours(10)), 0., 1e-9);
  EXPECT_FALSE(linear->TemperatureAt(Hours(11)).has_value());
  EXPECT_FALSE(linear->TemperatureAt(Hours(-1)).has_value());

  options.mutable_interpolation()->set_method(
      proto::CuringInterpolationOptions::PREVIOUS);
  auto previous = BuildTemperatureHistory(samples, std::nullopt,
                                          options.interpolation(), "point 1");
  ASSERT_TRUE(previous.ok());
  EXPECT_NEAR(*previous->TemperatureAt(Hours(4)), 10., 1e-6);
  EXPECT_NEAR(*previous->TemperatureAt(Hours(10)), 20., 1e-6);
}

TEST(TemperatureHistoryTest, BeforeTheFirstSample) {
  // Pour at -24 h, first sample 10 degC at 0 h. At -12 h: the ramp from the
  // placement temperature 20 degC gives (20 + 10) / 2 = 15; holding the first
  // sample gives 10; NO_VALUE starts the history at the first sample.
  proto::CuringOptions options = DefaultCuringOptions();
  const std::vector<Sample> samples = {MakeSample(1, 0., 10.),
                                       MakeSample(2, 24., 30.)};
  auto ramp = BuildTemperatureHistory(samples, Hours(-24),
                                      options.interpolation(), "point 1");
  ASSERT_TRUE(ramp.ok());
  ASSERT_EQ(ramp->knots().size(), 3u);
  EXPECT_FALSE(ramp->knots().front().measured);
  EXPECT_NEAR(*ramp->TemperatureAt(Hours(-12)), 15., 1e-6);

  options.mutable_interpolation()->set_before_first_sample(
      proto::CuringInterpolationOptions::HOLD_FIRST_SAMPLE);
  auto hold = BuildTemperatureHistory(samples, Hours(-24),
                                      options.interpolation(), "point 1");
  ASSERT_TRUE(hold.ok());
  EXPECT_NEAR(*hold->TemperatureAt(Hours(-12)), 10., 1e-6);

  options.mutable_interpolation()->set_before_first_sample(
      proto::CuringInterpolationOptions::NO_VALUE);
  auto none = BuildTemperatureHistory(samples, Hours(-24),
                                      options.interpolation(), "point 1");
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(none->start(), Hours(0));
  EXPECT_FALSE(none->TemperatureAt(Hours(-12)).has_value());
}

TEST(TemperatureHistoryTest, LongGapsIncludeTheTimeSinceTheLastSample) {
  // Samples at 0, 24 and 72 h, evaluated at 110 h, max gap 30 h: the gaps are
  // 24, 48 and 38 h; 48 (24 -> 72 h) and 38 (72 -> 110 h) are long.
  const proto::CuringOptions options = DefaultCuringOptions();
  auto history =
      BuildTemperatureHistory({MakeSample(1, 0., 20.), MakeSample(2, 24., 25.),
                               MakeSample(3, 72., 22.)},
                              std::nullopt, options.interpolation(), "point 1");
  ASSERT_TRUE(history.ok());
  const auto gaps = FindLongGaps(*history, Hours(110), options.interpolation());
  ASSERT_EQ(gaps.size(), 2u);
  EXPECT_NEAR(gaps[0].hours, 48., 1e-9);
  EXPECT_EQ(gaps[0].start, Hours(24));
  EXPECT_NEAR(gaps[1].hours, 38., 1e-9);
  EXPECT_EQ(gaps[1].end, Hours(110));
  EXPECT_NEAR(LongestGapHours(*history, Hours(110)), 48., 1e-9);
}

TEST(TemperatureHistoryTest, BadSamplesAreErrors) {
  const proto::CuringOptions options = DefaultCuringOptions();
  Sample nan = MakeSample(2, 5., 0.);
  nan.temperature = std::numeric_limits<float>::quiet_NaN();
  auto status =
      BuildTemperatureHistory({MakeSample(1, 0., 20.), nan}, std::nullopt,
                              options.interpolation(), "point 7")
          .status();
  EXPECT_THAT(status.message(), HasSubstr("point 7, sample 1 (session 2"));
  EXPECT_THAT(status.message(), HasSubstr("temperature nan"));

  status =
      BuildTemperatureHistory({MakeSample(1, 5., 20.), MakeSample(2, 5., 21.)},
                              std::nullopt, options.interpolation(), "point 7")
          .status();
  EXPECT_THAT(status.message(), HasSubstr("not after the previous sample"));

  status = BuildTemperatureHistory({MakeSample(1, -2., 20.)}, Hours(0),
                                   options.interpolation(), "point 7")
               .status();
  EXPECT_THAT(status.message(),
              HasSubstr("measured before the pour time 2026-06-01T08:00:00Z"));

  Sample negative_std = MakeSample(1, 1., 20.);
  negative_std.standard_deviation = -1.f;
  status = BuildTemperatureHistory({negative_std}, std::nullopt,
                                   options.interpolation(), "point 7")
               .status();
  EXPECT_THAT(status.message(), HasSubstr("standard deviation -1"));
}

}  // namespace
}  // namespace curing
}  // namespace thermal_slam
