#include "thermal_slam/thermal/reference_temperatures.h"

#include <cmath>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace thermal {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

constexpr double kStart = 1780387200.;  // the session's first scan (s)
constexpr double kEnd = kStart + 360.;
// Between the grid's 0.112 m and 0.141 m neighbours: no ties at the edge.
constexpr double kRadius = 0.12;

common::Time At(double seconds) {
  return common::FromNanoseconds(std::llround(seconds * 1e9));
}

// The true field of a 10 m wall in the plane y = 0, z from 0 to 3 m: 20 degC
// at x = 0, one more per metre; the camera saw x at kStart + 30 x seconds.
double Truth(double x, double z) { return 20. + x + 0.2 * z; }
double ViewTime(double x) { return kStart + 30. * x; }

// A camera error M = gain * T + offset + drift * (t - kStart).
struct CameraError {
  double offset = 0.;
  double gain = 1.;
  double drift_per_10_min = 0.;
};
CameraError Error(double offset, double gain = 1., double drift = 0.) {
  CameraError error;
  error.offset = offset;
  error.gain = gain;
  error.drift_per_10_min = drift;
  return error;
}

// The map such a camera makes, a point every 5 cm.
std::vector<ThermalMapPoint> Map(const CameraError& error) {
  std::vector<ThermalMapPoint> points;
  for (int i = 0; i <= 200; ++i) {
    for (int k = 0; k <= 60; ++k) {
      const double x = 0.05 * i, z = 0.05 * k;
      ThermalMapPoint point;
      point.position = Eigen::Vector3f(x, 0.f, z);
      point.normal = Eigen::Vector2f(0.f, 1.f);
      point.temperature = static_cast<float>(
          error.gain * Truth(x, z) + error.offset +
          error.drift_per_10_min * (ViewTime(x) - kStart) / 600.);
      point.standard_deviation = 0.1f;
      point.num_views = 3;
      point.first_time = At(ViewTime(x) - 1.);
      point.last_time = At(ViewTime(x) + 1.);
      point.viewpoint_baseline = 1.f;
      points.push_back(point);
    }
  }
  return points;
}

// A CSV of probes at (x, 0, z), read at 'time' (default: mid-session), with
// the true temperature plus the probe's 'errors' (degC, none by default).
std::string Csv(const std::vector<std::pair<double, double>>& spots,
                double time = kStart + 100.,
                const std::vector<double>& errors = {}) {
  std::string text = "# contact thermometer, site frame = map frame\n";
  absl::StrAppend(&text, kReferenceTemperaturesHeader, "\n");
  for (size_t i = 0; i < spots.size(); ++i) {
    const auto& [x, z] = spots[i];
    absl::StrAppendFormat(&text, "%.3f,%.3f,0.02,%.3f,%.4f\n", time, x, z,
                          Truth(x, z) + (errors.empty() ? 0. : errors[i]));
  }
  return text;
}

// The fit with probes of the given accuracy (degC, the default's 0.5 unless
// given).
absl::StatusOr<TemperatureCorrection> Fit(
    const std::string& csv, const std::vector<ThermalMapPoint>& map,
    double reading_stddev = ProbeFitOptions().reading_stddev) {
  absl::StatusOr<ReferenceReadings> readings =
      ParseReferenceTemperatures("probes.csv", csv);
  if (!readings.ok()) return readings.status();
  ProbeFitOptions options;
  options.max_distance = kRadius;
  options.reading_stddev = reading_stddev;
  return FitReferenceTemperatures(*readings, map, At(kStart), At(kEnd),
                                  options);
}

// The largest error of the corrected map against the truth.
double MaxErrorAfter(const TemperatureCorrection& correction,
                     std::vector<ThermalMapPoint> map) {
  ApplyTemperatureCorrection(correction, &map);
  double worst = 0.;
  for (const ThermalMapPoint& point : map) {
    worst = std::max(worst,
                     std::abs(point.temperature -
                              Truth(point.position.x(), point.position.z())));
  }
  return worst;
}

