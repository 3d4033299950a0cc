// State files end to end on a short simulated site_floor run: `run` writes
// OUT/state.pbstream; `export` from it writes the same bytes as `run` did;
// loading the state into a map builder and saving it again gives the same
// file; `info` summarises it and names a damaged file.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/ply_writer.h"
#include "io/tum_trajectory.h"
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

// Two probes at thermal map points, read 2 degC below what the map says there
// (the map value is the mean within 10 cm: close to the point's own).
std::string ProbeCsv(const std::string& out, const std::string& extra_row) {
  const absl::StatusOr<std::vector<io::TimedPose>> poses =
      io::ReadTumTrajectory(out + "/trajectory.tum");
  EXPECT_TRUE(poses.ok()) << poses.status();
  const double time = 0.5e-9 * (common::ToNanoseconds(poses->front().time) +
                                common::ToNanoseconds(poses->back().time));
  const absl::StatusOr<io::PlyVertices> map =
      io::ReadPly(out + "/thermal_map.ply");
  EXPECT_TRUE(map.ok()) << map.status();
  const std::vector<float>& x = *map->FloatProperty("x");
  const std::vector<float>& y = *map->FloatProperty("y");
  const std::vector<float>& z = *map->FloatProperty("z");
  const std::vector<float>& t = *map->FloatProperty("temperature");
  // The coldest and the warmest point.
  const size_t cold = std::min_element(t.begin(), t.end()) - t.begin();
  const size_t warm = std::max_element(t.begin(), t.end()) - t.begin();
  std::string csv = "time,x,y,z,temperature_c\n";
  for (const size_t i : {cold, warm}) {
    absl::StrAppendFormat(&csv, "%.3f,%.4f,%.4f,%.4f,%.3f\n", time, x[i], y[i],
                          z[i], t[i] - 2.);
  }
  absl::StrAppend(&csv, extra_row);
  return csv;
}

TEST_F(StateRoundTripTest, ExportAnchorsTheThermalMapToProbes) {
  const std::string dir = testing::MakeTemporaryDirectory("state_probes");
  const std::string csv = dir + "/probes.csv";
  std::ofstream(csv) << ProbeCsv(*out_, "");
  const std::string exported = dir + "/anchored";
  const auto result = testing::RunThermalSlam(
      "export --state=" + *out_ + "/state.pbstream --output_dir=" + exported +
      " --reference_temperatures=" + csv);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("2 probes): fitted offset and gain"));
  EXPECT_THAT(result.output, HasSubstr("  line 2 ("));
  EXPECT_THAT(result.output, HasSubstr("  line 3 ("));
  const std::string ply =
      testing::ReadFileOrEmpty(exported + "/thermal_map.ply");
  EXPECT_THAT(ply, HasSubstr("\ncomment temperatures anchored to 2 contact "
                             "probe(s) of "));
  EXPECT_THAT(ply, HasSubstr("\ncomment probe line 2 at ("));
  EXPECT_THAT(ply, HasSubstr("\ncomment probe line 3 at ("));
  // The map reads about 2 degC colder; the rest as without probes.
  const absl::StatusOr<io::PlyVertices> before =
      io::ReadPly(*out_ + "/thermal_map.ply");
  const absl::StatusOr<io::PlyVertices> after =
      io::ReadPly(exported + "/thermal_map.ply");
  ASSERT_TRUE(before.ok() && after.ok());
  ASSERT_EQ(before->num_vertices(), after->num_vertices());
  double shift = 0.;
  const std::vector<float>& t0 = *before->FloatProperty("temperature");
  const std::vector<float>& t1 = *after->FloatProperty("temperature");
  for (size_t i = 0; i < t0.size(); ++i) shift += t1[i] - t0[i];
  EXPECT_NEAR(shift / t0.size(), -2., 0.5);
  EXPECT_EQ(testing::ReadFileOrEmpty(*out_ + "/trajectory.tum"),
            testing::ReadFileOrEmpty(exported + "/trajectory.tum"));
}

TEST_F(StateRoundTripTest, BadProbesAreErrorsNamingTheLineAndWriteNothing) {
  const std::string dir = testing::MakeTemporaryDirectory("state_bad_probes");
  for (const auto& [row, message] :
       {std::pair<std::string, std::string>{"1,2,3\n",
                                            "probes.csv:4: expected 5 columns"},
        {"1780387200,0,0,x,20\n",
         "probes.csv:4: column 4 (z): expected a "
         "finite number, got \"x\""},
        {"0,0,0,1,20\n", "probes.csv:4: time 0.000 s is outside the session"},
        {"", ""}}) {
    std::string csv = ProbeCsv(*out_, row);
    std::string expected = message;
    if (row.empty()) {
      // A probe 5 m above the first one: no wall point near it.
      const size_t start = csv.find('\n') + 1;
      const size_t end = csv.find('\n', start);
      std::vector<std::string> fields =
          absl::StrSplit(csv.substr(start, end - start), ',');
      fields[3] = absl::StrCat(std::stod(fields[3]) + 5.);
      csv = absl::StrCat(csv, absl::StrJoin(fields, ","), "\n");
      expected = "m from the nearest wall point of the thermal map";
    }
    std::ofstream(dir + "/probes.csv") << csv;
    const std::string exported = dir + "/out";
    const auto result = testing::RunThermalSlam(
        "export --state=" + *out_ + "/state.pbstream --output_dir=" + exported +
        " --reference_temperatures=" + dir + "/probes.csv");
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_THAT(result.output, HasSubstr(expected));
    if (row.empty()) {
      EXPECT_THAT(result.output, HasSubstr("probes.csv:4: "));
    }
    EXPECT_FALSE(std::filesystem::exists(exported)) << expected;
  }
}

}  // namespace
}  // namespace thermal_slam
