#include "thermal_slam/curing/forecast.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "thermal_slam/curing/curing_test_util.h"
#include "thermal_slam/curing/strength.h"

namespace thermal_slam {
namespace curing {
namespace {

using testing::DefaultCuringOptions;
using ::testing::HasSubstr;
using testing::Hours;
using testing::MakeSample;

// Hand computations below use the defaults: Nurse-Saul with T0 = -10 degC,
// S = -36.5 + 7.2 ln(M), a ramp from 20 degC at the pour (0 h) to the first
// sample. 25 MPa needs M = exp(61.5 / 7.2) = 5123.877 degC h.
constexpr double kRequiredMaturity = 5123.877044;

proto::CuringOptions Options(double required_strength) {
  proto::CuringOptions options = DefaultCuringOptions();
  options.mutable_pour()->set_default_pour_time("2026-06-01T08:00:00Z");
  options.mutable_strength()->set_required_strength(required_strength);
  return options;
}

double HoursOf(const std::optional<common::Time>& time) {
  EXPECT_TRUE(time.has_value());
  return time.has_value() ? common::ToSeconds(*time - Hours(0.)) / 3600. : -1.;
}

// One wall "north"; a point per temperature pair (at 24 h and 48 h).
SiteSeries MakeSite(const std::vector<std::pair<double, double>>& points) {
  SiteSeries site;
  site.site_name = "forecast site";
  site.walls.resize(1);
  site.walls[0].id = 1;
  site.walls[0].name = "north";
  site.sessions.resize(2);
  site.sessions[0].id = 1;
  site.sessions[0].time = Hours(24.);
  site.sessions[1].id = 2;
  site.sessions[1].time = Hours(48.);
  for (size_t i = 0; i < points.size(); ++i) {
    MeasurementPoint point;
    point.id = static_cast<int64_t>(i) + 1;
    point.wall_id = 1;
    point.samples = {MakeSample(1, 24., points[i].first),
                     MakeSample(2, 48., points[i].second)};
    site.points.push_back(point);
  }
  return site;
}

SiteForecast Forecast(const SiteSeries& site,
                      const proto::CuringOptions& options) {
  const auto analysis = AnalyseSite(site, options);
  EXPECT_TRUE(analysis.ok()) << analysis.status();
  const auto forecast = ForecastSite(site, *analysis, options);
  EXPECT_TRUE(forecast.ok()) << forecast.status();
  return *forecast;
}

TEST(ForecastTest, HoldTheLastTemperature) {
  // 20 degC throughout: M(48 h) = 30 * 48 = 1440 degC h; 3683.877 to go at
  // 30 degC h per hour = 122.80 h -> 170.796 h. Band: 23 degC (33 per hour)
  // -> 159.633 h, 17 degC (27 per hour) -> 184.440 h; the measured rate over
  // the last two samples is 30 per hour too.
  const SiteForecast forecast = Forecast(MakeSite({{20., 20.}}), Options(25.));
  ASSERT_EQ(forecast.points.size(), 1u);
  const PointForecast& p = forecast.points[0];
  EXPECT_EQ(p.state, ForecastState::kForecast);
  EXPECT_NEAR(HoursOf(p.expected), 48. + (kRequiredMaturity - 1440.) / 30.,
              1e-3);
  EXPECT_NEAR(HoursOf(p.earliest), 159.6326, 1e-3);
  EXPECT_NEAR(HoursOf(p.latest), 184.4399, 1e-3);
  EXPECT_EQ(forecast.assumption,
            "each point keeps its latest measured temperature");
}

TEST(ForecastTest, TheMeasuredRateWidensTheBand) {
  // 40 degC at 24 h, 10 degC at 48 h: M(24) = 24 * (30 + 10) = 960,
  // M(48) = 960 + 24 * (25 + 10) = 1800; 3323.877 to go. Holding 10 degC
  // (20 per hour): 214.194 h; 13 / 7 degC: 192.516 / 243.522 h. The measured
  // rate (1800 - 960) / 24 = 35 per hour: 142.968 h, the early bound. Before
  // the first sample, holding 40 degC instead of the ramp from 20 would have
  // given 24 * (50 - 40) = 240 more: the early bound is 48 + (3323.877 -
  // 240) / 35 = 136.111 h (the late bound keeps the ramp, the least).
  const SiteForecast forecast = Forecast(MakeSite({{40., 10.}}), Options(25.));
  const PointForecast& p = forecast.points[0];
  EXPECT_NEAR(HoursOf(p.expected), 214.1939, 1e-3);
  EXPECT_NEAR(HoursOf(p.earliest), 48. + (3323.877044 - 240.) / 35., 1e-3);
  EXPECT_NEAR(HoursOf(p.latest), 243.5222, 1e-3);
}

TEST(ForecastTest, DailyProfile) {
  // A flat 10 degC profile: 20 per hour from 48 h: 232.194 h; 13 / 7 degC:
  // 208.169 / 264.699 h; the measured 30 per hour (170.796 h) is earlier.
  proto::CuringOptions options = Options(25.);
  options.mutable_forecast()->set_temperature(
      proto::CuringForecastOptions::DAILY_PROFILE);
  for (int h = 0; h < 24; ++h)
    options.mutable_forecast()->add_daily_profile(10.);
  const SiteForecast forecast = Forecast(MakeSite({{20., 20.}}), options);
  const PointForecast& p = forecast.points[0];
  EXPECT_NEAR(HoursOf(p.expected), 232.1939, 1e-3);
  EXPECT_NEAR(HoursOf(p.earliest), 170.7959, 1e-3);
  EXPECT_NEAR(HoursOf(p.latest), 264.6986, 1e-3);
  EXPECT_THAT(forecast.assumption, HasSubstr("daily profile"));
}

TEST(ForecastTest, TheProfileIsInterpolatedByTheHourOfDay) {
  proto::CuringForecastOptions options = DefaultCuringOptions().forecast();
  options.set_temperature(proto::CuringForecastOptions::DAILY_PROFILE);
  for (int h = 0; h < 24; ++h) options.add_daily_profile(h);
  options.set_profile_utc_offset_hours(2.);
  const auto assumption = TemperatureAssumption::FromOptions(options);
  ASSERT_TRUE(assumption.ok());
  // Hours(0) is 08:00Z, 10:00 local.
  EXPECT_NEAR(assumption->At(Hours(0.), 99.), 10., 1e-9);
  EXPECT_NEAR(assumption->At(Hours(3.5), 99.), 13.5, 1e-9);
  // 23:30 local: halfway from 23 back to 0.
  EXPECT_NEAR(assumption->At(Hours(13.5), 99.), 11.5, 1e-9);
  EXPECT_NEAR(assumption->At(Hours(24.), 99.), 10., 1e-9);
}

std::string WriteTemporaryFile(const std::string& name,
                               const std::string& contents) {
  const std::string path =
      (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << contents;
  return path;
}

TEST(ForecastTest, ForecastCsv) {
  // 10 degC at 48 h rising to 30 degC at 72 h, then held: from 48 h the
  // maturity gains 24 * (20 + 40) / 2 = 720 by 72 h, then 40 per hour:
  // 72 + (3683.877 - 720) / 40 = 146.097 h. Warmer: 792 then 43 per hour,
  // 139.253 h; colder: 648 then 37, 154.051 h; the measured rate (30 per
  // hour, 170.796 h) is the late bound.
  proto::CuringOptions options = Options(25.);
  options.mutable_forecast()->set_temperature(
      proto::CuringForecastOptions::FORECAST_CSV);
  options.mutable_forecast()->set_forecast_csv(WriteTemporaryFile(
      "forecast_test.csv",
      "# the site's weather\ntime,temperature\n"
      "2026-06-03T08:00:00Z,10\n2026-06-04T08:00:00Z, 30.0\n"));
  const SiteForecast forecast = Forecast(MakeSite({{20., 20.}}), options);
  const PointForecast& p = forecast.points[0];
  EXPECT_NEAR(HoursOf(p.expected), 146.0969, 1e-3);
  EXPECT_NEAR(HoursOf(p.earliest), 139.2530, 1e-3);
  EXPECT_NEAR(HoursOf(p.latest), 170.7959, 1e-3);
  EXPECT_THAT(forecast.assumption, HasSubstr("2 rows"));
}

TEST(ForecastTest, ForecastCsvErrorsNameTheFileAndLine) {
  const auto error = [](const std::string& contents) {
    const std::string path = WriteTemporaryFile("bad_forecast.csv", contents);
    return std::string(ReadForecastCsv(path).status().message());
  };
  EXPECT_THAT(error("when,what\n"),
              HasSubstr("bad_forecast.csv:1: expected the header "
                        "\"time,temperature\""));
  EXPECT_THAT(error("time,temperature\n2026-06-03T08:00:00Z,10\nmonday,3\n"),
              HasSubstr("bad_forecast.csv:3: time: \"monday\" is not an RFC "
                        "3339 time"));
  EXPECT_THAT(error("time,temperature\n2026-06-03T08:00:00Z,warm\n"),
              HasSubstr("bad_forecast.csv:2: temperature \"warm\""));
  EXPECT_THAT(error("time,temperature\n2026-06-03T08:00:00Z,1\n"
                    "2026-06-03T08:00:00Z,2\n"),
              HasSubstr("bad_forecast.csv:3: time 2026-06-03T08:00:00Z is "
                        "not after"));
  EXPECT_THAT(error("time,temperature\n2026-06-03T08:00:00Z,1,2\n"),
              HasSubstr("bad_forecast.csv:2: expected 2 fields"));
  EXPECT_THAT(error("time,temperature\n"), HasSubstr("no rows"));
  EXPECT_THAT(
      std::string(ReadForecastCsv("/nonexistent/w.csv").status().message()),
      HasSubstr("'/nonexistent/w.csv': cannot be read"));
}

TEST(ForecastTest, TheSlowestFivePercentDecideTheWall) {
  // 20 points. At 20 degC: 170.796 h. At 5 degC: M(48) = 24 * 22.5 +
  // 24 * 15 = 900, then 15 per hour: 48 + 4223.877 / 15 = 329.592 h. The
  // 95 % quantile is the 19th of 20: with one slow point it is a fast one,
  // with two a slow one.
  std::vector<std::pair<double, double>> temperatures(19, {20., 20.});
  temperatures.push_back({5., 5.});
  SiteForecast forecast = Forecast(MakeSite(temperatures), Options(25.));
  ASSERT_EQ(forecast.walls.size(), 1u);
  EXPECT_NEAR(HoursOf(forecast.walls[0].expected), 170.7959, 1e-3);
  EXPECT_EQ(forecast.walls[0].status, WallStatus::kOnTrack);
  EXPECT_EQ(forecast.walls[0].num_measured, 20);

  temperatures[0] = {5., 5.};
  forecast = Forecast(MakeSite(temperatures), Options(25.));
  EXPECT_NEAR(HoursOf(forecast.walls[0].expected), 329.5918, 1e-3);
  EXPECT_FALSE(forecast.walls[0].ready);
}

TEST(ForecastTest, ReadyWallsAndTheStatuses) {
  // 5 MPa needs M = exp(41.5 / 7.2) = 318.585 degC h: 10.620 h at 20 degC.
  SiteSeries site = MakeSite({{20., 20.}, {20., 20.}});
  SiteForecast forecast = Forecast(site, Options(5.));
  EXPECT_EQ(forecast.points[0].state, ForecastState::kReached);
  EXPECT_TRUE(forecast.walls[0].ready);
  EXPECT_EQ(forecast.walls[0].status, WallStatus::kReady);
  EXPECT_NEAR(HoursOf(forecast.walls[0].expected), 10.6195, 1e-3);
  EXPECT_THAT(forecast.walls[0].reason, HasSubstr("95 % of its points"));

  // 4 degC in the latest session: below the 5 degC minimum.
  site.points[1].samples[1].temperature = 4.f;
  forecast = Forecast(site, Options(5.));
  EXPECT_EQ(forecast.walls[0].status, WallStatus::kAlert);
  EXPECT_THAT(forecast.walls[0].reason,
              HasSubstr("1 alert in its latest session (session 2)"));

  // A plan: ready 120 h after the pour; the late bound (184.4 h) is after.
  proto::CuringOptions planned = Options(25.);
  planned.mutable_forecast()->set_planned_hours_after_pour(120.);
  forecast = Forecast(MakeSite({{20., 20.}}), planned);
  EXPECT_EQ(forecast.walls[0].status, WallStatus::kAtRisk);
  EXPECT_THAT(forecast.walls[0].reason,
              HasSubstr("after the planned 2026-06-06T08:00:00Z"));

  // A horizon shorter than the late bound: at risk, "not within".
  proto::CuringOptions short_horizon = Options(25.);
  short_horizon.mutable_forecast()->set_horizon_hours(130.);  // to 178 h
  forecast = Forecast(MakeSite({{20., 20.}}), short_horizon);
  EXPECT_NEAR(HoursOf(forecast.points[0].expected), 170.7959, 1e-3);
  EXPECT_FALSE(forecast.points[0].latest.has_value());
  EXPECT_EQ(forecast.walls[0].status, WallStatus::kAtRisk);

  // A point never measured: no data, not counted.
  site = MakeSite({});
  site.points.push_back(MeasurementPoint{});
  site.points[0].id = 1;
  site.points[0].wall_id = 1;
  forecast = Forecast(site, Options(5.));
  EXPECT_EQ(forecast.points[0].state, ForecastState::kNoData);
  EXPECT_EQ(forecast.walls[0].status, WallStatus::kNoData);
}

TEST(ForecastTest, RequiredStrengthAsAFractionOfTheSpecified) {
  proto::CuringOptions options = Options(5.);
  options.mutable_strength()->set_required_fraction_of_specified_strength(0.7);
  EXPECT_THAT(
      std::string(CheckStrengthCalibration(options.strength()).message()),
      HasSubstr("needs strength.specified_strength"));
  options.mutable_strength()->set_specified_strength(30.);
  EXPECT_TRUE(CheckStrengthCalibration(options.strength()).ok());
  EXPECT_DOUBLE_EQ(RequiredStrength(options.strength()), 21.);
  EXPECT_EQ(DescribeRequiredStrength(options.strength()),
            "21.0 MPa (70 % of f'c = 30 MPa)");
  // 21 MPa: M = exp(57.5 / 7.2) = 2941.2; at 20 degC from 1440 at 48 h:
  // 48 + 1501.2 / 30 = 98.04 h.
  const SiteForecast forecast = Forecast(MakeSite({{20., 20.}}), options);
  EXPECT_NEAR(HoursOf(forecast.points[0].expected),
              48. + (std::exp(57.5 / 7.2) - 1440.) / 30., 1e-3);
  options.mutable_strength()->set_required_fraction_of_specified_strength(1.5);
  EXPECT_THAT(
      std::string(CheckStrengthCalibration(options.strength()).message()),
      HasSubstr("expected a fraction in (0, 1]"));
}

TEST(ForecastTest, BadOptionsNameTheKey) {
  proto::CuringForecastOptions options = DefaultCuringOptions().forecast();
  EXPECT_TRUE(CheckForecastOptions(options).ok());
  options.set_temperature(proto::CuringForecastOptions::DAILY_PROFILE);
  options.add_daily_profile(10.);
  EXPECT_THAT(std::string(CheckForecastOptions(options).message()),
              HasSubstr("forecast.daily_profile: DAILY_PROFILE needs 24 "
                        "temperatures"));
  options = DefaultCuringOptions().forecast();
  options.set_temperature(proto::CuringForecastOptions::FORECAST_CSV);
  EXPECT_THAT(std::string(CheckForecastOptions(options).message()),
              HasSubstr("forecast.forecast_csv"));
  options = DefaultCuringOptions().forecast();
  options.set_wall_fraction(0.);
  EXPECT_THAT(std::string(CheckForecastOptions(options).message()),
              HasSubstr("forecast.wall_fraction"));
  options = DefaultCuringOptions().forecast();
  options.set_rate_samples(1);
  EXPECT_THAT(std::string(CheckForecastOptions(options).message()),
              HasSubstr("forecast.rate_samples = 1"));
}

}  // namespace
}  // namespace curing
}  // namespace thermal_slam
