#include "thermal_slam/curing/pour_time.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "thermal_slam/curing/curing_test_util.h"
#include "thermal_slam/curing/site_analysis.h"

namespace thermal_slam {
namespace curing {
namespace {

using testing::DefaultCuringOptions;
using ::testing::HasSubstr;
using testing::Hours;
using testing::MakeSample;
using ::testing::Not;

// Walls 1 "north" and 2 "south", one point each; 'sessions' are (hours,
// hours_since_pour or < 0 for none, sees north, sees south).
struct SessionSpec {
  double hours;
  double hours_since_pour;
  bool north;
  bool south;
};

SiteSeries MakeSite(const std::vector<SessionSpec>& sessions) {
  SiteSeries site;
  site.site_name = "pour site";
  site.walls.resize(2);
  site.walls[0].id = 1;
  site.walls[0].name = "north";
  site.walls[1].id = 2;
  site.walls[1].name = "south";
  site.points.resize(2);
  site.points[0].id = 10;
  site.points[0].wall_id = 1;
  site.points[1].id = 11;
  site.points[1].wall_id = 2;
  for (size_t i = 0; i < sessions.size(); ++i) {
    Session session;
    session.id = static_cast<int64_t>(i) + 1;
    session.time = Hours(sessions[i].hours);
    if (sessions[i].hours_since_pour >= 0.) {
      session.hours_since_pour = sessions[i].hours_since_pour;
    }
    site.sessions.push_back(session);
    if (sessions[i].north) {
      site.points[0].samples.push_back(
          MakeSample(session.id, sessions[i].hours, 20.));
    }
    if (sessions[i].south) {
      site.points[1].samples.push_back(
          MakeSample(session.id, sessions[i].hours, 20.));
    }
  }
  return site;
}

TEST(PourTimeTest, TheSessionsGiveTheSitePour) {
  // Sessions at 24, 48 and 72 h after 08:00Z, each saying so.
  const SiteSeries site = MakeSite(
      {{24., 24., true, true}, {48., 48., true, true}, {72., 72., true, true}});
  const auto pours = ResolvePourTimes(site, DefaultCuringOptions().pour());
  ASSERT_TRUE(pours.ok()) << pours.status();
  ASSERT_EQ(pours->walls.size(), 2u);
  for (const WallPourTime& wall : pours->walls) {
    EXPECT_EQ(wall.source, PourTimeSource::kSessions);
    EXPECT_EQ(*wall.time, Hours(0.));
    EXPECT_EQ(wall.statements.size(), 3u);
  }
  EXPECT_TRUE(pours->warnings.empty());
  const std::string text = DescribePourTimes(*pours);
  EXPECT_THAT(text, HasSubstr("Poured at 2026-06-01T08:00:00Z"));
  EXPECT_THAT(text, HasSubstr("session 1: 24 h, session 2: 48 h and "
                              "session 3: 72 h"));

  // The analysis counts maturity from that pour: ramp 20 -> 20 degC over
  // 0..24 h, then 20 degC: M = 30 * 24 = 720 degC h at the first sample.
  const auto analysis = AnalyseSite(site, DefaultCuringOptions());
  ASSERT_TRUE(analysis.ok()) << analysis.status();
  EXPECT_EQ(*analysis->points[0].pour_time, Hours(0.));
  EXPECT_NEAR(
      analysis->points[0].maturity_at_samples[0].temperature_time_factor, 720.,
      1e-6);
  EXPECT_NEAR(analysis->points[0].latest_maturity->temperature_time_factor,
              30. * 72., 1e-6);
}

TEST(PourTimeTest, WallsPouredApartGetTheirOwnPour) {
  // North: sessions 1 and 2 (poured at 0 h). South: only session 3, at 60 h,
  // 24 h after its own pour at 36 h.
  const SiteSeries site = MakeSite({{24., 24., true, false},
                                    {48., 48., true, false},
                                    {60., 24., false, true}});
  const auto pours = ResolvePourTimes(site, DefaultCuringOptions().pour());
  ASSERT_TRUE(pours.ok()) << pours.status();
  EXPECT_EQ(*pours->Find(1)->time, Hours(0.));
  EXPECT_EQ(*pours->Find(2)->time, Hours(36.));
  EXPECT_TRUE(pours->warnings.empty());
  const std::string text = DescribePourTimes(*pours);
  EXPECT_THAT(text, HasSubstr("Walls poured at different times"));
  EXPECT_THAT(text, HasSubstr("north: 2026-06-01T08:00:00Z"));
  EXPECT_THAT(text, HasSubstr("south: 2026-06-02T20:00:00Z"));
}

TEST(PourTimeTest, WarnsWhenTheSessionsDisagreeByMoreThanAnHour) {
  // Session 2 says 46 h at 48 h: poured at 2 h, 2 h after session 1's 0 h.
  // The median of two is the later one.
  const SiteSeries site =
      MakeSite({{24., 24., true, true}, {48., 46., true, true}});
  const auto pours = ResolvePourTimes(site, DefaultCuringOptions().pour());
  ASSERT_TRUE(pours.ok()) << pours.status();
  EXPECT_EQ(*pours->Find(1)->time, Hours(2.));
  ASSERT_EQ(pours->warnings.size(), 1u);  // one warning for both walls
  EXPECT_THAT(pours->warnings[0],
              HasSubstr("The sessions disagree on the pour time by 2 h"));
  EXPECT_THAT(pours->warnings[0], HasSubstr("every wall"));

  // Within an hour is agreement: 47.5 h at 48 h.
  const auto close = ResolvePourTimes(
      MakeSite({{24., 24., true, true}, {48., 47.5, true, true}}),
      DefaultCuringOptions().pour());
  ASSERT_TRUE(close.ok());
  EXPECT_TRUE(close->warnings.empty());
}

TEST(PourTimeTest, CuringLuaWinsAndDisagreementIsReported) {
  proto::CuringOptions options = DefaultCuringOptions();
  options.mutable_pour()->set_default_pour_time("2026-06-01T05:00:00Z");
  const SiteSeries site =
      MakeSite({{24., 24., true, true}, {48., 48., true, true}});
  const auto pours = ResolvePourTimes(site, options.pour());
  ASSERT_TRUE(pours.ok()) << pours.status();
  EXPECT_EQ(pours->Find(1)->source, PourTimeSource::kConfigured);
  EXPECT_EQ(*pours->Find(1)->time, Hours(-3.));
  ASSERT_EQ(pours->warnings.size(), 1u);
  EXPECT_THAT(pours->warnings[0],
              HasSubstr("The pour time in curing.lua (2026-06-01T05:00:00Z) "
                        "disagrees with what the sessions say"));
  EXPECT_THAT(DescribePourTimes(*pours), HasSubstr("(curing.lua)"));
}

TEST(PourTimeTest, NoPourTimeIsSaidPlainly) {
  const SiteSeries site =
      MakeSite({{24., -1., true, true}, {48., -1., true, true}});
  const auto pours = ResolvePourTimes(site, DefaultCuringOptions().pour());
  ASSERT_TRUE(pours.ok()) << pours.status();
  EXPECT_FALSE(pours->Find(1)->time.has_value());
  EXPECT_EQ(pours->Find(1)->source, PourTimeSource::kUnknown);
  const std::string text = DescribePourTimes(*pours);
  EXPECT_THAT(text, HasSubstr("No pour time is known"));
  EXPECT_THAT(text, HasSubstr("count from the first session that saw each "
                              "point"));
  EXPECT_THAT(text, Not(HasSubstr("Poured at")));
}

TEST(PourTimeTest, WallsSeenOnlyBySessionsWithoutAStatementUseTheOthers) {
  // South is seen only by session 2, which has no hours_since_pour.
  const SiteSeries site =
      MakeSite({{24., 24., true, false}, {48., -1., false, true}});
  const auto pours = ResolvePourTimes(site, DefaultCuringOptions().pour());
  ASSERT_TRUE(pours.ok()) << pours.status();
  EXPECT_EQ(*pours->Find(2)->time, Hours(0.));
  EXPECT_EQ(pours->Find(2)->source, PourTimeSource::kSessions);
}

TEST(PourTimeTest, APourAfterTheFirstSampleMovesToIt) {
  // Session 1 (24 h, no statement) saw north; session 2 says 12 h at 48 h,
  // a pour at 36 h, after session 1's sample.
  const SiteSeries site =
      MakeSite({{24., -1., true, true}, {48., 12., true, true}});
  const auto pours = ResolvePourTimes(site, DefaultCuringOptions().pour());
  ASSERT_TRUE(pours.ok()) << pours.status();
  EXPECT_EQ(*pours->Find(1)->time, Hours(24.));
  ASSERT_EQ(pours->warnings.size(), 1u);
  EXPECT_THAT(pours->warnings[0],
              HasSubstr("is after the first sample (session 1"));
  // And the analysis does not fail on samples "before the pour".
  EXPECT_TRUE(AnalyseSite(site, DefaultCuringOptions()).ok());
}

TEST(PourTimeTest, ABadConfiguredTimeIsAnError) {
  proto::CuringOptions options = DefaultCuringOptions();
  (*options.mutable_pour()->mutable_pour_time_by_wall())["north"] = "noon";
  const auto pours =
      ResolvePourTimes(MakeSite({{24., 24., true, true}}), options.pour());
  EXPECT_THAT(pours.status().message(),
              HasSubstr("pour.pour_time_by_wall[\"north\"]: \"noon\""));
}

}  // namespace
}  // namespace curing
}  // namespace thermal_slam
