#include "thermal_slam/app/options_validation.h"

#include <string>

#include "common/lua_configuration.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace app {
namespace {

using ::testing::HasSubstr;

absl::StatusOr<proto::ThermalSlamOptions> LoadRobot(const std::string& code) {
  const common::ConfigurationFileResolver resolver(
      {std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files"});
  proto::ThermalSlamOptions options;
  const absl::Status status = common::LoadLuaConfigurationFromString(
      resolver, code, "robot.lua", &options);
  if (!status.ok()) return status;
  return options;
}

TEST(OptionsValidationTest, ShippedRobotConfigurationsAreValid) {
  for (const char* robot :
       {"sim_robot.lua", "hokuyo_bag.lua", "carmen_flaser.lua"}) {
    const absl::StatusOr<proto::ThermalSlamOptions> options =
        LoadRobot(std::string("include \"") + robot + "\"\nreturn options\n");
    ASSERT_TRUE(options.ok()) << options.status();
    const absl::Status status = ValidateThermalSlamOptions(*options);
    EXPECT_TRUE(status.ok()) << robot << ": " << status;
  }
}

// A bad value written in Lua, of local SLAM, global SLAM, sensors and the
// thermal plugin: the message names the full key path.
TEST(OptionsValidationTest, LuaValuesOfEveryPartAreNamed) {
  const std::pair<const char*, const char*> cases[] = {
      {"options.trajectory_builder.submaps.num_range_data = 0",
       "trajectory_builder.submaps.num_range_data: expected >= 1, got 0"},
      {"options.trajectory_builder.voxel_filter_size = 0/0",
       "trajectory_builder.voxel_filter_size: expected a finite number > 0, "
       "got "},
      {"options.pose_graph.constraint_builder.fast_correlative_scan_matcher."
       "branch_and_bound_depth = 0",
       "pose_graph.constraint_builder.fast_correlative_scan_matcher."
       "branch_and_bound_depth: expected 1 to "},
      {"options.map_output.max_side_in_pixels = -1",
       "map_output.max_side_in_pixels: expected >= 0 (0: no limit), got -1"},
      {"options.sensors.laser.min_range = -1",
       "sensors.laser.min_range: expected a finite number >= 0, got -1"},
      {"options.thermal.map.reference_range = -math.huge",
       "thermal.map.reference_range: expected a finite number > 0, got -inf"},
  };
  for (const auto& [line, expected] : cases) {
    const absl::StatusOr<proto::ThermalSlamOptions> options =
        LoadRobot(std::string("include \"sim_robot.lua\"\n") + line +
                  "\nreturn options\n");
    ASSERT_TRUE(options.ok()) << options.status();
    const absl::Status status = ValidateThermalSlamOptions(*options);
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << line;
    EXPECT_THAT(std::string(status.message()), HasSubstr(expected)) << line;
  }
}

}  // namespace
}  // namespace app
}  // namespace thermal_slam
