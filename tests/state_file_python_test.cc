// scripts/read_state.py reads state files written by io::ProtoStreamWriter with
// nothing but python3-protobuf and the .proto files (independently of the C++
// reader), and rejects damaged ones.
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/proto_stream.h"
#include "proto/state.pb.h"
#include "tests/testing/run_program.h"
#include "thermal_slam/state/state_file.h"
#include "thermal_slam/thermal/thermal_state.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;

constexpr int kNodesPerTrajectory = 4;
constexpr int kPointsPerNode = 30;
constexpr int kThermalCloudPoints = 25;
constexpr int kThermalMapPoints = 1234;

// kThermalCloudPoints points in columns of 5 (ascending heights), values
// that differ from cloud to cloud.
thermal::ThermalCloud TestCloud(const int cloud_index) {
  thermal::ThermalCloud cloud;
  for (int i = 0; i < kThermalCloudPoints; ++i) {
    const int column = 3 * (i / 5) + cloud_index;
    cloud.points.push_back(thermal::ThermalPoint{
        Eigen::Vector3f(0.5f * column, -1.25f, -0.4f + 0.1f * (i % 5)),
        Eigen::Vector2f(0.6f, -0.8f), 20.f + 0.125f * i + cloud_index,
        2.f + 0.01f * i, 0.5f - 0.001f * i, 0.003f + 0.0001f * i, column});
  }
  return cloud;
}

std::string ReadStateCommand(const std::string& path) {
  return absl::StrCat("/usr/bin/python3 ", THERMAL_SLAM_SOURCE_DIR,
                      "/scripts/read_state.py --json '", path, "'");
}

// A state in the documented record order: header, options, session, per
// trajectory its trajectory, submaps and nodes, constraints, thermal clouds,
// thermal map.
void WriteState(const std::string& path) {
  io::ProtoStreamWriter writer(path);
  proto::StateRecord record;
  record.mutable_header()->set_content_version(state::kStateContentVersion);
  record.mutable_header()->set_software_version("9.8.7");
  ASSERT_TRUE(writer.WriteProto(record).ok());
  record.Clear();
  record.mutable_options()->set_robot_name("sim_robot");
  ASSERT_TRUE(writer.WriteProto(record).ok());
  record.Clear();
  record.mutable_session()->set_site_name("site_floor");
  record.mutable_session()->set_robot_name("sim_robot");
  record.mutable_session()->set_hours_since_pour(48.0);
  ASSERT_TRUE(writer.WriteProto(record).ok());
  for (int trajectory = 0; trajectory < 2; ++trajectory) {
    record.Clear();
    record.mutable_trajectory()->set_trajectory_id(trajectory);
    record.mutable_trajectory()->set_frozen(trajectory == 0);
    ASSERT_TRUE(writer.WriteProto(record).ok());
    for (int submap = 0; submap < 2; ++submap) {
      record.Clear();
      record.mutable_submap()->mutable_id()->set_trajectory_id(trajectory);
      record.mutable_submap()->mutable_id()->set_submap_index(submap);
      ASSERT_TRUE(writer.WriteProto(record).ok());
    }
    for (int node = 0; node < kNodesPerTrajectory; ++node) {
      record.Clear();
      proto::NodeState* state = record.mutable_node();
      state->mutable_id()->set_trajectory_id(trajectory);
      state->mutable_id()->set_node_index(node);
      for (int i = 0; i < 3 * kPointsPerNode; ++i) {
        state->mutable_filtered_gravity_aligned_point_cloud()->add_xyz(0.1f *
                                                                       i);
      }
      ASSERT_TRUE(writer.WriteProto(record).ok());
    }
  }
  for (int constraint = 0; constraint < 5; ++constraint) {
    record.Clear();
    record.mutable_constraint()->set_translation_weight(constraint);
    ASSERT_TRUE(writer.WriteProto(record).ok());
  }
  for (int cloud = 0; cloud < 3; ++cloud) {
    record.Clear();
    *record.mutable_thermal_cloud() = thermal::ThermalCloudToProto(
        mapping::NodeId{1, cloud}, TestCloud(cloud));
    ASSERT_TRUE(writer.WriteProto(record).ok());
  }
  record.Clear();
  for (int i = 0; i < kThermalMapPoints; ++i) {
    record.mutable_thermal_map()->add_temperature(18.5f + 0.01f * i);
  }
  ASSERT_TRUE(writer.WriteProto(record).ok());
  ASSERT_TRUE(writer.Close().ok());
}

