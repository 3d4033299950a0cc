#include "thermal_slam/state/state_file.h"

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

#include "common/testing/scratch_directory.h"
#include "common/version.h"
#include "gtest/gtest.h"
#include "io/proto_stream.h"
#include "thermal_slam/state/small_state_for_testing.h"

namespace thermal_slam {
namespace state {
namespace {

std::string TempPath(const std::string& name) {
  const std::filesystem::path dir =
      common::testing::ScratchDirectory("state_file_test");
  return (dir / name).string();
}

std::string ReadBytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream buffer;
  buffer << file.rdbuf();
  return buffer.str();
}

SavedState SmallState() { return SmallStateForTesting("unit test site"); }

// Writes 'records' as a state file, bypassing WriteStateFile's checks.
void WriteRecords(const std::vector<proto::StateRecord>& records,
                  const std::string& path) {
  io::ProtoStreamWriter writer(path);
  for (const proto::StateRecord& record : records) {
    ASSERT_TRUE(writer.WriteProto(record).ok());
  }
  ASSERT_TRUE(writer.Close().ok());
}

std::vector<proto::StateRecord> RecordsOf(const std::string& path) {
  auto reader = io::ProtoStreamReader::Open(path);
  EXPECT_TRUE(reader.ok());
  std::vector<proto::StateRecord> records;
  proto::StateRecord record;
  while (true) {
    const auto more = (*reader)->ReadProto(&record);
    EXPECT_TRUE(more.ok()) << more.status();
    if (!more.ok() || !*more) break;
    records.push_back(record);
  }
  return records;
}

TEST(StateFileTest, WriteReadWriteIsByteIdentical) {
  const std::string path = TempPath("a.pbstream");
  const SavedState state = SmallState();
  ASSERT_TRUE(WriteStateFile(state, path).ok());
  const absl::StatusOr<SavedState> read = ReadStateFile(path);
  ASSERT_TRUE(read.ok()) << read.status();
  EXPECT_EQ(read->header.software_version(), common::kThermalSlamVersion);
  EXPECT_EQ(read->session.site_name(), "unit test site");
  EXPECT_EQ(read->session.hours_since_pour(), 24.5);
  EXPECT_EQ(read->nodes.size(), 2u);
  EXPECT_EQ(read->constraints.size(), 2u);
  EXPECT_EQ(read->thermal_clouds.size(), 1u);
  EXPECT_EQ(read->thermal_map.temperature_size(), 2);
  const std::string again = TempPath("b.pbstream");
  ASSERT_TRUE(WriteStateFile(*read, again).ok());
  EXPECT_EQ(ReadBytes(path), ReadBytes(again));
  // Records in the documented order: header, options, session, trajectory,
  // submap, 2 nodes, 2 constraints, thermal cloud, thermal map.
  const auto records = RecordsOf(path);
  ASSERT_EQ(records.size(), 11u);
  EXPECT_TRUE(records[3].has_trajectory());
  EXPECT_TRUE(records[4].has_submap());
  EXPECT_TRUE(records[5].has_node());
  EXPECT_TRUE(records[7].has_constraint());
  EXPECT_TRUE(records[9].has_thermal_cloud());
  EXPECT_TRUE(records[10].has_thermal_map());
}

// A content version 2 file (thermal_slam before the map frame) held the
// global poses in the laser plane: reading moves them into the map frame with
// the trajectory's laser height, once; the rest stays as it was.
TEST(StateFileTest, ContentVersion2PosesAreMovedIntoTheMapFrame) {
  SavedState old = SmallState();
  old.header.set_content_version(2);
  old.header.set_software_version("0.2.0");
  old.trajectories[0].mutable_sensors()->set_laser_height_above_floor(0.4);
  old.nodes[1].mutable_global_pose()->mutable_translation()->set_x(0.7);
  const std::string path = TempPath("version2.pbstream");
  ASSERT_TRUE(WriteStateFile(old, path).ok());

  const absl::StatusOr<SavedState> read = ReadStateFile(path);
  ASSERT_TRUE(read.ok()) << read.status();
  EXPECT_EQ(read->read_content_version, 2u);
  EXPECT_EQ(read->header.content_version(), kStateContentVersion);
  EXPECT_EQ(read->header.software_version(), "0.2.0");
  ASSERT_EQ(read->nodes.size(), old.nodes.size());
  for (size_t i = 0; i < old.nodes.size(); ++i) {
    proto::NodeState expected = old.nodes[i];
    expected.mutable_global_pose()->mutable_translation()->set_z(0.4);
    EXPECT_EQ(read->nodes[i].SerializeAsString(), expected.SerializeAsString())
        << i;
  }
  ASSERT_EQ(read->submaps.size(), 1u);
  proto::SubmapState submap = old.submaps[0];
  submap.mutable_global_pose()->mutable_translation()->set_z(0.4);
  EXPECT_EQ(read->submaps[0].SerializeAsString(), submap.SerializeAsString());
  EXPECT_EQ(read->trajectories[0].SerializeAsString(),
            old.trajectories[0].SerializeAsString());
  EXPECT_EQ(read->constraints[0].SerializeAsString(),
            old.constraints[0].SerializeAsString());

  // Written back it is a current file, read as it is (not raised again).
  const std::string again = TempPath("version2_rewritten.pbstream");
  ASSERT_TRUE(WriteStateFile(*read, again).ok());
  const absl::StatusOr<SavedState> reread = ReadStateFile(again);
  ASSERT_TRUE(reread.ok()) << reread.status();
  EXPECT_EQ(reread->read_content_version, kStateContentVersion);
  EXPECT_EQ(reread->nodes[1].global_pose().translation().z(), 0.4);
  EXPECT_EQ(reread->submaps[0].global_pose().translation().z(), 0.4);
}

void ExpectReadError(const std::vector<proto::StateRecord>& records,
                     const std::string& expected) {
  const std::string path = TempPath("bad.pbstream");
  WriteRecords(records, path);
  const absl::StatusOr<SavedState> read = ReadStateFile(path);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find(path), std::string::npos)
      << read.status();
  EXPECT_NE(read.status().message().find(expected), std::string::npos)
      << read.status();
}

TEST(StateFileTest, ContentErrorsNameTheRecord) {
  const std::string path = TempPath("good.pbstream");
  ASSERT_TRUE(WriteStateFile(SmallState(), path).ok());
  const std::vector<proto::StateRecord> good = RecordsOf(path);

  auto records = good;
  records[0].mutable_header()->set_content_version(kStateContentVersion + 1);
  records[0].mutable_header()->set_software_version("9.0.0");
  ExpectReadError(records, "written by thermal_slam 9.0.0) is newer");

  records = good;
  records[0].mutable_header()->set_content_version(1);
  records[0].mutable_header()->set_software_version("0.2.0");
  ExpectReadError(records,
                  "content version 1 (written by thermal_slam 0.2.0) is an "
                  "older layout");

  records = good;
  std::swap(records[5], records[7]);  // a constraint before a node
  ExpectReadError(records, "record 6: unexpected node record");

  records = good;
  records.erase(records.begin() + 1);  // no options
  ExpectReadError(records, "record 1: unexpected session metadata");

  records = good;
  records.pop_back();  // no thermal map
  ExpectReadError(records, "no thermal map record");

  records = good;
  records[8].mutable_constraint()->mutable_node_id()->set_node_index(5);
  ExpectReadError(records, "the file holds no such node");

  records = good;
  records[6].mutable_node()->mutable_gravity_aligned_returns()->add_xyz(1.f);
  ExpectReadError(records, "node (0, 1) gravity_aligned_returns");

  records = good;
  records[9].mutable_thermal_cloud()->mutable_range()->append(4, '\0');
  ExpectReadError(records,
                  "column range has 8 bytes, expected 4 (4 per point)");

  records = good;
  records[9].mutable_thermal_cloud()->set_run_length(0, 2);
  ExpectReadError(records, "the runs hold 2 points, num_points says 1");

  records = good;
  records[9].mutable_thermal_cloud()->set_z_index(0, 1);
  ExpectReadError(records, "point 0: z_index 1 is not below the 1 z_values");

  records = good;
  records[3].mutable_trajectory()->mutable_scans()->add_time_ns(5000);
  ExpectReadError(records, "trajectory 0 scans: 4 stamps");

  records = good;
  records[3].mutable_trajectory()->mutable_scans()->set_node_index(2, 9);
  ExpectReadError(records, "names node 9 which the file does not hold");

  records = good;
  records[9].mutable_thermal_cloud()->set_node_time_ns(1);
  ExpectReadError(records, "differs from the node's 1200 ns");

  records = good;
  records[6].mutable_node()->mutable_id()->set_trajectory_id(3);
  ExpectReadError(records, "is not among trajectory 0's nodes");
}

TEST(StateFileTest, InconsistentStateIsNotWrittenAndTheOldFileStays) {
  const std::string path = TempPath("keep.pbstream");
  ASSERT_TRUE(WriteStateFile(SmallState(), path).ok());
  const std::string before = ReadBytes(path);
  SavedState bad = SmallState();
  bad.constraints[0].mutable_submap_id()->set_submap_index(4);
  const absl::Status status = WriteStateFile(bad, path);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("not writing"), std::string::npos);
  EXPECT_EQ(ReadBytes(path), before);
}

