// The simulated corridor (two parallel walls, the far end beyond the laser's
// range): `thermal_slam run`'s summary counts most scans as matched along one
// direction only (and site_floor few), and with sim_robot.lua the thermal
// residuals place the robot along the corridor where geometry cannot.

#include <regex>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testing/run_program.h"
#include "tests/testing/simulated_run.h"

namespace thermal_slam {
namespace {

struct PredictionOnlyLine {
  double percent = -1.;
  double longest_run_s = -1.;
};

// The figures of the run summary's "fixed one direction only" line.
PredictionOnlyLine ParsePredictionOnlyLine(const std::string& output) {
  static const std::regex kLine(
      R"(fixed one direction only[^:]*: \d+ \(([0-9.]+)%\) of \d+ fused, )"
      R"(longest run ([0-9.]+) s)");
  std::smatch match;
  PredictionOnlyLine line;
  if (std::regex_search(output, match, kLine)) {
    line.percent = std::stod(match[1]);
    line.longest_run_s = std::stod(match[2]);
  }
  return line;
}

using testing::AteRmse;
using testing::SimulateAndRun;
using testing::SimulatedRun;

TEST(CorridorRunTest, SummaryCountsScansTheLaserCannotPlaceAlongTheCorridor) {
  const testing::ProgramResult result =
      SimulateAndRun("corridor", "corridor").result;
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const PredictionOnlyLine line = ParsePredictionOnlyLine(result.output);
  // Seeds 1-4 gave 85-88 % and runs of 14-24 s.
  EXPECT_GE(line.percent, 70.) << result.output;
  EXPECT_GE(line.longest_run_s, 10.) << result.output;
}

TEST(CorridorRunTest, SummaryCountsFewOnSiteFloor) {
  const testing::ProgramResult result =
      SimulateAndRun("site_floor", "site_floor_summary").result;
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const PredictionOnlyLine line = ParsePredictionOnlyLine(result.output);
  // Only past the handrail, where two parallel lines are all the laser sees
  // (6.5 s here, 4.7 s before low returns needed a higher one in their place).
  ASSERT_GE(line.percent, 0.) << result.output;
  EXPECT_LE(line.percent, 25.) << result.output;
  EXPECT_LE(line.longest_run_s, 8.) << result.output;
}

// With the walls thermally flat, thermal odometry finds no texture to register
// along the corridor, and the summary says so.
TEST(CorridorRunTest, SummarySaysWhenTheWallsAreThermallyFlat) {
  const SimulatedRun flat =
      SimulateAndRun("corridor_flat", "corridor_flat", "30", "");
  ASSERT_EQ(flat.result.exit_code, 0) << flat.result.output;
  EXPECT_THAT(flat.result.output,
              ::testing::HasSubstr("the walls were thermally flat"));
  const SimulatedRun textured =
      SimulateAndRun("corridor", "corridor_textured", "30", "");
  ASSERT_EQ(textured.result.exit_code, 0) << textured.result.output;
  EXPECT_THAT(textured.result.output, ::testing::HasSubstr("thermal odometry"));
  EXPECT_THAT(textured.result.output,
              ::testing::Not(::testing::HasSubstr("thermally flat where")));
}

// Issue 26's corridor criterion on the full 240 s run: thermal odometry
// (thermal.odometry) places the robot along the corridor to centimetres,
// where the laser and the motion prediction alone (no thermal odometry, no
// thermal residuals) drift by metres. Seed 2: 0.032 vs 19.0 m.
TEST(CorridorRunTest, ThermalOdometryPlacesTheRobotAlongTheCorridor) {
  const SimulatedRun thermal =
      SimulateAndRun("corridor", "corridor_thermal", "240", "");
  ASSERT_EQ(thermal.result.exit_code, 0) << thermal.result.output;
  EXPECT_THAT(thermal.result.output,
              ::testing::HasSubstr("the walls' thermal texture the other "
                                   "(thermal.odometry)"));
  const SimulatedRun geometry = SimulateAndRun(
      "corridor", "corridor_geometry", "240",
      "options.thermal.odometry.enabled = false\n"
      "options.thermal.residuals.use_in_final_optimization = false\n");
  ASSERT_EQ(geometry.result.exit_code, 0) << geometry.result.output;
  const double with_thermal = AteRmse(thermal);
  const double geometry_only = AteRmse(geometry);
  ASSERT_GT(with_thermal, 0.);
  EXPECT_LT(with_thermal, 0.15);
  EXPECT_GT(geometry_only, 5. * with_thermal)
      << "with " << with_thermal << " m, without " << geometry_only << " m";
}

}  // namespace
}  // namespace thermal_slam