TEST(ReferenceTemperaturesTest, OneProbeFixesTheOffset) {
  const std::vector<ThermalMapPoint> map = Map(Error(3.));
  const auto correction = Fit(Csv({{4., 1.5}}), map);
  ASSERT_TRUE(correction.ok()) << correction.status();
  EXPECT_FALSE(correction->fitted_gain);
  EXPECT_FALSE(correction->fitted_drift);
  EXPECT_EQ(correction->ModelName(), "offset");
  EXPECT_TRUE(correction->note.empty());
  EXPECT_NEAR(correction->offset, 3., 1e-4);
  EXPECT_NEAR(correction->gain, 1., 1e-12);
  EXPECT_NEAR(correction->drift_per_s, 0., 1e-12);
  EXPECT_NEAR(correction->offset_stddev, 0.5, 1e-9);  // the probe's
  ASSERT_EQ(correction->probes.size(), 1u);
  EXPECT_EQ(correction->probes[0].line, 3);
  EXPECT_NEAR(correction->probes[0].residual(), 0., 1e-4);
  EXPECT_GT(correction->probes[0].num_points, 5);
  EXPECT_LT(MaxErrorAfter(*correction, map), 1e-4);
}

TEST(ReferenceTemperaturesTest, OneProbeLeavesAGainErrorAwayFromIt) {
  const std::vector<ThermalMapPoint> map = Map(Error(3., 1.02));
  const auto correction = Fit(Csv({{4., 1.5}}), map);
  ASSERT_TRUE(correction.ok()) << correction.status();
  // Right at the probe, 2 % of the temperature difference elsewhere.
  EXPECT_NEAR(correction->probes[0].residual(), 0., 1e-4);
  EXPECT_NEAR(MaxErrorAfter(*correction, map), 0.02 * (6. + 0.3), 1e-3);
}

// Two probes seen at one time (x = 5 m), 0.4 degC apart (away from the wall's
// edges, where the map's mean around a probe is not centred on it): to
// +-0.001 degC they fix the gain, not the drift; to a logger's +-0.5 degC
// they cannot fix the gain (from them alone it would be +-1.8), and it stays
// at the prior's 1.
TEST(ReferenceTemperaturesTest, TheGainIsFittedWhereTheProbesDetermineIt) {
  const std::vector<ThermalMapPoint> map = Map(Error(3., 1.02));
  const std::string csv = Csv({{5., 0.5}, {5., 2.5}});
  const auto precise = Fit(csv, map, 0.001);
  ASSERT_TRUE(precise.ok()) << precise.status();
  EXPECT_TRUE(precise->fitted_gain);
  EXPECT_FALSE(precise->fitted_drift);
  EXPECT_EQ(precise->ModelName(), "offset and gain");
  EXPECT_THAT(precise->note,
              HasSubstr("drift (prior 0 +- 1.0 degC per 10 min)"));
  EXPECT_LT(precise->gain_stddev, 0.01);
  EXPECT_NEAR(precise->gain, 1.02, 3. * precise->gain_stddev);
  EXPECT_LT(MaxErrorAfter(*precise, map), 0.01);

  const auto logger = Fit(csv, map);
  ASSERT_TRUE(logger.ok()) << logger.status();
  EXPECT_FALSE(logger->fitted_gain);
  EXPECT_EQ(logger->ModelName(), "offset");
  EXPECT_THAT(logger->note, HasSubstr("gain (prior 1 +- 0.050)"));
  EXPECT_NEAR(logger->gain, 1., 0.001);
  EXPECT_GT(logger->gain_stddev, 0.045);
  // What a gain of 1 leaves, 2 % of the largest distance from the probes'
  // mean temperature (25.3 degC) on the wall (20 to 30.6 degC).
  EXPECT_LT(MaxErrorAfter(*logger, map), 0.02 * 5.4);
}