// The state's clouds from 'first_deferred' on, moved into a
// DeferredThermalClouds that records how often each one was made.
DeferredThermalClouds Defer(SavedState* state, const size_t first_deferred,
                            std::vector<int>* times_made) {
  auto clouds = std::make_shared<std::vector<proto::ThermalCloudState>>(
      state->thermal_clouds.begin() + first_deferred,
      state->thermal_clouds.end());
  state->thermal_clouds.resize(first_deferred);
  times_made->assign(clouds->size(), 0);
  DeferredThermalClouds deferred;
  deferred.size = clouds->size();
  deferred.make = [clouds, times_made](const size_t i) {
    ++(*times_made)[i];  // each i on one thread only
    return (*clouds)[i];
  };
  return deferred;
}

TEST(StateFileTest, DeferredCloudsWriteTheSameBytes) {
  SavedState state = SmallState();
  // A cloud for the first node too, so that one is written from the state
  // and one made as it is written.
  proto::ThermalCloudState first = state.thermal_clouds[0];
  *first.mutable_node_id() = state.nodes[0].id();
  first.set_node_time_ns(state.nodes[0].time_ns());
  state.thermal_clouds.insert(state.thermal_clouds.begin(), first);
  const std::string eager_path = TempPath("eager.pbstream");
  ASSERT_TRUE(WriteStateFile(state, eager_path).ok());
  for (const size_t first_deferred : {0, 1, 2}) {
    SavedState split = state;
    std::vector<int> times_made;
    const DeferredThermalClouds deferred =
        Defer(&split, first_deferred, &times_made);
    const std::string path = TempPath("deferred.pbstream");
    ASSERT_TRUE(WriteStateFile(split, path, deferred).ok()) << first_deferred;
    EXPECT_EQ(ReadBytes(path), ReadBytes(eager_path)) << first_deferred;
    EXPECT_EQ(times_made, std::vector<int>(2 - first_deferred, 1));
  }
}

