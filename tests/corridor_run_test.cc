// Local SLAM says where the laser alone cannot fix the position: on the
// simulated corridor (two parallel walls, the far end beyond the laser's
// range) `thermal_slam run`'s summary counts most scans as matched along one
// direction only, and on site_floor few.

#include <fstream>
#include <regex>
#include <string>

#include "gtest/gtest.h"
#include "tests/testing/run_program.h"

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

testing::ProgramResult SimulateAndRun(const std::string& scenario,
                                      const std::string& name) {
  const std::string data = testing::MakeTemporaryDirectory(name + "_sim");
  const std::string out = testing::MakeTemporaryDirectory(name + "_out");
  testing::ProgramResult result =
      testing::RunThermalSlam("simulate --scenario=" + scenario +
                              " --seed=2 --duration_s=30 --output_dir=" + data);
  if (result.exit_code != 0) return result;
  const std::string config = testing::MakeTemporaryDirectory(name + "_config");
  {
    std::ofstream file(config + "/robot.lua");
    file << "include \"sim_robot.lua\"\n"
         << "options.thermal.enabled = false\nreturn options\n";
  }
  return testing::RunThermalSlam(
      "run --configuration_directory=" + config +
      " --configuration_basename=robot.lua --progress=false --input=" + data +
      "/" + scenario + ".bag --output_dir=" + out);
}

TEST(CorridorRunTest, SummaryCountsScansTheLaserCannotPlaceAlongTheCorridor) {
  const testing::ProgramResult result = SimulateAndRun("corridor", "corridor");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const PredictionOnlyLine line = ParsePredictionOnlyLine(result.output);
  // Seeds 1-4 gave 85-88 % and runs of 14-24 s.
  EXPECT_GE(line.percent, 70.) << result.output;
  EXPECT_GE(line.longest_run_s, 10.) << result.output;
}

TEST(CorridorRunTest, SummaryCountsFewOnSiteFloor) {
  const testing::ProgramResult result =
      SimulateAndRun("site_floor", "site_floor_summary");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const PredictionOnlyLine line = ParsePredictionOnlyLine(result.output);
  // Only past the handrail, where two parallel lines are all the laser sees.
  ASSERT_GE(line.percent, 0.) << result.output;
  EXPECT_LE(line.percent, 25.) << result.output;
  EXPECT_LE(line.longest_run_s, 6.) << result.output;
}

}  // namespace
}  // namespace thermal_slam
