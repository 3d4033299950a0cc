#include "thermal_slam/curing/advice.h"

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
using ::testing::Not;

// One wall, sessions at 24, 48 and 72 h. Point 1 is read in every session,
// point 2 in session 1 only (then missed twice while the wall was seen),
// point 3 in sessions 1 and 3 (a 48 h gap in the past). 20 degC throughout.
SiteSeries GapSite() {
  SiteSeries site;
  site.site_name = "gap site";
  site.walls.resize(1);
  site.walls[0].id = 7;
  site.walls[0].name = "north";
  for (int s = 0; s < 3; ++s) {
    Session session;
    session.id = s + 1;
    session.time = Hours(24. * (s + 1));
    site.sessions.push_back(session);
  }
  const std::vector<std::vector<int>> seen = {{1, 2, 3}, {1}, {1, 3}};
  for (int p = 0; p < 3; ++p) {
    MeasurementPoint point;
    point.id = p + 1;
    point.wall_id = 7;
    point.u = 1. + p;
    point.v = 0.5;
    for (const int s : seen[p]) {
      point.samples.push_back(MakeSample(s, 24. * s, 20.));
    }
    site.points.push_back(point);
  }
  return site;
}

struct Analysed {
  SiteSeries site;
  SiteAnalysis analysis;
  SiteForecast forecast;
  std::vector<WallSummary> summaries;
};

Analysed Analyse(SiteSeries site, const proto::CuringOptions& options) {
  Analysed a;
  a.site = std::move(site);
  auto analysis = AnalyseSite(a.site, options);
  EXPECT_TRUE(analysis.ok()) << analysis.status();
  a.analysis = *analysis;
  auto forecast = ForecastSite(a.site, a.analysis, options);
  EXPECT_TRUE(forecast.ok()) << forecast.status();
  a.forecast = *forecast;
  a.summaries = SummariseWalls(a.site, a.analysis);
  return a;
}

TEST(AdviceTest, GapsSortedByWhatToDo) {
  const proto::CuringOptions options = DefaultCuringOptions();
  const Analysed a = Analyse(GapSite(), options);
  const WallGaps gaps =
      FindWallGaps(a.site, a.analysis, a.summaries[0], options);
  EXPECT_EQ(gaps.num_points, 3);
  EXPECT_EQ(gaps.num_with_long_gaps, 2);
  ASSERT_EQ(gaps.stale.size(), 1u);
  EXPECT_EQ(gaps.stale[0], 1u);  // point 2
  EXPECT_EQ(gaps.stale_last_session, 1);
  EXPECT_NEAR(gaps.stale_hours, 48., 1e-9);
  ASSERT_EQ(gaps.unreachable.size(), 1u);
  EXPECT_EQ(gaps.num_past_only, 1);  // point 3
  EXPECT_NEAR(gaps.longest_past_gap_hours, 48., 1e-9);

  const std::string html = GapAdvice(a.site, gaps, options);
  EXPECT_THAT(html, HasSubstr("2 points of 3 went more than 30 h without a "
                              "reading"));
  EXPECT_THAT(html, HasSubstr("1 point not measured for 48 h</b> (since "
                              "session 1), 2.0–2.0 m along it"));
  EXPECT_THAT(html, HasSubstr("<b>Add a session</b>"));
  EXPECT_THAT(html, HasSubstr("<b>place a contact probe</b>"));
  // 2 degC over 48 h = 96 degC h; at 20 degC (30 degC h per hour) 3 h.
  EXPECT_THAT(html, HasSubstr("An error of 2 °C over it is about 96 °C·h of "
                              "maturity, some 3 h of curing"));

  // With a pour at 0 h, point 2 is first read 24 h after it (not long);
  // read first at 72 h instead, it had a 72 h unmeasured start.
  proto::CuringOptions poured = options;
  poured.mutable_pour()->set_default_pour_time("2026-06-01T08:00:00Z");
  SiteSeries late = GapSite();
  late.points[2].samples = {MakeSample(3, 72., 20.)};
  const Analysed b = Analyse(late, poured);
  const WallGaps late_gaps =
      FindWallGaps(b.site, b.analysis, b.summaries[0], poured);
  EXPECT_EQ(late_gaps.num_late_first, 1);
  EXPECT_NEAR(late_gaps.longest_first_hours, 72., 1e-9);
  EXPECT_EQ(late_gaps.num_past_only, 0);
  EXPECT_THAT(GapAdvice(b.site, late_gaps, poured),
              HasSubstr("1 point had its first reading long after the pour "
                        "(up to 72 h)"));
}

TEST(AdviceTest, WhatToDoListsTheWallsWithSomethingToDo) {
  const proto::CuringOptions options = DefaultCuringOptions();
  Analysed a = Analyse(GapSite(), options);
  std::string html =
      ActionsSection(a.site, a.analysis, a.forecast, a.summaries, options);
  EXPECT_THAT(html, HasSubstr("<a href=\"#wall-7\">1 north</a>: 1 point the "
                              "camera has not reached for 2 sessions"));

  // Every point read in every session, one too cold in the latest: the alert
  // comes with what to do.
  SiteSeries site = GapSite();
  for (MeasurementPoint& point : site.points) {
    point.samples = {MakeSample(1, 24., 20.), MakeSample(2, 48., 20.),
                     MakeSample(3, 72., 20.)};
  }
  a = Analyse(site, options);
  html = ActionsSection(a.site, a.analysis, a.forecast, a.summaries, options);
  EXPECT_THAT(html, HasSubstr("Nothing urgent"));
  site.points[0].samples[2].temperature = 3.f;
  a = Analyse(site, options);
  html = ActionsSection(a.site, a.analysis, a.forecast, a.summaries, options);
  EXPECT_THAT(html, HasSubstr("1 alert in its latest session (session 3) "
                              "(below minimum). Below 5 °C"));
  EXPECT_THAT(html, Not(HasSubstr("Nothing urgent")));
}

TEST(AdviceTest, AlertAdviceNamesTheThresholds) {
  const proto::CuringAlertOptions options = DefaultCuringOptions().alerts();
  EXPECT_THAT(AlertAdvice(AlertKind::kBelowMinimum, options),
              HasSubstr("Below 5 °C"));
  EXPECT_THAT(AlertAdvice(AlertKind::kCoolingRate, options),
              HasSubstr("faster than 3 °C/h"));
  EXPECT_THAT(AlertAdvice(AlertKind::kDifferential, options),
              HasSubstr("More than 20 °C"));
}

}  // namespace
}  // namespace curing
}  // namespace thermal_slam
