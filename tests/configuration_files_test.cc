// Every shipped robot file loads, and its options round-trip through Lua.

#include <filesystem>

#include "common/lua_configuration.h"
#include "google/protobuf/util/message_differencer.h"
#include "gtest/gtest.h"
#include "proto/thermal_slam_options.pb.h"
#include "tests/testing/run_program.h"

namespace thermal_slam {
namespace {

const std::string kShipped =
    std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files";

// Robot files are the top-level .lua files that end with `return options`.
std::vector<std::string> RobotFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(kShipped)) {
    if (entry.path().extension() != ".lua") continue;
    if (testing::ReadFileOrEmpty(entry.path().string())
            .find("return options") == std::string::npos) {
      continue;
    }
    files.push_back(entry.path().filename().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ConfigurationFilesTest, ThereIsASimRobot) {
  const std::vector<std::string> files = RobotFiles();
  EXPECT_NE(std::find(files.begin(), files.end(), "sim_robot.lua"),
            files.end());
}

TEST(ConfigurationFilesTest, EveryRobotFileRoundTripsThroughLua) {
  const common::ConfigurationFileResolver resolver({kShipped});
  for (const std::string& file : RobotFiles()) {
    SCOPED_TRACE(file);
    proto::ThermalSlamOptions options;
    const absl::Status status =
        common::LoadLuaConfiguration(resolver, file, &options);
    ASSERT_TRUE(status.ok()) << status;
    const std::string lua = common::ToLuaConfiguration(options);
    proto::ThermalSlamOptions reloaded;
    const absl::Status reload_status = common::LoadLuaConfigurationFromString(
        resolver, lua, file + " (printed)", &reloaded);
    ASSERT_TRUE(reload_status.ok()) << reload_status << "\n" << lua;
    EXPECT_TRUE(
        google::protobuf::util::MessageDifferencer::Equals(options, reloaded))
        << lua;
  }
}

}  // namespace
}  // namespace thermal_slam
