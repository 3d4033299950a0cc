// The curing monitor end to end on short simulated runs: two sessions of
// site_floor (different seeds and days) register to each other; the same
// state file twice and a different site (15 s of large_site: one straight
// facade, which fits anywhere along site_floor's and is refused as ambiguous)
// are refused with the database unchanged.

#include <filesystem>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testing/run_program.h"
#include "tests/testing/simulated_session.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;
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

  EXPECT_EQ(testing::ReadFileOrEmpty(site), bytes_before);
  const auto status_after =
      testing::RunThermalSlam("monitor status --site=" + site);
  EXPECT_EQ(status_after.output, status_before.output);

  result = testing::RunThermalSlam("monitor add --site=" + site +
                                   " --state=" + second + " --time=yesterday");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr("--time 'yesterday'"));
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
