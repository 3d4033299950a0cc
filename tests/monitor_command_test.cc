// The curing monitor end to end on short simulated runs: two sessions of
// site_floor (different seeds and days) register to each other; the same
// state file twice and a different site (15 s of large_site: one straight
// facade, which fits anywhere along site_floor's and is refused as ambiguous)
// are refused with the database unchanged.

#include <filesystem>
#include <fstream>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testing/run_program.h"
#include "tests/testing/simulated_session.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using testing::SimulateAndMap;

TEST(MonitorCommandTest, RegistersSessionsAndRefusesADifferentSite) {
  const std::string first = SimulateAndMap("site_floor", 1, 24.);
  const std::string second = SimulateAndMap("site_floor", 2, 48.);
  const std::string other = SimulateAndMap("large_site", 3, 24.);
  ASSERT_TRUE(std::filesystem::exists(first));
  ASSERT_TRUE(std::filesystem::exists(second));
  ASSERT_TRUE(std::filesystem::exists(other));
  const std::string site =
      testing::MakeTemporaryDirectory("monitor_site") + "/site.db";

  auto result = testing::RunThermalSlam("monitor add --site=" + site +
                                        " --state=" + first);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("defines site 'site_floor'"));

  result = testing::RunThermalSlam("monitor add --site=" + site + " --state=" +
                                   second + " --time=2026-06-03T08:00:00Z");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("registered"));

  const auto status_before =
      testing::RunThermalSlam("monitor status --site=" + site);
  ASSERT_EQ(status_before.exit_code, 0) << status_before.output;
  EXPECT_THAT(status_before.output, HasSubstr("2 sessions"));
  // Both state files say how long after the pour they were recorded (24 h
  // after the scenario's start, 48 h before --time): one pour, no warning.
  EXPECT_THAT(status_before.output,
              HasSubstr("Poured at 2026-06-01T08:00:00Z (the sessions' hours "
                        "since the pour: session 1: 24 h and session 2: "
                        "48 h)"));
  EXPECT_THAT(status_before.output, Not(HasSubstr("warning")));
  const std::string bytes_before = testing::ReadFileOrEmpty(site);

  result = testing::RunThermalSlam("monitor add --site=" + site +
                                   " --state=" + first);
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_THAT(result.output, HasSubstr("already in site database"));

  result = testing::RunThermalSlam("monitor add --site=" + site + " --state=" +
                                   other + " --time=2026-06-04T08:00:00Z");
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_THAT(result.output, HasSubstr("does not register"));
  EXPECT_THAT(result.output, HasSubstr("nothing was changed"));

  // A malformed probe file names its line, and nothing is added.
  const std::string probes =
      testing::MakeTemporaryDirectory("monitor_probes") + "/probes.csv";
  std::ofstream(probes) << "time,x,y,z,temperature_c\n1780387300,1.5,2\n";
  result = testing::RunThermalSlam(
      "monitor add --site=" + site + " --state=" + other +
      " --time=2026-06-04T08:00:00Z --reference_temperatures=" + probes);
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_THAT(result.output, HasSubstr("probes.csv:2"));

  EXPECT_EQ(testing::ReadFileOrEmpty(site), bytes_before);
  const auto status_after =
      testing::RunThermalSlam("monitor status --site=" + site);
  EXPECT_EQ(status_after.output, status_before.output);

  result = testing::RunThermalSlam("monitor add --site=" + site +
                                   " --state=" + second + " --time=yesterday");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr("--time 'yesterday'"));

  // The report says where maturity counts from.
  const std::string report = testing::MakeTemporaryDirectory("monitor_report");
  result = testing::RunThermalSlam("monitor report --site=" + site +
                                   " --output_dir=" + report + " --pdf");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(testing::ReadFileOrEmpty(report + "/report.pdf").substr(0, 4),
            "%PDF");
  const std::string html = testing::ReadFileOrEmpty(report + "/report.html");
  EXPECT_THAT(html, HasSubstr("Poured at 2026-06-01T08:00:00Z"));
  // The site plan over the sessions' laser maps, stored by 'monitor add'.
  EXPECT_THAT(html, HasSubstr("<section id=\"plan\"><h2>Site plan</h2>\n"
                              "<svg class=\"plan\""));
  EXPECT_THAT(html, HasSubstr("<a class=\"plan-wall\" href=\"#wall-1\">"));
  EXPECT_THAT(testing::ReadFileOrEmpty(report + "/forecast.csv"),
              HasSubstr("wall_id,wall,status,"));
  // A weather forecast for the readiness forecast: a bad line is named.
  const std::string weather = report + "/weather.csv";
  std::ofstream(weather) << "time,temperature\n2026-06-04T00:00:00Z,12\n"
                            "2026-06-04T06:00,9\n";
  result = testing::RunThermalSlam("monitor report --site=" + site +
                                   " --output_dir=" + report +
                                   " --forecast_csv=" + weather);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr(weather + ":3: time: "));

  // A session 4 h later than its hours since the pour say: added, with a
  // warning naming both sessions.
  const std::string skewed =
      testing::MakeTemporaryDirectory("monitor_skewed") + "/site.db";
  result = testing::RunThermalSlam("monitor add --site=" + skewed +
                                   " --state=" + first);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  result = testing::RunThermalSlam("monitor add --site=" + skewed +
                                   " --state=" + second +
                                   " --time=2026-06-03T12:00:00Z");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output,
              HasSubstr("warning: The sessions disagree on the pour time by "
                        "4 h (session 1: 24 h → 2026-06-01T08:00:00Z and "
                        "session 2: 48 h → 2026-06-01T12:00:00Z)"));
}

TEST(MonitorCommandTest, ExplainsBadUsage) {
  auto result = testing::RunThermalSlam("monitor frobnicate --site=x.db");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr("add|status|report"));
  result = testing::RunThermalSlam("monitor status --site=/nonexistent/s.db");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr("/nonexistent/s.db"));
  result = testing::RunThermalSlam(
      "monitor add --site=/tmp/x.db --state=/nonexistent/state.pbstream");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr("/nonexistent/state.pbstream"));
}

}  // namespace
}  // namespace thermal_slam