// On this wall the camera saw warm spots late (view time and temperature
// both grow with x), so gain and drift trade against each other. Probes
// within their +-0.3 degC then once gave a drift of 36 degC per 10 min and a
// gain of -0.8 by least squares; the priors keep both where the camera's
// spec puts them, and the map stays right.
TEST(ReferenceTemperaturesTest, GainAndDriftThatTradeStayNearTheirPriors) {
  const std::vector<ThermalMapPoint> map = Map(Error(3.));
  const auto correction =
      Fit(Csv({{1., 0.5}, {3., 2.}, {5., 1.}, {7., 2.5}, {9., 0.5}},
              kStart + 100., {0.3, -0.3, 0.3, -0.3, 0.3}),
          map, 0.3);
  ASSERT_TRUE(correction.ok()) << correction.status();
  EXPECT_THAT(correction->note, Not(HasSubstr("worse than stated")));
  EXPECT_FALSE(correction->fitted_drift);
  EXPECT_NEAR(correction->gain, 1., 2. * kGainPriorStddev);
  EXPECT_LT(std::abs(600. * correction->drift_per_s),
            2. * kDriftPriorStddevCelsiusPer10Min);
  EXPECT_LT(MaxErrorAfter(*correction, map), 0.5);
  // The same probes stated as +-0.05 degC: their residuals say otherwise.
  const auto overstated =
      Fit(Csv({{1., 0.5}, {3., 2.}, {5., 1.}, {7., 2.5}, {9., 0.5}},
              kStart + 100., {0.3, -0.3, 0.3, -0.3, 0.3}),
          map, 0.05);
  ASSERT_TRUE(overstated.ok()) << overstated.status();
  EXPECT_THAT(overstated->note, HasSubstr("worse than stated"));
}

// Precise probes at three temperatures, seen 30, 150 and 270 s after the
// start, separate gain and drift (the middle one is 0.4 degC off the line
// through the others).
TEST(ReferenceTemperaturesTest, ThreeProbesSeenAtDistinctTimesFitTheDrift) {
  const std::vector<ThermalMapPoint> map = Map(Error(3., 1.02, 0.5));
  const auto correction =
      Fit(Csv({{1., 0.5}, {5., 2.5}, {9., 0.5}}), map, 0.001);
  ASSERT_TRUE(correction.ok()) << correction.status();
  EXPECT_TRUE(correction->fitted_gain);
  EXPECT_TRUE(correction->fitted_drift);
  EXPECT_EQ(correction->ModelName(), "offset, gain and drift");
  EXPECT_TRUE(correction->note.empty());
  EXPECT_NEAR(correction->gain, 1.02, 3. * correction->gain_stddev);
  EXPECT_NEAR(correction->drift_per_s, 0.5 / 600.,
              3. * correction->drift_stddev_per_s);
  EXPECT_LT(MaxErrorAfter(*correction, map), 0.01);
  // A fourth probe: more readings than parameters, residuals still small.
  const auto four =
      Fit(Csv({{1., 0.5}, {5., 2.5}, {9., 0.5}, {7., 1.5}}), map, 0.001);
  ASSERT_TRUE(four.ok());
  EXPECT_LT(four->RmsResidual(), 0.005);
}

TEST(ReferenceTemperaturesTest, AProbeFarFromTheWallsNamesItsLine) {
  const std::vector<ThermalMapPoint> map = Map(Error(0.));
  std::string csv = Csv({{4., 1.5}});
  absl::StrAppendFormat(&csv, "%.3f,4.0,0.5,1.5,21.0\n", kStart + 10.);
  const auto correction = Fit(csv, map);
  ASSERT_FALSE(correction.ok());
  EXPECT_THAT(correction.status().message(), HasSubstr("probes.csv:4:"));
  EXPECT_THAT(correction.status().message(),
              HasSubstr("0.500 m from the nearest wall point"));
  EXPECT_THAT(correction.status().message(), HasSubstr("within 0.120 m"));
}

TEST(ReferenceTemperaturesTest, AProbeOutsideTheSessionNamesItsLine) {
  const std::vector<ThermalMapPoint> map = Map(Error(0.));
  for (const double time : {kStart - 1., kEnd + 0.5}) {
    const auto correction = Fit(Csv({{4., 1.5}}, time), map);
    ASSERT_FALSE(correction.ok());
    EXPECT_THAT(correction.status().message(), HasSubstr("probes.csv:3:"));
    EXPECT_THAT(correction.status().message(),
                HasSubstr("outside the session"));
  }
  EXPECT_TRUE(Fit(Csv({{4., 1.5}}, kStart), map).ok());
  EXPECT_TRUE(Fit(Csv({{4., 1.5}}, kEnd), map).ok());
}

