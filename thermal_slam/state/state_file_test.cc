#include "thermal_slam/state/state_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/version.h"
#include "gtest/gtest.h"
#include "io/proto_stream.h"
#include "mapping/pose_graph_state.h"
#include "mapping/submap_2d.h"
#include "thermal_slam/thermal/thermal_state.h"

namespace thermal_slam {
namespace state {
namespace {

std::string TempPath(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("state_file_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string ReadBytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream buffer;
  buffer << file.rdbuf();
  return buffer.str();
}

// One trajectory with one submap, two nodes, two constraints, a thermal
// cloud for the second node and a two-point thermal map.
SavedState SmallState() {
  SavedState state;
  state.header = CurrentHeader();
  state.options.set_robot_name("test_robot");
  state.session.set_site_name("unit test site");
  state.session.set_start_time_ns(1000);
  state.session.set_end_time_ns(2000);
  state.session.set_hours_since_pour(24.5);

  proto::TrajectoryState& trajectory = state.trajectories.emplace_back();
  trajectory.set_trajectory_id(0);
  for (int i = 0; i < 3; ++i) {
    trajectory.mutable_scans()->add_time_ns(1000 + 100 * i);
    for (const double v : {0.1 * i, 0., 0., 0., 0., 0., 1.}) {
      trajectory.mutable_scans()->add_local_pose(v);
    }
    trajectory.mutable_scans()->add_node_index(i == 1 ? -1 : i / 2);
  }

  auto grid = std::make_unique<mapping::ProbabilityGrid>(mapping::MapLimits(
      0.05, Eigen::Vector2d(1., 1.), mapping::CellLimits{40, 40}));
  grid->SetProbability(Eigen::Array2i(3, 4), 0.8f);
  grid->FinishUpdate();
  mapping::Submap2D submap(Eigen::Vector2f(0.f, 0.f), std::move(grid));
  proto::SubmapState& submap_state = state.submaps.emplace_back();
  submap_state.mutable_id()->set_trajectory_id(0);
  submap_state.mutable_id()->set_submap_index(0);
  submap_state.mutable_global_pose()->mutable_rotation()->set_w(1.);
  *submap_state.mutable_submap() = submap.ToProto();

  for (int i = 0; i < 2; ++i) {
    mapping::TrajectoryNode node;
    auto data = std::make_shared<mapping::TrajectoryNode::Data>();
    data->time = common::FromNanoseconds(1000 + 200 * i);
    data->gravity_aligned_returns = {{1.f, 0.5f * i, 0.f}};
    data->filtered_gravity_aligned_point_cloud = {{1.f, 0.5f * i, 0.f}};
    data->local_pose =
        common::Rigid3d::FromRigid2(common::Rigid2d({0.2 * i, 0.}, 0.));
    node.constant_data = data;
    node.global_pose = data->local_pose;
    state.nodes.push_back(mapping::NodeToProto(mapping::NodeId{0, i}, node));
    state.constraints.push_back(mapping::ConstraintToProto(
        mapping::Constraint{mapping::SubmapId{0, 0},
                            mapping::NodeId{0, i},
                            {data->local_pose, 10., 20.},
                            mapping::Constraint::INTRA_SUBMAP}));
  }
  thermal::ThermalCloud cloud;
  cloud.node_time = common::FromNanoseconds(1200);
  cloud.image_time = common::FromNanoseconds(1190);
  cloud.points.push_back(thermal::ThermalPoint{
      {1.f, 0.5f, 0.3f}, {-1.f, 0.f}, 21.5f, 1.1f, 0.1f, 0.002f, 0});
  state.thermal_clouds.push_back(
      thermal::ThermalCloudToProto(mapping::NodeId{0, 1}, cloud));
  std::vector<thermal::ThermalMapPoint> points(2);
  for (auto& point : points) {
    point = thermal::ThermalMapPoint{{1.f, 0.5f, 0.3f},
                                     {-1.f, 0.f},
                                     21.5f,
                                     0.f,
                                     1,
                                     common::FromNanoseconds(1190),
                                     common::FromNanoseconds(1190),
                                     0.f};
  }
  state.thermal_map = thermal::ThermalMapToProto(points);
  return state;
}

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

TEST(StateFileTest, MissingFileIsAnError) {
  const auto read = ReadStateFile(TempPath("does_not_exist.pbstream"));
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find("does_not_exist.pbstream"),
            std::string::npos);
}

}  // namespace
}  // namespace state
}  // namespace thermal_slam
