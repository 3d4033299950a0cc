// State files end to end on a short simulated site_floor run: `run` writes
// OUT/state.pbstream; `export` from it writes the same bytes as `run` did;
// loading the state into a map builder and saving it again gives the same
// file; `info` summarises it and names a damaged file.

#include <filesystem>
#include <fstream>
#include <sstream>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "mapping/map_builder.h"
#include "tests/testing/run_program.h"
#include "thermal_slam/state/state_builder.h"
#include "thermal_slam/state/state_file.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;

// One simulated run shared by the tests of this file.
class StateRoundTripTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    data_ = new std::string(testing::MakeTemporaryDirectory("state_sim"));
    out_ = new std::string(testing::MakeTemporaryDirectory("state_out"));
    auto result = testing::RunThermalSlam(
        "simulate --scenario=site_floor --seed=5 --duration_s=20 "
        "--hours_since_pour=24 --output_dir=" +
        *data_);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    result = testing::RunThermalSlam(
        "run --configuration_basename=sim_robot.lua --progress=false "
        "--hours_since_pour=24 --input=" +
        *data_ + "/site_floor.bag --output_dir=" + *out_);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    ASSERT_THAT(result.output, HasSubstr("state: "));
  }
  static void TearDownTestSuite() {
    delete data_;
    delete out_;
  }

  static std::string* data_;
  static std::string* out_;
};
std::string* StateRoundTripTest::data_ = nullptr;
std::string* StateRoundTripTest::out_ = nullptr;

TEST_F(StateRoundTripTest, ExportWritesTheBytesRunWrote) {
  const std::string exported = testing::MakeTemporaryDirectory("state_export");
  const auto result = testing::RunThermalSlam(
      "export --state=" + *out_ + "/state.pbstream --output_dir=" + exported);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  int compared = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(*out_)) {
    if (entry.is_directory()) continue;
    const std::string name =
        std::filesystem::relative(entry.path(), *out_).string();
    if (name == "state.pbstream") continue;
    const std::string original = testing::ReadFileOrEmpty(entry.path());
    ASSERT_FALSE(original.empty()) << name;
    EXPECT_TRUE(original == testing::ReadFileOrEmpty(exported + "/" + name))
        << name << " differs";
    ++compared;
  }
  // trajectory.tum, map.png/pgm/yaml, thermal_map.ply/pcd, top view, walls.
  EXPECT_GE(compared, 8);
  for (const char* name :
       {"trajectory.tum", "map.png", "map.pgm", "map.yaml", "thermal_map.ply",
        "thermal_map.pcd", "thermal_top_view.png",
        "thermal_walls/wall_01.png"}) {
    EXPECT_TRUE(std::filesystem::exists(exported + "/" + name)) << name;
  }
}

TEST_F(StateRoundTripTest, LoadingAndSavingGivesTheSameFile) {
  const std::string path = *out_ + "/state.pbstream";
  const absl::StatusOr<state::SavedState> saved = state::ReadStateFile(path);
  ASSERT_TRUE(saved.ok()) << saved.status();
  ASSERT_EQ(saved->trajectories.size(), 1u);
  EXPECT_GT(saved->nodes.size(), 20u);
  EXPECT_GT(saved->thermal_clouds.size(), 10u);
  EXPECT_GT(saved->thermal_map.temperature_size(), 1000);
  EXPECT_EQ(saved->session.site_name(), "site_floor");
  EXPECT_EQ(saved->session.hours_since_pour(), 24.);

  // Through the map builder (not frozen: the file's flags), the thermal
  // clouds decoded and encoded again (not the records as read), the thermal
  // map fused again from the loaded clouds and poses.
  mapping::MapBuilder map_builder(saved->options);
  ASSERT_TRUE(
      state::LoadIntoMapBuilder(*saved, /*freeze=*/false, &map_builder).ok());
  const mapping::PoseGraphState pose_graph = map_builder.SaveState();
  const auto clouds = state::ThermalCloudsOf(*saved);
  ASSERT_TRUE(clouds.ok());
  const auto thermal_map =
      state::FuseThermalMap(*clouds, pose_graph, saved->options);
  ASSERT_TRUE(thermal_map.ok()) << thermal_map.status();
  const state::SavedState again =
      state::CollectState(saved->options, saved->session, pose_graph,
                          /*loaded_clouds=*/{}, *clouds, *thermal_map);
  const std::string copy =
      testing::MakeTemporaryDirectory("state_again") + "/state.pbstream";
  ASSERT_TRUE(state::WriteStateFile(again, copy).ok());
  EXPECT_TRUE(testing::ReadFileOrEmpty(path) == testing::ReadFileOrEmpty(copy))
      << "the re-saved state differs";
}

TEST_F(StateRoundTripTest, InfoSummarisesAndDamageIsReported) {
  const std::string path = *out_ + "/state.pbstream";
  auto result = testing::RunThermalSlam("info --state=" + path);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  for (const char* text : {"content version 3, written by thermal_slam 0.2.0",
                           "site \"site_floor\"", "24.00 hours since pour",
                           "trajectory 0: ", "intra-submap",
                           "thermal clouds: ", "thermal map: ", "bytes"}) {
    EXPECT_THAT(result.output, HasSubstr(text));
  }
  const std::string damaged =
      testing::MakeTemporaryDirectory("state_damaged") + "/cut.pbstream";
  {
    const std::string bytes = testing::ReadFileOrEmpty(path);
    std::ofstream file(damaged, std::ios::binary);
    file << bytes.substr(0, bytes.size() / 2);
  }
  for (const char* command : {"info", "export"}) {
    result =
        testing::RunThermalSlam(std::string(command) + " --state=" + damaged +
                                " --output_dir=" + *out_ + "/unused");
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_THAT(result.output, HasSubstr(damaged));
  }
}

}  // namespace
}  // namespace thermal_slam
