// The `thermal_slam config` command on the shipped robot files and on broken
// copies.

#include <filesystem>
#include <fstream>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testing/run_program.h"

namespace thermal_slam {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::ReadFileOrEmpty;
using testing::RunThermalSlam;

const std::string kShipped =
    std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files";

// A copy of sim_robot.lua in a fresh user directory with 'insertion' put just
// before `return options`.
std::string BrokenCopy(const std::string& name, const std::string& insertion) {
  const std::string directory = testing::MakeTemporaryDirectory(name);
  std::string code = ReadFileOrEmpty(kShipped + "/sim_robot.lua");
  const size_t position = code.rfind("return options");
  EXPECT_NE(position, std::string::npos);
  code.insert(position, insertion + "\n");
  std::ofstream(directory + "/sim_robot.lua") << code;
  return directory;
}

TEST(ConfigCommandTest, PrintsResolvedOptions) {
  const auto result =
      RunThermalSlam("config --configuration_basename=sim_robot.lua");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, AllOf(HasSubstr("robot_name: \"sim_robot\""),
                                   HasSubstr("floor_to_ceiling_height: 3")));
}

TEST(ConfigCommandTest, TypoNamesFileKeyAndSuggestion) {
  const std::string directory = BrokenCopy("typo", "options.num_rangedata = 3");
  const auto result =
      RunThermalSlam("config --configuration_directory=" + directory +
                     " --configuration_basename=sim_robot.lua");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output,
              AllOf(HasSubstr(directory + "/sim_robot.lua"),
                    HasSubstr("num_rangedata"), HasSubstr("did you mean")));
}

TEST(ConfigCommandTest, NestedTypoSuggestsNearestKey) {
  const std::string directory =
      BrokenCopy("nested_typo", "options.sensors.laser.max_rnage = 3");
  const auto result =
      RunThermalSlam("config --configuration_directory=" + directory +
                     " --configuration_basename=sim_robot.lua");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output,
              AllOf(HasSubstr("'sensors.laser.max_rnage'"),
                    HasSubstr("did you mean 'sensors.laser.max_range'")));
}

TEST(ConfigCommandTest, WrongTypeNamesKeyAndBothTypes) {
  const std::string directory =
      BrokenCopy("wrong_type", "options.sensors.laser.max_range = \"thirty\"");
  const auto result =
      RunThermalSlam("config --configuration_directory=" + directory +
                     " --configuration_basename=sim_robot.lua");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, AllOf(HasSubstr("'sensors.laser.max_range'"),
                                   HasSubstr("a number (double)"),
                                   HasSubstr("a string (\"thirty\")")));
}

TEST(ConfigCommandTest, MissingIncludeNamesFileAndSearchPaths) {
  const std::string directory =
      BrokenCopy("missing_include", "include \"nowhere.lua\"");
  const auto result =
      RunThermalSlam("config --configuration_directory=" + directory +
                     " --configuration_basename=sim_robot.lua");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output,
              AllOf(HasSubstr("nowhere.lua"), HasSubstr("tried: "),
                    HasSubstr(directory + "/nowhere.lua"),
                    HasSubstr(kShipped + "/nowhere.lua")));
}

TEST(ConfigCommandTest, MissingRobotFileIsAnError) {
  const auto result =
      RunThermalSlam("config --configuration_basename=no_such_robot.lua");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr("no_such_robot.lua' not found"));
}

TEST(HelpTest, ListsCommandsAndFlags) {
  const auto list = RunThermalSlam("help");
  EXPECT_EQ(list.exit_code, 0);
  EXPECT_THAT(list.output, AllOf(HasSubstr("config"), HasSubstr("help")));
  const auto config = RunThermalSlam("help config");
  EXPECT_EQ(config.exit_code, 0);
  EXPECT_THAT(config.output, HasSubstr("--configuration_basename"));
  EXPECT_EQ(RunThermalSlam("help no_such_command").exit_code, 1);
  EXPECT_EQ(RunThermalSlam("no_such_command").exit_code, 1);
}

}  // namespace
}  // namespace thermal_slam
