#include "mapping/map_builder.h"

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "common/lua_configuration.h"
#include "common/time.h"
#include "gtest/gtest.h"
#include "mapping/map_frame.h"
#include "mapping/testing/synthetic_room.h"

namespace thermal_slam {
namespace mapping {
namespace {

// A laser-only robot (no IMU).
proto::ThermalSlamOptions LaserOnlyRobot() {
  const common::ConfigurationFileResolver resolver(
      {std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files"});
  proto::ThermalSlamOptions options;
  const absl::Status status =
      common::LoadLuaConfiguration(resolver, "carmen_flaser.lua", &options);
  EXPECT_TRUE(status.ok()) << status;
  return options;
}

proto::SensorSetupOptions SensorsWithLaserAt(
    const proto::ThermalSlamOptions& options, const double height) {
  proto::SensorSetupOptions sensors = options.sensors();
  sensors.set_laser_height_above_floor(height);
  sensors.set_floor_to_ceiling_height(0.);
  return sensors;
}

// Drives 'trajectory_id' 1 m along x through the synthetic room (20 scans at
// 10 Hz), then finishes it.
void DriveThroughTheRoom(const int trajectory_id, const double start_s,
                         MapBuilder* builder) {
  const std::vector<testing::Segment> room = testing::RoomWithLShapedObstacle();
  const std::string& topic = builder->options().sensors().laser().topic();
  for (int i = 0; i < 20; ++i) {
    const common::Rigid2d pose({2. + 0.05 * i, 2.}, 0.1);
    sensor::LaserScan scan;
    scan.time = common::FromNanoseconds(
        static_cast<int64_t>(std::llround(1e9 * (start_s + 0.1 * i))));
    for (const Eigen::Vector3f& point : testing::ScanFrom(room, pose)) {
      scan.beams.push_back(sensor::LaserBeam{std::atan2(point.y(), point.x()),
                                             point.head<2>().norm(), 0.f, 0.f});
    }
    builder->AddSensorData(trajectory_id, sensor::SensorMessage{topic, scan});
  }
  builder->FinishTrajectory(trajectory_id);
}

// x, y and rotation of a state record and a pose graph pose are the same bits.
void ExpectSamePlanarPose(const proto::Rigid3d& saved,
                          const common::Rigid3d& pose_graph) {
  EXPECT_EQ(saved.translation().x(), pose_graph.translation().x());
  EXPECT_EQ(saved.translation().y(), pose_graph.translation().y());
  EXPECT_EQ(saved.rotation().x(), pose_graph.rotation().x());
  EXPECT_EQ(saved.rotation().y(), pose_graph.rotation().y());
  EXPECT_EQ(saved.rotation().z(), pose_graph.rotation().z());
  EXPECT_EQ(saved.rotation().w(), pose_graph.rotation().w());
}

TEST(MapBuilderTest, SavedGlobalPosesAreInTheMapFrameOfEachTrajectory) {
  const proto::ThermalSlamOptions options = LaserOnlyRobot();
  MapBuilder builder(options);
  const int low =
      builder.AddTrajectoryBuilder(SensorsWithLaserAt(options, 0.45), nullptr);
  DriveThroughTheRoom(low, 0., &builder);
  const int unknown =
      builder.AddTrajectoryBuilder(SensorsWithLaserAt(options, 0.), nullptr);
  DriveThroughTheRoom(unknown, 10., &builder);
  builder.RunFinalOptimization();
  const PoseGraphState state = builder.SaveState();

  const auto pose_graph_nodes = builder.pose_graph()->GetTrajectoryNodes();
  int nodes[2] = {0, 0};
  for (const proto::NodeState& node : state.nodes) {
    const int trajectory = node.id().trajectory_id();
    ++nodes[trajectory];
    EXPECT_EQ(node.global_pose().translation().z(),
              trajectory == low ? 0.45 : 0.);
    // The pose graph's own poses stay in the laser plane.
    const common::Rigid3d& planar =
        pose_graph_nodes.at(FromProto(node.id())).global_pose;
    EXPECT_EQ(planar.translation().z(), 0.);
    ExpectSamePlanarPose(node.global_pose(), planar);
    // Local poses stay in the trajectory's local frame (laser plane).
    EXPECT_EQ(node.local_pose().translation().z(), 0.);
  }
  EXPECT_GE(nodes[0], 2);
  EXPECT_GE(nodes[1], 2);
  ASSERT_FALSE(state.submaps.empty());
  for (const proto::SubmapState& submap : state.submaps) {
    EXPECT_EQ(submap.global_pose().translation().z(),
              submap.id().trajectory_id() == low ? 0.45 : 0.);
  }
  for (const proto::TrajectoryState& trajectory : state.trajectories) {
    const proto::ScanPosesState& scans = trajectory.scans();
    for (int i = 0; i < scans.time_ns_size(); ++i) {
      EXPECT_EQ(scans.local_pose(7 * i + 2), 0.);
    }
  }
}

// Loading a saved state and saving it again gives the same records; a new
// trajectory continuing it gets its own laser's height.
// Sees every matched scan, fixes nothing.
class CountingRefiner : public LocalPoseRefiner {
 public:
  std::optional<double> RefineAlong(const Scan&,
                                    const Eigen::Vector2d&) override {
    return std::nullopt;
  }
  void AddScan(const Scan& scan) override { ++scans[scan.trajectory_id]; }
  std::map<int, int> scans;
};

// A refiner set after loading a state (whose trajectories have no local
// SLAM) reaches the trajectories added before and after it.
TEST(MapBuilderTest, ARefinerSetAfterLoadingReachesEveryNewTrajectory) {
  const proto::ThermalSlamOptions options = LaserOnlyRobot();
  MapBuilder first(options);
  DriveThroughTheRoom(
      first.AddTrajectoryBuilder(SensorsWithLaserAt(options, 0.45), nullptr),
      0., &first);
  first.RunFinalOptimization();
  MapBuilder second(options);
  ASSERT_TRUE(second.LoadState(first.SaveState(), /*freeze=*/true).ok());
  const int before =
      second.AddTrajectoryBuilder(SensorsWithLaserAt(options, 0.45), nullptr);
  CountingRefiner refiner;
  second.SetLocalPoseRefiner(&refiner);
  const int after =
      second.AddTrajectoryBuilder(SensorsWithLaserAt(options, 0.45), nullptr);
  DriveThroughTheRoom(before, 10., &second);
  DriveThroughTheRoom(after, 20., &second);
  EXPECT_GT(refiner.scans[before], 0);
  EXPECT_GT(refiner.scans[after], 0);
  EXPECT_EQ(refiner.scans.size(), 2u);
}

TEST(MapBuilderTest, LoadingKeepsTheRecordsAndContinuationTheFrames) {
  const proto::ThermalSlamOptions options = LaserOnlyRobot();
  MapBuilder first(options);
  DriveThroughTheRoom(
      first.AddTrajectoryBuilder(SensorsWithLaserAt(options, 0.45), nullptr),
      0., &first);
  first.RunFinalOptimization();
  const PoseGraphState saved = first.SaveState();

  MapBuilder second(options);
  ASSERT_TRUE(second.LoadState(saved, /*freeze=*/true).ok());
  // The pose graph holds the loaded poses in the laser plane.
  for (const auto& [id, node] : second.pose_graph()->GetTrajectoryNodes()) {
    EXPECT_EQ(node.global_pose.translation().z(), 0.);
  }
  const PoseGraphState again = second.SaveState();
  ASSERT_EQ(again.nodes.size(), saved.nodes.size());
  for (size_t i = 0; i < saved.nodes.size(); ++i) {
    EXPECT_EQ(again.nodes[i].SerializeAsString(),
              saved.nodes[i].SerializeAsString());
  }
  ASSERT_EQ(again.submaps.size(), saved.submaps.size());
  for (size_t i = 0; i < saved.submaps.size(); ++i) {
    EXPECT_EQ(again.submaps[i].SerializeAsString(),
              saved.submaps[i].SerializeAsString());
  }

  MapBuilder third(options);
  ASSERT_TRUE(third.LoadState(saved, /*freeze=*/true).ok());
  const int continued =
      third.AddTrajectoryBuilder(SensorsWithLaserAt(options, 0.3), nullptr);
  DriveThroughTheRoom(continued, 10., &third);
  third.RunFinalOptimization();
  const PoseGraphState continuation = third.SaveState();
  int new_nodes = 0;
  for (const proto::NodeState& node : continuation.nodes) {
    if (node.id().trajectory_id() == continued) {
      ++new_nodes;
      EXPECT_EQ(node.global_pose().translation().z(), 0.3);
    } else {
      EXPECT_EQ(node.SerializeAsString(),
                saved.nodes[node.id().node_index()].SerializeAsString());
    }
  }
  EXPECT_GE(new_nodes, 2);
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