TEST(StateFileTest, BadDeferredCloudIsNotWrittenAndTheOldFileStays) {
  const std::string path = TempPath("keep_deferred.pbstream");
  ASSERT_TRUE(WriteStateFile(SmallState(), path).ok());
  const std::string before = ReadBytes(path);
  std::vector<int> times_made;
  {
    // The same node's cloud twice: once in the state, once deferred.
    SavedState twice = SmallState();
    twice.thermal_clouds.push_back(twice.thermal_clouds[0]);
    const absl::Status status =
        WriteStateFile(twice, path, Defer(&twice, 1, &times_made));
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.message().find("not writing " + path), std::string::npos)
        << status;
    EXPECT_NE(status.message().find("ascending and unique"), std::string::npos)
        << status;
    EXPECT_EQ(ReadBytes(path), before);
  }
  {
    SavedState unknown_node = SmallState();
    unknown_node.thermal_clouds[0].mutable_node_id()->set_node_index(7);
    const absl::Status status = WriteStateFile(
        unknown_node, path, Defer(&unknown_node, 0, &times_made));
    ASSERT_FALSE(status.ok());
    EXPECT_NE(status.message().find("no such node"), std::string::npos)
        << status;
    EXPECT_EQ(ReadBytes(path), before);
  }
}

TEST(StateFileTest, MissingFileIsAnError) {
  const auto read = ReadStateFile(TempPath("does_not_exist.pbstream"));
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find("does_not_exist.pbstream"),
            std::string::npos);
}

}  // namespace
}  // namespace state
}  // namespace thermal_slam
