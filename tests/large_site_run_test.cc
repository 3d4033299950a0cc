// The simulated large hall (120 m x 70 m, uneven floor): along its south
// facade the tilted laser plane meets the floor ahead before it reaches the
// columns, so most returns within range are floor. Local SLAM must not take
// them for walls that move with the robot (issue 25's short large-hall run).

#include <regex>
#include <string>

#include "gtest/gtest.h"
#include "tests/testing/simulated_run.h"

namespace thermal_slam {
namespace {

TEST(LargeSiteRunTest, FloorReturnsDoNotStallTheRobotAlongTheFacade) {
  const testing::SimulatedRun run =
      testing::SimulateAndRun("large_site", "large_site", "120");
  ASSERT_EQ(run.result.exit_code, 0) << run.result.output;
  // Seeds 1 and 2 gave 0.044 and 0.11 m; before the floor band 11.8 and
  // 3.3 m (the estimate stood still from x = 34 m on).
  EXPECT_LT(testing::AteRmse(run), 0.5) << run.result.output;
  std::smatch match;
  ASSERT_TRUE(std::regex_search(
      run.result.output, match,
      std::regex(R"(low enough to be the floor[^:]*: (\d+), not matched, )"
                 R"(off structures: (\d+))")))
      << run.result.output;
  EXPECT_GT(std::stol(match[2]), std::stol(match[1]) / 2) << match[0];
}

}  // namespace
}  // namespace thermal_slam