TEST(StateFilePythonTest, PythonReadsTheCppWritersFile) {
  const std::string path =
      testing::MakeTemporaryDirectory("state_file_python") + "/state.pbstream";
  WriteState(path);
  const testing::ProgramResult result =
      testing::RunCommand(ReadStateCommand(path));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::string& out = result.output;
  EXPECT_THAT(out, HasSubstr("\"format_version\": 1"));
  EXPECT_THAT(out, HasSubstr("\"records\": 26"));
  // Records by kind (the quotes keep "node" apart from "node_points").
  for (const auto& [kind, count] :
       std::vector<std::pair<std::string, int>>{{"header", 1},
                                                {"options", 1},
                                                {"session", 1},
                                                {"trajectory", 2},
                                                {"submap", 4},
                                                {"node", 8},
                                                {"constraint", 5},
                                                {"thermal_cloud", 3},
                                                {"thermal_map", 1}}) {
    EXPECT_THAT(out, HasSubstr(absl::StrCat("\"", kind, "\": ", count)))
        << kind;
  }
  EXPECT_THAT(out, HasSubstr("\"software_version\": \"9.8.7\""));
  EXPECT_THAT(out, HasSubstr("\"site_name\": \"site_floor\""));
  EXPECT_THAT(out, HasSubstr("\"hours_since_pour\": 48.0"));
  EXPECT_THAT(out, HasSubstr("\"trajectories\": [0, 1]"));
  EXPECT_THAT(out, HasSubstr("\"frozen_trajectories\": [0]"));
  EXPECT_THAT(
      out, HasSubstr(absl::StrCat("\"node_points\": ",
                                  2 * kNodesPerTrajectory * kPointsPerNode)));
  EXPECT_THAT(out, HasSubstr(absl::StrCat("\"thermal_cloud_points\": ",
                                          3 * kThermalCloudPoints)));
  EXPECT_THAT(out, HasSubstr(absl::StrCat("\"thermal_map_points\": ",
                                          kThermalMapPoints)));
  EXPECT_THAT(out, HasSubstr("\"thermal_map_temperature_min\": 18.5"));
}

// The Python decoder of the thermal cloud layout (runs, heights, byte-planed
// and delta-coded float columns) gives back the points the C++ writer packed.
TEST(StateFilePythonTest, PythonDecodesAThermalCloud) {
  const std::string path =
      testing::MakeTemporaryDirectory("state_file_python_cloud") +
      "/state.pbstream";
  WriteState(path);
  const testing::ProgramResult result =
      testing::RunCommand(ReadStateCommand(path) + " --cloud=1,2");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const thermal::ThermalCloud cloud = TestCloud(2);
  // Values rounded to 4 decimals, as read_state.py prints them.
  const auto list = [&](auto value_of) {
    std::vector<std::string> values;
    for (const thermal::ThermalPoint& point : cloud.points) {
      std::string value = absl::StrFormat("%.4f", value_of(point));
      while (value.back() == '0' && value[value.size() - 2] != '.') {
        value.pop_back();
      }
      values.push_back(value);
    }
    return absl::StrCat("[", absl::StrJoin(values, ", "), "]");
  };
  const std::string& out = result.output;
  EXPECT_THAT(out,
              HasSubstr(absl::StrCat(
                  "\"column\": [",
                  absl::StrJoin(std::vector<int>{2, 2, 2, 2, 2, 5, 5}, ", "))));
  for (const auto& [key, values] :
       std::vector<std::pair<std::string, std::string>>{
           {"x", list([](const auto& p) { return p.position.x(); })},
           {"y", list([](const auto& p) { return p.position.y(); })},
           {"z", list([](const auto& p) { return p.position.z(); })},
           {"normal_x", list([](const auto& p) { return p.normal.x(); })},
           {"temperature", list([](const auto& p) { return p.temperature; })},
           {"range", list([](const auto& p) { return p.range; })},
           {"incidence", list([](const auto& p) { return p.incidence; })},
           {"footprint", list([](const auto& p) { return p.footprint; })}}) {
    EXPECT_THAT(out, HasSubstr(absl::StrCat("\"", key, "\": ", values))) << key;
  }
}

TEST(StateFilePythonTest, PythonRejectsDamagedFiles) {
  const std::string folder =
      testing::MakeTemporaryDirectory("state_file_python_damaged");
  const std::string path = folder + "/state.pbstream";
  WriteState(path);
  const std::string bytes = testing::ReadFileOrEmpty(path);
  ASSERT_GT(bytes.size(), 100u);
  const std::string damaged = folder + "/damaged.pbstream";
  {
    // A flip inside the first record's compressed body (after 12 + 12 bytes).
    std::string flipped = bytes;
    flipped[12 + 12 + 2] ^= 0x04;
    ASSERT_TRUE(io::WriteFileAtomically(damaged, flipped).ok());
    const testing::ProgramResult result =
        testing::RunCommand(ReadStateCommand(damaged));
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_THAT(result.output,
                HasSubstr(damaged + ": record 0 at byte 12: CRC-32 mismatch"));
  }
  {
    // Cut at the last record boundary: only the end marker is missing.
    ASSERT_TRUE(
        io::WriteFileAtomically(damaged, bytes.substr(0, bytes.size() - 20))
            .ok());
    const testing::ProgramResult result =
        testing::RunCommand(ReadStateCommand(damaged));
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_THAT(result.output, HasSubstr("no end marker"));
  }
  {
    ASSERT_TRUE(io::WriteFileAtomically(damaged, "").ok());
    const testing::ProgramResult result =
        testing::RunCommand(ReadStateCommand(damaged));
    EXPECT_EQ(result.exit_code, 1) << result.output;
    EXPECT_THAT(result.output, HasSubstr("is empty"));
  }
}

}  // namespace
}  // namespace thermal_slam
