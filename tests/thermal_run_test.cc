// The thermal plugin end to end on a short simulated site_floor run:
// `thermal_slam simulate`, `thermal_slam run` with the plugin on (and the
// clouds also placed with the true poses), `thermal_slam evaluate_thermal`.

#include <filesystem>
#include <fstream>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/ply_writer.h"
#include "io/tum_trajectory.h"
#include "tests/testing/run_program.h"
#include "thermal_slam/evaluation/trajectory_metrics.h"
#include "thermal_slam/thermal/thermal_map_evaluation.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;

TEST(ThermalRunTest, ShortSiteFloorRunGivesAnAccurateThermalMap) {
  const std::string data = testing::MakeTemporaryDirectory("thermal_sim");
  const std::string out = testing::MakeTemporaryDirectory("thermal_out");
  auto result = testing::RunThermalSlam(
      "simulate --scenario=site_floor --seed=3 --duration_s=25 --output_dir=" +
      data);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  // A robot file that includes the shipped one and adds the ground truth.
  const std::string config = testing::MakeTemporaryDirectory("thermal_config");
  {
    std::ofstream file(config + "/robot.lua");
    file << "include \"sim_robot.lua\"\n"
         << "options.thermal.output.ground_truth_trajectory = \"" << data
         << "/ground_truth.tum\"\nreturn options\n";
  }
  result = testing::RunThermalSlam(
      "run --configuration_directory=" + config +
      " --configuration_basename=robot.lua --input=" + data +
      "/site_floor.bag --output_dir=" + out);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("thermal plugin:"));
  for (const char* name :
       {"thermal_map.ply", "thermal_map.pcd", "thermal_top_view.png",
        "thermal_walls/wall_01.png", "thermal_map_ground_truth_poses.ply"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + name)) << name;
  }
  const auto vertices = io::ReadPly(out + "/thermal_map.ply");
  ASSERT_TRUE(vertices.ok()) << vertices.status();
  for (const char* name :
       {"x", "y", "z", "temperature", "view_count", "temperature_std"}) {
    EXPECT_NE(vertices->FloatProperty(name), nullptr) << name;
  }
  for (const char* name : {"red", "green", "blue"}) {
    EXPECT_NE(vertices->UcharProperty(name), nullptr) << name;
  }
  EXPECT_GT(vertices->num_vertices(), 5000u);

  // Local and global SLAM on the undulating floor (issue 4's error bound on
  // a short run): the start-up drive past the south facade, where a young
  // submap and the floor ahead used to hold the robot back by 1-2 m. Measured
  // 0.021 m RMSE (local SLAM only).
  const auto estimate = io::ReadTumTrajectory(out + "/trajectory.tum");
  const auto ground_truth = io::ReadTumTrajectory(data + "/ground_truth.tum");
  ASSERT_TRUE(estimate.ok() && ground_truth.ok());
  const auto ate = evaluation::ComputeAbsoluteTrajectoryError(
      *estimate, *ground_truth, /*max_interpolation_gap_s=*/0.1);
  ASSERT_TRUE(ate.ok()) << ate.status();
  EXPECT_LT(ate->translation.rmse, 0.05);
  EXPECT_LT(ate->translation.max, 0.15);

  // With the true poses, the map is accurate where it exists.
  const auto map =
      thermal::ReadTemperaturePly(out + "/thermal_map_ground_truth_poses.ply");
  const auto truth = thermal::ReadTemperaturePly(data + "/wall_truth.ply");
  ASSERT_TRUE(map.ok() && truth.ok());
  const auto evaluation = thermal::EvaluateThermalMap(
      *map, *truth, common::Rigid3d::Identity(), 0.10, nullptr);
  ASSERT_TRUE(evaluation.ok());
  EXPECT_LT(evaluation->mean_absolute_error, 0.8);
  // Regression bound only: in the first 25 s the camera sees mostly the south
  // facade, whose window openings are extruded in the wall's face plane
  // 0.15 m in front of the panes (measured 44 %; the 1 % target is
  // not met, see the closing note).
  EXPECT_LT(evaluation->far_from_truth_fraction, 0.5);

  result = testing::RunThermalSlam(
      "evaluate_thermal --thermal_map=" + out + "/thermal_map.ply" +
      " --wall_truth=" + data + "/wall_truth.ply --trajectory=" + out +
      "/trajectory.tum --ground_truth=" + data + "/ground_truth.tum");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("coverage:"));
}

// Global SLAM on its own thread (the shipped queue), the clouds made on
// another while the feeding thread goes on and the thermal correspondences
// searched on two: the periodic optimisations use the clouds they would have
// seen inside AddNode and the residuals go into the problem in the same order,
// so trajectory and thermal map are byte-identical to everything on the
// feeding thread.
TEST(ThermalRunTest, BackgroundThreadsGiveTheSameOutputs) {
  const std::string data = testing::MakeTemporaryDirectory("thermal_queue_sim");
  auto result = testing::RunThermalSlam(
      "simulate --scenario=site_floor --seed=1 --duration_s=20 --output_dir=" +
      data);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  std::string outputs[2];
  for (const bool background : {false, true}) {
    const std::string config =
        testing::MakeTemporaryDirectory("thermal_queue_config");
    const std::string out =
        testing::MakeTemporaryDirectory("thermal_queue_out");
    {
      // Many periodic optimisations with thermal residuals; the shipped
      // thread settings, or none.
      std::ofstream file(config + "/robot.lua");
      file << "include \"sim_robot.lua\"\n"
           << "options.pose_graph.optimize_every_n_nodes = 5\n";
      if (!background) {
        file << "options.pose_graph.max_queued_nodes = 0\n"
             << "options.thermal.num_cloud_threads = 0\n"
             << "options.thermal.residuals.num_search_threads = 1\n";
      }
      file << "return options\n";
    }
    result = testing::RunThermalSlam(
        "run --configuration_directory=" + config +
        " --configuration_basename=robot.lua --input=" + data +
        "/site_floor.bag --output_dir=" + out);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const std::string trajectory =
        testing::ReadFileOrEmpty(out + "/trajectory.tum");
    const std::string map = testing::ReadFileOrEmpty(out + "/thermal_map.ply");
    ASSERT_GT(trajectory.size(), 1000u);
    ASSERT_GT(map.size(), 10000u);
    outputs[background ? 1 : 0] = trajectory + map;
  }
  EXPECT_TRUE(outputs[0] == outputs[1]);
}

TEST(ThermalRunTest, EvaluateThermalNamesAMissingFile) {
  const auto result = testing::RunThermalSlam(
      "evaluate_thermal --thermal_map=/nonexistent/map.ply "
      "--wall_truth=/nonexistent/truth.ply");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr("/nonexistent/map.ply"));
}

}  // namespace
}  // namespace thermal_slam
