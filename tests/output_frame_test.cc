// One map frame for every output of a run (DESIGN.md "Units and conventions"):
// on a short simulated site_floor run, trajectory.tum, thermal_map.ply, the
// thermal map from the true poses, map.yaml and the state overlay with no
// offset: the floor at z = 0, the laser at z =
// sensors.laser_height_above_floor.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "common/lua_configuration.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/ply_writer.h"
#include "io/tum_trajectory.h"
#include "sensor/simulation/scenario.h"
#include "sensor/simulation/scene.h"
#include "tests/testing/run_program.h"
#include "thermal_slam/evaluation/trajectory_metrics.h"
#include "thermal_slam/state/state_file.h"
#include "thermal_slam/thermal/thermal_map_evaluation.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;

// sim_robot.lua's laser height and ceiling, the simulated site's floor
// (nominal height 0) and thermal.lua's extrusion margin above the floor.
constexpr double kLaserHeight = 0.40;
constexpr double kCeiling = 3.00;
constexpr double kFloorMargin = 0.05;

// One simulated run shared by the tests of this file, with the thermal map
// also built from the true poses.
class OutputFrameTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    data_ = new std::string(testing::MakeTemporaryDirectory("frame_sim"));
    out_ = new std::string(testing::MakeTemporaryDirectory("frame_out"));
    auto result = testing::RunThermalSlam(
        "simulate --scenario=site_floor --seed=2 --duration_s=20 "
        "--output_dir=" +
        *data_);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const std::string config = testing::MakeTemporaryDirectory("frame_config");
    {
      std::ofstream file(config + "/robot.lua");
      file << "include \"sim_robot.lua\"\n"
           << "options.thermal.output.ground_truth_trajectory = \"" << *data_
           << "/ground_truth.tum\"\nreturn options\n";
    }
    result = testing::RunThermalSlam(
        "run --progress=false --configuration_directory=" + config +
        " --configuration_basename=robot.lua --input=" + *data_ +
        "/site_floor.bag --output_dir=" + *out_);
    ASSERT_EQ(result.exit_code, 0) << result.output;
  }
  static void TearDownTestSuite() {
    delete data_;
    delete out_;
  }

  // The sorted z column of a PLY file.
  static std::vector<float> Heights(const std::string& path) {
    const auto ply = io::ReadPly(path);
    EXPECT_TRUE(ply.ok()) << ply.status();
    if (!ply.ok() || ply->FloatProperty("z") == nullptr) return {};
    std::vector<float> z = *ply->FloatProperty("z");
    std::sort(z.begin(), z.end());
    return z;
  }
  static float Quantile(const std::vector<float>& sorted, const double q) {
    return sorted[static_cast<size_t>(q * (sorted.size() - 1))];
  }
  // The simulated site's surfaces (for the distance of map points to them).
  static sensor::simulation::Scene SiteFloor() {
    const auto scenario = sensor::simulation::LoadScenario(
        common::ConfigurationFileResolver(
            {std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files"}),
        "site_floor");
    EXPECT_TRUE(scenario.ok()) << scenario.status();
    return sensor::simulation::Scene(scenario.ok() ? scenario->site()
                                                   : proto::SimSiteOptions());
  }

  static std::string* data_;
  static std::string* out_;
};
std::string* OutputFrameTest::data_ = nullptr;
std::string* OutputFrameTest::out_ = nullptr;

TEST_F(OutputFrameTest, TheLaserIsItsHeightAboveTheThermalMapsFloor) {
  const auto trajectory = io::ReadTumTrajectory(*out_ + "/trajectory.tum");
  ASSERT_TRUE(trajectory.ok()) << trajectory.status();
  ASSERT_GT(trajectory->size(), 100u);
  for (const io::TimedPose& pose : *trajectory) {
    ASSERT_NEAR(pose.pose.translation().z(), kLaserHeight, 1e-9);
  }
  // The walls stand on the floor (z = 0) and reach the ceiling: the lowest
  // points are the extrusion's first height above the floor, none is below
  // the floor or above the ceiling.
  const std::vector<float> z = Heights(*out_ + "/thermal_map.ply");
  ASSERT_GT(z.size(), 5000u);
  EXPECT_GE(z.front(), 0.f);
  EXPECT_NEAR(z.front(), kFloorMargin, 0.05);
  EXPECT_LE(z.back(), kCeiling);
  EXPECT_GT(z.back(), kCeiling - 0.2);
  // Overlaid, the laser is its height above the map's floor.
  EXPECT_NEAR(trajectory->front().pose.translation().z() - z.front(),
              kLaserHeight - kFloorMargin, 0.05);
}

// The map from the true poses (ground_truth.tum: the simulator's floor at
// z = 0, the laser above it) lies on the true walls as it is, and its lowest
// points sit where the SLAM map's do.
TEST_F(OutputFrameTest, TheThermalMapFromTheTruePosesHasTheSameFloor) {
  const std::vector<float> slam = Heights(*out_ + "/thermal_map.ply");
  const std::vector<float> true_poses =
      Heights(*out_ + "/thermal_map_ground_truth_poses.ply");
  ASSERT_GT(slam.size(), 5000u);
  ASSERT_GT(true_poses.size(), 5000u);
  // The true poses follow the floor's undulations (+-0.16 m): compare the
  // lowest percent, not the lowest point.
  EXPECT_NEAR(Quantile(true_poses, 0.01), Quantile(slam, 0.01), 0.05);

  const auto map = thermal::ReadTemperaturePly(
      *out_ + "/thermal_map_ground_truth_poses.ply");
  const auto truth = thermal::ReadTemperaturePly(*data_ + "/wall_truth.ply");
  ASSERT_TRUE(map.ok() && truth.ok());
  const sensor::simulation::Scene scene = SiteFloor();
  const auto evaluation =
      thermal::EvaluateThermalMap(*map, *truth, common::Rigid3d::Identity(),
                                  0.10, [&scene](const Eigen::Vector3d& p) {
                                    return scene.DistanceToNearestSurface(p);
                                  });
  ASSERT_TRUE(evaluation.ok()) << evaluation.status();
  EXPECT_LT(evaluation->off_surface_fraction, 0.05);
}

// What an independent tool does: align the map by the trajectory alone
// (rotation about z and a 3D translation, least squares against the ground
// truth). With one frame for both files that puts the walls where they are.
TEST_F(OutputFrameTest, AlignedByTheTrajectoryTheMapLiesOnTheTrueWalls) {
  const auto estimate = io::ReadTumTrajectory(*out_ + "/trajectory.tum");
  const auto ground_truth = io::ReadTumTrajectory(*data_ + "/ground_truth.tum");
  ASSERT_TRUE(estimate.ok() && ground_truth.ok());
  const auto ate = evaluation::ComputeAbsoluteTrajectoryError(
      *estimate, *ground_truth, /*max_interpolation_gap_s=*/0.1);
  ASSERT_TRUE(ate.ok()) << ate.status();
  // The z part of the alignment: the mean height difference.
  double dz = 0.;
  int n = 0;
  for (const io::TimedPose& pose : *estimate) {
    const auto after = std::lower_bound(
        ground_truth->begin(), ground_truth->end(), pose.time,
        [](const io::TimedPose& p, common::Time t) { return p.time < t; });
    if (after == ground_truth->end()) continue;
    dz += after->pose.translation().z() - pose.pose.translation().z();
    ++n;
  }
  ASSERT_GT(n, 100);
  dz /= n;
  // The true laser is 0.40 m above an undulating floor, the estimate 0.40 m
  // above the nominal one.
  EXPECT_LT(std::abs(dz), 0.1);

  const auto map = thermal::ReadTemperaturePly(*out_ + "/thermal_map.ply");
  const auto truth = thermal::ReadTemperaturePly(*data_ + "/wall_truth.ply");
  ASSERT_TRUE(map.ok() && truth.ok());
  const sensor::simulation::Scene scene = SiteFloor();
  const auto surface_distance = [&scene](const Eigen::Vector3d& p) {
    return scene.DistanceToNearestSurface(p);
  };
  // `evaluate_thermal --trajectory`'s alignment (in the plane), and the one
  // with the height difference.
  const common::Rigid3d planar = common::Rigid3d::FromRigid2(ate->alignment);
  const auto in_plane =
      thermal::EvaluateThermalMap(*map, *truth, planar, 0.10, surface_distance);
  const auto by_trajectory = thermal::EvaluateThermalMap(
      *map, *truth,
      common::Rigid3d::Translation(Eigen::Vector3d(0., 0., dz)) * planar, 0.10,
      surface_distance);
  ASSERT_TRUE(in_plane.ok() && by_trajectory.ok());
  EXPECT_LT(in_plane->off_surface_fraction, 0.05);
  EXPECT_LT(by_trajectory->off_surface_fraction,
            in_plane->off_surface_fraction + 0.02);
  EXPECT_LT(by_trajectory->far_from_truth_fraction,
            in_plane->far_from_truth_fraction + 0.03);
  EXPECT_LT(by_trajectory->mean_absolute_error,
            in_plane->mean_absolute_error + 0.1);
}

// map.yaml, the PLY and PCD headers name the frame; the state's node and
// submap global poses are in it (the "state overlay": its clouds placed at
// its poses need no offset).
TEST_F(OutputFrameTest, TheFilesNameTheFrameAndTheStateIsInIt) {
  const std::string yaml = testing::ReadFileOrEmpty(*out_ + "/map.yaml");
  EXPECT_THAT(yaml, HasSubstr("# frame: the map frame of trajectory.tum and "
                              "thermal_map.ply, z up, the floor at z = 0\n"));
  EXPECT_THAT(yaml, HasSubstr("the laser at z = 0.4 "));
  for (const char* name : {"/thermal_map.ply", "/thermal_map.pcd"}) {
    const std::string bytes = testing::ReadFileOrEmpty(*out_ + name);
    EXPECT_THAT(bytes.substr(0, 400), HasSubstr("the floor at z = 0")) << name;
  }

  const auto state = state::ReadStateFile(*out_ + "/state.pbstream");
  ASSERT_TRUE(state.ok()) << state.status();
  EXPECT_EQ(state->read_content_version, state::kStateContentVersion);
  ASSERT_EQ(state->trajectories.size(), 1u);
  EXPECT_EQ(state->trajectories[0].sensors().laser_height_above_floor(),
            kLaserHeight);
  ASSERT_GT(state->nodes.size(), 20u);
  for (const proto::NodeState& node : state->nodes) {
    ASSERT_EQ(node.global_pose().translation().z(), kLaserHeight);
    ASSERT_EQ(node.local_pose().translation().z(), 0.);
  }
  ASSERT_FALSE(state->submaps.empty());
  for (const proto::SubmapState& submap : state->submaps) {
    ASSERT_EQ(submap.global_pose().translation().z(), kLaserHeight);
  }
}

}  // namespace
}  // namespace thermal_slam
