#include "thermal_slam/curing/strength.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "thermal_slam/curing/curing_test_util.h"

namespace thermal_slam {
namespace curing {
namespace {

using testing::DefaultCuringOptions;
using testing::Hours;

TEST(StrengthTest, Logarithmic) {
  // 7 days at 20 degC: M = 30 * 168 = 5040 degC h, ln(5040) = 8.525161;
  // S = -36.5 + 7.2 * 8.525161 = 24.88116 MPa.
  const proto::CuringOptions options = DefaultCuringOptions();
  EXPECT_NEAR(EstimateStrength({Hours(0), 5040., 168.}, options.strength()),
              24.88116, 1e-5);
  // The line is negative below exp(36.5 / 7.2) = 159 degC h: 0.
  EXPECT_EQ(EstimateStrength({Hours(0), 100., 3.}, options.strength()), 0.);
  EXPECT_EQ(EstimateStrength({Hours(0), 0., 0.}, options.strength()), 0.);
}

TEST(StrengthTest, Hyperbolic) {
  // S_u = 40 MPa, k = 0.0125 1/h, t_0 = 6 h, t_e = 168 h:
  // k (t_e - t_0) = 0.0125 * 162 = 2.025; S = 40 * 2.025 / 3.025 = 26.77686.
  proto::CuringOptions options = DefaultCuringOptions();
  options.mutable_strength()->set_form(
      proto::StrengthCalibrationOptions::HYPERBOLIC);
  EXPECT_NEAR(EstimateStrength({Hours(0), 0., 168.}, options.strength()),
              26.77686, 1e-5);
  EXPECT_EQ(EstimateStrength({Hours(0), 0., 5.}, options.strength()), 0.);
}

TEST(StrengthTest, TimeAtRequiredStrength) {
  // Constant 20 degC from the pour, logarithmic: S = 5 MPa when
  // ln M = (5 + 36.5) / 7.2 = 5.763889, M = 318.585 degC h, t = M / 30 =
  // 10.6195 h after the pour.
  const proto::CuringOptions options = DefaultCuringOptions();
  const TemperatureHistory history({{Hours(0), 20.}, {Hours(48), 20.}},
                                   proto::CuringInterpolationOptions::LINEAR);
  const auto curve = IntegrateMaturity(
      history, Hours(48), options.interpolation(), options.maturity());
  const auto reached = TimeAtRequiredStrength(curve, options.strength());
  ASSERT_TRUE(reached.has_value());
  EXPECT_NEAR(common::ToSeconds(*reached - Hours(0)) / 3600., 10.6195, 0.005);
  // Not reached in 5 h.
  const auto short_curve = IntegrateMaturity(
      history, Hours(5), options.interpolation(), options.maturity());
  EXPECT_FALSE(
      TimeAtRequiredStrength(short_curve, options.strength()).has_value());
}

TEST(StrengthTest, BadCalibrationIsAnError) {
  proto::CuringOptions options = DefaultCuringOptions();
  options.mutable_strength()->set_log_b(-1.);
  EXPECT_THAT(CheckStrengthCalibration(options.strength()).message(),
              ::testing::HasSubstr("strength.log_b = -1"));
}

}  // namespace
}  // namespace curing
}  // namespace thermal_slam
