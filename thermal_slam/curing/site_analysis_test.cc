#include "thermal_slam/curing/site_analysis.h"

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

SiteSeries TwoSessionSite() {
  SiteSeries site;
  site.site_name = "test site";
  site.walls.resize(2);
  site.walls[0].id = 1;
  site.walls[0].name = "north";
  site.walls[1].id = 2;
  site.walls[1].name = "south";
  site.sessions.resize(2);
  site.sessions[0].id = 1;
  site.sessions[0].time = Hours(24);
  site.sessions[1].id = 2;
  site.sessions[1].time = Hours(48);
  site.points.resize(2);
  site.points[0].id = 10;
  site.points[0].wall_id = 1;
  site.points[0].samples = {MakeSample(1, 24., 20.), MakeSample(2, 48., 20.)};
  site.points[1].id = 11;
  site.points[1].wall_id = 2;
  site.points[1].samples = {MakeSample(1, 24., 30.)};
  return site;
}

TEST(SiteAnalysisTest, MaturityFromThePourPerWall) {
  // Pour of "north" at 0 h (default), of "south" at 12 h (override).
  // Point 10: ramp 20 -> 20 degC over 0..24 h, then 20 degC to 48 h:
  //   M = 30 * 48 = 1440 degC h, t_e = 48 h;
  //   S = -36.5 + 7.2 ln(1440) = -36.5 + 7.2 * 7.272398 = 15.86127 MPa;
  //   5 MPa at 10.6195 h (see strength_test).
  // Point 11: ramp 20 -> 30 degC over 12..24 h, mean 25: M = 35 * 12 = 420,
  //   seen only in session 1, so 24 h without a sample until 48 h.
  proto::CuringOptions options = DefaultCuringOptions();
  options.mutable_pour()->set_default_pour_time("2026-06-01T08:00:00Z");
  (*options.mutable_pour()->mutable_pour_time_by_wall())["south"] =
      "2026-06-01T20:00:00Z";
  const auto analysis = AnalyseSite(TwoSessionSite(), options);
  ASSERT_TRUE(analysis.ok()) << analysis.status();
  EXPECT_EQ(analysis->evaluation_time, Hours(48));
  ASSERT_EQ(analysis->points.size(), 2u);
  const PointAnalysis& a = analysis->points[0];
  EXPECT_EQ(*a.pour_time, Hours(0));
  EXPECT_NEAR(a.latest_maturity->temperature_time_factor, 1440., 1e-6);
  EXPECT_NEAR(a.latest_maturity->equivalent_age_hours, 48., 1e-6);
  EXPECT_NEAR(a.maturity_at_samples[0].temperature_time_factor, 720., 1e-6);
  EXPECT_NEAR(*a.latest_strength, 15.86127, 1e-4);
  EXPECT_NEAR(common::ToSeconds(*a.required_strength_time - Hours(0)) / 3600.,
              10.6195, 0.005);
  EXPECT_TRUE(a.seen_in_latest_session);
  EXPECT_TRUE(a.long_gaps.empty());  // 24 h gaps, limit 30 h

  const PointAnalysis& b = analysis->points[1];
  EXPECT_EQ(*b.pour_time, Hours(12));
  EXPECT_NEAR(b.latest_maturity->temperature_time_factor, 420., 1e-6);
  EXPECT_FALSE(b.seen_in_latest_session);
  EXPECT_NEAR(b.longest_gap_hours, 24., 1e-9);

  const auto at_36 =
      PointMaturityAt(TwoSessionSite().points[0], "north", options, Hours(36));
  ASSERT_TRUE(at_36.ok());
  // Only the 24 h sample is used: 30 * 24 = 720 degC h.
  EXPECT_NEAR(at_36->temperature_time_factor, 720., 1e-6);
}

TEST(SiteAnalysisTest, Errors) {
  proto::CuringOptions options = DefaultCuringOptions();
  (*options.mutable_pour()->mutable_pour_time_by_wall())["nrth"] =
      "2026-06-01T20:00:00Z";
  EXPECT_THAT(AnalyseSite(TwoSessionSite(), options).status().message(),
              HasSubstr("no wall \"nrth\" (did you mean \"north\"?)"));

  options = DefaultCuringOptions();
  options.mutable_pour()->set_default_pour_time("yesterday");
  EXPECT_THAT(AnalyseSite(TwoSessionSite(), options).status().message(),
              HasSubstr("pour.default_pour_time: \"yesterday\" is not an RFC "
                        "3339 time"));

  options = DefaultCuringOptions();
  options.mutable_interpolation()->set_integration_step_hours(0.);
  EXPECT_THAT(AnalyseSite(TwoSessionSite(), options).status().message(),
              HasSubstr("interpolation.integration_step_hours = 0"));

  SiteSeries site = TwoSessionSite();
  site.points[1].wall_id = 9;
  EXPECT_THAT(AnalyseSite(site, DefaultCuringOptions()).status().message(),
              HasSubstr("point 11 is on wall 9"));
}

TEST(SiteAnalysisTest, DefaultsLoadFromLua) {
  const proto::CuringOptions options = DefaultCuringOptions();
  EXPECT_EQ(options.maturity().datum_temperature(), -10.);
  EXPECT_EQ(options.maturity().activation_energy(), 33500.);
  EXPECT_EQ(options.alerts().minimum_temperature(), 5.);
  EXPECT_EQ(options.alerts().max_cooling_rate(), 3.);
  EXPECT_EQ(options.alerts().max_differential(), 20.);
  EXPECT_TRUE(CheckCuringOptions(options).ok());
}

}  // namespace
}  // namespace curing
}  // namespace thermal_slam
