#include "thermal_slam/curing/maturity.h"

#include <cmath>

#include "gtest/gtest.h"
#include "thermal_slam/curing/curing_test_util.h"

namespace thermal_slam {
namespace curing {
namespace {

using testing::DefaultCuringOptions;
using testing::Hours;

TemperatureHistory Linear(std::vector<TemperatureKnot> knots) {
  return TemperatureHistory(std::move(knots),
                            proto::CuringInterpolationOptions::LINEAR);
}

TEST(MaturityTest, NurseSaulAtConstantTemperature) {
  // 20 degC for 10 h, T0 = -10 degC: M = (20 - (-10)) * 10 = 300 degC h.
  // At T = T_ref = 20 degC the Arrhenius factor is exp(0) = 1: t_e = 10 h.
  const proto::CuringOptions options = DefaultCuringOptions();
  const auto curve =
      IntegrateMaturity(Linear({{Hours(0), 20.}, {Hours(10), 20.}}), Hours(10),
                        options.interpolation(), options.maturity());
  ASSERT_FALSE(curve.empty());
  EXPECT_EQ(curve.back().time, Hours(10));
  EXPECT_NEAR(curve.back().temperature_time_factor, 300., 1e-9);
  EXPECT_NEAR(curve.back().equivalent_age_hours, 10., 1e-9);
  // 10 h in 0.25 h steps, plus the zero sample at the start.
  EXPECT_EQ(curve.size(), 41u);
}

TEST(MaturityTest, EquivalentAgeAt30Degrees) {
  // E/R = 33500 / 8.314462618 = 4029.13 K;
  // 1/303.15 - 1/293.15 = -1.12526e-4 1/K;
  // factor = exp(4029.13 * 1.12526e-4) = exp(0.453382) = 1.573623;
  // 10 h at 30 degC: t_e = 15.73623 h; M = 40 * 10 = 400 degC h.
  const proto::CuringOptions options = DefaultCuringOptions();
  EXPECT_NEAR(ArrheniusAgeFactor(30., options.maturity()), 1.573623, 1e-6);
  const auto curve =
      IntegrateMaturity(Linear({{Hours(0), 30.}, {Hours(10), 30.}}), Hours(10),
                        options.interpolation(), options.maturity());
  EXPECT_NEAR(curve.back().equivalent_age_hours, 15.73623, 1e-5);
  EXPECT_NEAR(curve.back().temperature_time_factor, 400., 1e-9);
}

TEST(MaturityTest, IntervalsBelowDatumCountZero) {
  // -15 degC for 5 h (below T0 = -10: zero), then 10 degC for 5 h:
  // M = 0 + (10 + 10) * 5 = 100 degC h (PREVIOUS holds each value).
  const proto::CuringOptions options = DefaultCuringOptions();
  const TemperatureHistory history(
      {{Hours(0), -15.}, {Hours(5), 10.}, {Hours(10), 10.}},
      proto::CuringInterpolationOptions::PREVIOUS);
  const auto curve = IntegrateMaturity(
      history, Hours(10), options.interpolation(), options.maturity());
  EXPECT_NEAR(curve.back().temperature_time_factor, 100., 1e-9);
  EXPECT_NEAR(MaturityAt(curve, Hours(5)).temperature_time_factor, 0., 1e-9);
}

TEST(MaturityTest, LinearRampUsesSubIntervalAverages) {
  // 0 -> 20 degC over 4 h, 1 h steps: mid-interval temperatures 2.5, 7.5,
  // 12.5, 17.5; M = (12.5 + 17.5 + 22.5 + 27.5) * 1 = 80 degC h, the exact
  // integral of T + 10 on the line.
  proto::CuringOptions options = DefaultCuringOptions();
  options.mutable_interpolation()->set_integration_step_hours(1.);
  const auto curve =
      IntegrateMaturity(Linear({{Hours(0), 0.}, {Hours(4), 20.}}), Hours(4),
                        options.interpolation(), options.maturity());
  ASSERT_EQ(curve.size(), 5u);
  EXPECT_NEAR(curve[1].temperature_time_factor, 12.5, 1e-9);
  EXPECT_NEAR(curve.back().temperature_time_factor, 80., 1e-9);
  // Halfway between the samples at 1 h (12.5) and 2 h (30): 21.25.
  EXPECT_NEAR(MaturityAt(curve, Hours(1.5)).temperature_time_factor, 21.25,
              1e-9);
}

TEST(MaturityTest, RampThroughTheDatum) {
  // -20 -> 0 degC over 2 h, 0.5 h steps: mid temperatures -17.5, -12.5, -7.5,
  // -2.5; T - T0 = 0, 0, 2.5, 7.5; M = (2.5 + 7.5) * 0.5 = 5 degC h, equal
  // to the integral of 10 t - 10 from t = 1 to 2 h.
  proto::CuringOptions options = DefaultCuringOptions();
  options.mutable_interpolation()->set_integration_step_hours(0.5);
  const auto curve =
      IntegrateMaturity(Linear({{Hours(0), -20.}, {Hours(2), 0.}}), Hours(2),
                        options.interpolation(), options.maturity());
  EXPECT_NEAR(curve.back().temperature_time_factor, 5., 1e-9);
}

TEST(MaturityTest, FreieslebenHansenPedersenActivationEnergy) {
  // Below 20 degC: E = 33.5 + 1.47 (20 - T) kJ/mol; at 10 degC 48.2 kJ/mol.
  // Factor at 10 degC: exp(-48200 / 8.314462618 (1/283.15 - 1/293.15))
  //   = exp(-5797.13 * 1.20474e-4) = exp(-0.698403) = 0.497379
  // (0.615448 with the constant 33.5 kJ/mol). 5 h at 10 degC then 5 h at
  // 20 degC (PREVIOUS): t_e = 5 * 0.497379 + 5 * 1 = 7.486894 h.
  proto::CuringOptions options = DefaultCuringOptions();
  EXPECT_NEAR(ArrheniusAgeFactor(10., options.maturity()), 0.615448, 1e-6);
  options.mutable_maturity()->set_use_freiesleben_hansen_pedersen(true);
  EXPECT_DOUBLE_EQ(ActivationEnergy(10., options.maturity()), 48200.);
  EXPECT_DOUBLE_EQ(ActivationEnergy(25., options.maturity()), 33500.);
  EXPECT_NEAR(ArrheniusAgeFactor(10., options.maturity()), 0.497379, 1e-6);
  const TemperatureHistory history(
      {{Hours(0), 10.}, {Hours(5), 20.}, {Hours(10), 20.}},
      proto::CuringInterpolationOptions::PREVIOUS);
  const auto curve = IntegrateMaturity(
      history, Hours(10), options.interpolation(), options.maturity());
  EXPECT_NEAR(curve.back().equivalent_age_hours, 7.486894, 1e-5);
}

TEST(MaturityTest, StopsAtUntilAndAtTheLastKnot) {
  const proto::CuringOptions options = DefaultCuringOptions();
  const TemperatureHistory history =
      Linear({{Hours(0), 20.}, {Hours(10), 20.}});
  // Until 4 h: 30 * 4 = 120; until 15 h: only to the last sample, 300.
  EXPECT_NEAR(IntegrateMaturity(history, Hours(4), options.interpolation(),
                                options.maturity())
                  .back()
                  .temperature_time_factor,
              120., 1e-9);
  EXPECT_EQ(IntegrateMaturity(history, Hours(15), options.interpolation(),
                              options.maturity())
                .back()
                .time,
            Hours(10));
  EXPECT_TRUE(IntegrateMaturity(history, Hours(-1), options.interpolation(),
                                options.maturity())
                  .empty());
}

}  // namespace
}  // namespace curing
}  // namespace thermal_slam
