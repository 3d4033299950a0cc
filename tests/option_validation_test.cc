// Bad values in a robot's Lua file: `thermal_slam run` and `config` exit 1
// with a message naming the file and the full key path, before reading any
// input, instead of a CHECK failure (abort, core dump) deep in SLAM. And the
// run summary shows local SLAM's counters.

#include <filesystem>
#include <fstream>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testing/run_program.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// A robot file that includes the shipped sim_robot.lua and sets 'line'.
std::string WriteRobot(const std::string& directory, const std::string& line) {
  std::ofstream file(directory + "/robot.lua");
  file << "include \"sim_robot.lua\"\n" << line << "\nreturn options\n";
  return directory + "/robot.lua";
}

struct BadValue {
  const char* line;  // Lua, after the include
  const char* key;   // the full key path the message must name
};

constexpr BadValue kBadValues[] = {
    {"options.trajectory_builder.voxel_filter_size = -1",
     "trajectory_builder.voxel_filter_size"},
    {"options.trajectory_builder.submaps.num_range_data = 0",
     "trajectory_builder.submaps.num_range_data"},
    {"options.trajectory_builder.real_time_correlative_scan_matcher."
     "linear_search_window = -0.1",
     "trajectory_builder.real_time_correlative_scan_matcher.linear_search_"
     "window"},
    {"options.pose_graph.constraint_builder.fast_correlative_scan_matcher."
     "branch_and_bound_depth = 0",
     "pose_graph.constraint_builder.fast_correlative_scan_matcher.branch_and_"
     "bound_depth"},
    {"options.trajectory_builder.motion_filter.max_time_seconds = 0/0",
     "trajectory_builder.motion_filter.max_time_seconds"},
    {"options.trajectory_builder.submaps.range_data_inserter.hit_probability "
     "= 1.2",
     "trajectory_builder.submaps.range_data_inserter.hit_probability"},
    {"options.pose_graph.optimization.num_threads = 0",
     "pose_graph.optimization.num_threads"},
    {"options.thermal.extrusion.vertical_spacing = 0",
     "thermal.extrusion.vertical_spacing"},
};

TEST(OptionValidationTest, RunExitsOneNamingTheKey) {
  const std::string config = testing::MakeTemporaryDirectory("bad_config");
  const std::string out = testing::MakeTemporaryDirectory("bad_config_out");
  for (const BadValue& bad : kBadValues) {
    const std::string robot = WriteRobot(config, bad.line);
    // The input does not exist: validation comes before reading it.
    const testing::ProgramResult result = testing::RunThermalSlam(
        "run --progress=false --configuration_directory=" + config +
        " --configuration_basename=robot.lua --input=" + config +
        "/no_such_input.bag --output_dir=" + out);
    EXPECT_EQ(result.exit_code, 1) << bad.line << "\n" << result.output;
    EXPECT_THAT(result.output, HasSubstr(robot)) << bad.line;
    EXPECT_THAT(result.output, HasSubstr(std::string(bad.key) + ": expected"))
        << bad.line << "\n"
        << result.output;
    EXPECT_THAT(result.output, Not(HasSubstr("Check failed"))) << bad.line;
    EXPECT_THAT(result.output, Not(HasSubstr("no_such_input"))) << bad.line;
  }
  // Nothing was built, nothing written.
  EXPECT_TRUE(std::filesystem::is_empty(out));
}

TEST(OptionValidationTest, ConfigExitsOneNamingTheKey) {
  const std::string config = testing::MakeTemporaryDirectory("config_check");
  WriteRobot(config, "");
  testing::ProgramResult result =
      testing::RunThermalSlam("config --configuration_directory=" + config +
                              " --configuration_basename=robot.lua");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  WriteRobot(config, "options.sensors.laser.min_range = -1");
  result =
      testing::RunThermalSlam("config --configuration_directory=" + config +
                              " --configuration_basename=robot.lua");
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_THAT(result.output,
              HasSubstr("robot.lua: invalid value: sensors.laser.min_range: "
                        "expected a finite number >= 0, got -1"));
}

TEST(OptionValidationTest, RunSummaryShowsLocalSlamCounters) {
  const std::string data = testing::MakeTemporaryDirectory("summary_sim");
  const std::string out = testing::MakeTemporaryDirectory("summary_out");
  testing::ProgramResult result = testing::RunThermalSlam(
      "simulate --scenario=site_floor --seed=3 --duration_s=5 --output_dir=" +
      data);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::string config = testing::MakeTemporaryDirectory("summary_config");
  WriteRobot(config, "options.thermal.enabled = false");
  result = testing::RunThermalSlam(
      "run --progress=false --configuration_directory=" + config +
      " --configuration_basename=robot.lua --input=" + data +
      "/site_floor.bag --output_dir=" + out);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  // 5 s of 20 Hz scans; the IMU is there from the start.
  EXPECT_THAT(result.output, HasSubstr("local SLAM: 100 scans, "));
  EXPECT_THAT(result.output,
              HasSubstr("scans without an IMU reading (taken as level): "));
  EXPECT_THAT(result.output, HasSubstr("scans skipped, too few points: 0 "));
  // sim_robot.lua matches only confirmed returns and inserts all of them.
  EXPECT_THAT(result.output,
              HasSubstr("static return filter, unconfirmed (dropped): "
                        "matching points "));
  EXPECT_THAT(result.output, Not(HasSubstr("inserted returns")));
}

}  // namespace
}  // namespace thermal_slam