TEST(ReferenceTemperaturesTest, MalformedCsvNamesLineAndColumn) {
  const auto error = [](const std::string& text) {
    const absl::StatusOr<ReferenceReadings> readings =
        ParseReferenceTemperatures("probes.csv", text);
    EXPECT_FALSE(readings.ok());
    return std::string(readings.status().message());
  };
  EXPECT_THAT(error("time,x,y,temperature\n1,2,3,4\n"),
              HasSubstr("probes.csv:1: expected the header "
                        "\"time,x,y,z,temperature_c\""));
  EXPECT_THAT(error("time,x,y,z,temperature_c\n1,2,3,4,5\n\n1,2,3,4\n"),
              HasSubstr("probes.csv:4: expected 5 columns"));
  EXPECT_THAT(error("time,x,y,z,temperature_c\n1,2,abc,4,5\n"),
              HasSubstr("probes.csv:2: column 3 (y): expected a finite "
                        "number, got \"abc\""));
  EXPECT_THAT(error("time,x,y,z,temperature_c\n1,2,3,4,nan\n"),
              HasSubstr("probes.csv:2: column 5 (temperature_c)"));
  EXPECT_THAT(error("time,x,y,z,temperature_c\n1,2,3,4,-300\n"),
              HasSubstr("probes.csv:2: column 5 (temperature_c): expected "
                        "degC above -273.15"));
  EXPECT_THAT(error("# nothing\ntime,x,y,z,temperature_c\n"),
              HasSubstr("probes.csv: no readings"));
  EXPECT_THAT(
      std::string(
          ReadReferenceTemperatures("/no/such/probes.csv").status().message()),
      HasSubstr("/no/such/probes.csv"));
  const absl::StatusOr<ReferenceReadings> ok = ParseReferenceTemperatures(
      "probes.csv",
      " time,x,y,z,temperature_c \r\n1780387300, 1, 2, 0.5, 21.5\r\n");
  ASSERT_TRUE(ok.ok()) << ok.status();
  ASSERT_EQ(ok->readings.size(), 1u);
  EXPECT_EQ(ok->readings[0].line, 2);
  EXPECT_EQ(ok->readings[0].time_s, 1780387300.);
  EXPECT_EQ(ok->readings[0].position, Eigen::Vector3d(1., 2., 0.5));
  EXPECT_EQ(ok->readings[0].temperature, 21.5);
}

TEST(ReferenceTemperaturesTest, CommentAndSummaryShowEveryResidual) {
  const std::vector<ThermalMapPoint> map = Map(Error(3., 1.02));
  const auto correction = Fit(Csv({{1., 1.}, {9., 2.}}), map);
  ASSERT_TRUE(correction.ok());
  const std::string comment = TemperatureCorrectionComment(*correction);
  EXPECT_THAT(comment, HasSubstr("fitted offset; "));
  EXPECT_THAT(comment, HasSubstr("a MAP fit with the camera's priors"));
  EXPECT_THAT(comment, HasSubstr("probe line 3 at (1.000, 0.020, 1.000)"));
  EXPECT_THAT(comment, HasSubstr("probe line 4 at (9.000, 0.020, 2.000)"));
  EXPECT_THAT(comment, HasSubstr("after the correction, residual "));
  const std::string summary = TemperatureCorrectionSummary(*correction);
  EXPECT_THAT(summary, HasSubstr("line 3 (1.00, 0.02, 1.00): probe 21.20 degC, "
                                 "map 24.62 -> "));
  EXPECT_THAT(summary, HasSubstr("gain 1.0"));
  EXPECT_THAT(summary, HasSubstr(" +- "));
  EXPECT_THAT(summary, HasSubstr("line 4"));
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
