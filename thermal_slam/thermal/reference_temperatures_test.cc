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
// the true temperature.
std::string Csv(const std::vector<std::pair<double, double>>& spots,
                double time = kStart + 100.) {
  std::string text = "# contact thermometer, site frame = map frame\n";
  absl::StrAppend(&text, kReferenceTemperaturesHeader, "\n");
  for (const auto& [x, z] : spots) {
    absl::StrAppendFormat(&text, "%.3f,%.3f,0.02,%.3f,%.4f\n", time, x, z,
                          Truth(x, z));
  }
  return text;
}

absl::StatusOr<TemperatureCorrection> Fit(
    const std::string& csv, const std::vector<ThermalMapPoint>& map) {
  absl::StatusOr<ReferenceReadings> readings =
      ParseReferenceTemperatures("probes.csv", csv);
  if (!readings.ok()) return readings.status();
  return FitReferenceTemperatures(*readings, map, At(kStart), At(kEnd),
                                  kRadius);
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
  EXPECT_NEAR(correction->offset, 3., 1e-4);
  EXPECT_EQ(correction->gain, 1.);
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

TEST(ReferenceTemperaturesTest, TwoProbesFixOffsetAndGain) {
  const std::vector<ThermalMapPoint> map = Map(Error(3., 1.02));
  const auto correction = Fit(Csv({{1., 1.}, {9., 2.}}), map);
  ASSERT_TRUE(correction.ok()) << correction.status();
  EXPECT_TRUE(correction->fitted_gain);
  EXPECT_FALSE(correction->fitted_drift);
  EXPECT_TRUE(correction->note.empty());
  EXPECT_NEAR(correction->gain, 1.02, 1e-5);
  EXPECT_NEAR(correction->offset, 3., 1e-4);
  for (const ProbeResidual& probe : correction->probes) {
    EXPECT_NEAR(probe.residual(), 0., 1e-4);
  }
  EXPECT_LT(MaxErrorAfter(*correction, map), 1e-4);
}

TEST(ReferenceTemperaturesTest, TwoProbesOfOneTemperatureFixTheOffsetOnly) {
  const std::vector<ThermalMapPoint> map = Map(Error(3.));
  // x + 0.2 z equal: the same true temperature.
  const auto correction = Fit(Csv({{2., 0.5}, {1.9, 1.}}), map);
  ASSERT_TRUE(correction.ok()) << correction.status();
  EXPECT_FALSE(correction->fitted_gain);
  EXPECT_THAT(correction->note, HasSubstr("gain not fitted"));
  EXPECT_NEAR(correction->offset, 3., 1e-4);
}

TEST(ReferenceTemperaturesTest, ThreeProbesSeenAtDistinctTimesFitTheDrift) {
  const std::vector<ThermalMapPoint> map = Map(Error(3., 1.02, 0.5));
  // Seen at 30, 150 and 270 s after the start.
  const auto correction = Fit(Csv({{1., 0.5}, {5., 2.5}, {9., 0.5}}), map);
  ASSERT_TRUE(correction.ok()) << correction.status();
  EXPECT_TRUE(correction->fitted_drift);
  EXPECT_EQ(correction->ModelName(), "offset, gain and drift");
  EXPECT_NEAR(correction->gain, 1.02, 1e-4);
  EXPECT_NEAR(correction->offset, 3., 1e-3);
  EXPECT_NEAR(600. * correction->drift_per_s, 0.5, 1e-3);
  EXPECT_LT(MaxErrorAfter(*correction, map), 1e-3);
  // More probes than parameters: least squares, residuals still small.
  const auto four = Fit(Csv({{1., 0.5}, {5., 2.5}, {9., 0.5}, {7., 1.5}}), map);
  ASSERT_TRUE(four.ok());
  EXPECT_LT(four->RmsResidual(), 1e-3);
}

TEST(ReferenceTemperaturesTest, ThreeProbesSeenAtOneTimeDoNotFitTheDrift) {
  const std::vector<ThermalMapPoint> map = Map(Error(3., 1.02));
  // Seen within 9 s of each other (x 4.9 to 5.2 m), temperatures 0.6 degC
  // apart.
  const auto correction = Fit(Csv({{5., 0.5}, {5.2, 2.5}, {4.9, 1.5}}), map);
  ASSERT_TRUE(correction.ok()) << correction.status();
  EXPECT_TRUE(correction->fitted_gain);
  EXPECT_FALSE(correction->fitted_drift);
  EXPECT_THAT(correction->note, HasSubstr("drift not fitted"));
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
  EXPECT_THAT(comment, HasSubstr("fitted offset and gain"));
  EXPECT_THAT(comment, HasSubstr("offset 3.0000 degC, gain 1.02000"));
  EXPECT_THAT(comment, HasSubstr("probe line 3 at (1.000, 0.020, 1.000)"));
  EXPECT_THAT(comment, HasSubstr("probe line 4 at (9.000, 0.020, 2.000)"));
  EXPECT_THAT(comment, HasSubstr("after the correction, residual "));
  const std::string summary = TemperatureCorrectionSummary(*correction);
  EXPECT_THAT(summary, HasSubstr("line 3 (1.00, 0.02, 1.00): probe 21.20 degC, "
                                 "map 24.62 -> 21.20 degC"));
  EXPECT_THAT(summary, HasSubstr("line 4"));
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
