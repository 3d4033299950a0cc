// Continuing a saved map on a short simulated site_floor: the site mapped at
// 24 h after the pour, then the same site at 48 h loaded and continued
// (`run --load_state`), and localised only (`--localize_only`). Checks the
// structure of the new states and the second trajectory's error in the first
// map's frame (the first run's alignment to the ground truth applied to the
// second trajectory); localise-only keeps the old submaps bit for bit and
// adds none. The full-length check is
// tests/benchmarks/state_continuation_benchmark.sh.

#include <cmath>
#include <filesystem>
#include <map>

#include "common/rigid_transform.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/tum_trajectory.h"
#include "tests/testing/run_program.h"
#include "thermal_slam/evaluation/trajectory_metrics.h"
#include "thermal_slam/state/state_file.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;

constexpr double kMaxInterpolationGapS = 0.1;

std::vector<io::TimedPose> ReadTum(const std::string& path) {
  auto poses = io::ReadTumTrajectory(path);
  EXPECT_TRUE(poses.ok()) << poses.status();
  return poses.ok() ? *poses : std::vector<io::TimedPose>();
}

// RMSE of the positions of 'estimate' moved by 'alignment' against the ground
// truth interpolated at their stamps.
double RmseInFrame(const std::vector<io::TimedPose>& estimate,
                   const std::vector<io::TimedPose>& truth,
                   const common::Rigid2d& alignment) {
  double sum = 0.;
  int n = 0;
  for (const io::TimedPose& pose : estimate) {
    const auto after = std::lower_bound(
        truth.begin(), truth.end(), pose.time,
        [](const io::TimedPose& p, common::Time t) { return p.time < t; });
    if (after == truth.end() || after == truth.begin()) continue;
    const auto before = std::prev(after);
    const double f = common::ToSeconds(pose.time - before->time) /
                     common::ToSeconds(after->time - before->time);
    const Eigen::Vector2d expected =
        common::Interpolate(before->pose, after->pose, f)
            .translation()
            .head<2>();
    const Eigen::Vector2d actual =
        alignment * pose.pose.translation().head<2>();
    sum += (actual - expected).squaredNorm();
    ++n;
  }
  EXPECT_GT(n, 0);
  return n > 0 ? std::sqrt(sum / n) : 1e9;
}

TEST(StateContinuationTest, SecondSessionContinuesAndLocalisesInTheFirstMap) {
  const std::string first_data = testing::MakeTemporaryDirectory("cont_sim24");
  const std::string second_data = testing::MakeTemporaryDirectory("cont_sim48");
  const std::string first = testing::MakeTemporaryDirectory("cont_run24");
  const std::string second = testing::MakeTemporaryDirectory("cont_run48");
  const std::string localised = testing::MakeTemporaryDirectory("cont_loc48");
  for (const auto& [dir, hours] :
       {std::pair{first_data, 24}, std::pair{second_data, 48}}) {
    const auto result = testing::RunThermalSlam(
        // The same seed (robot path and sensor noise) at two ages of the
        // concrete: only the temperatures differ.
        "simulate --scenario=site_floor --seed=5 --duration_s=20 "
        "--hours_since_pour=" +
        std::to_string(hours) + " --output_dir=" + dir);
    ASSERT_EQ(result.exit_code, 0) << result.output;
  }
  const std::string run =
      "run --configuration_basename=sim_robot.lua --progress=false ";
  auto result = testing::RunThermalSlam(
      run + "--input=" + first_data + "/site_floor.bag --output_dir=" + first);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  result = testing::RunThermalSlam(
      run + "--hours_since_pour=48 --load_state=" + first +
      "/state.pbstream --input=" + second_data +
      "/site_floor.bag --output_dir=" + second);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("the new trajectory is 1"));
  result =
      testing::RunThermalSlam(run + "--localize_only --load_state=" + first +
                              "/state.pbstream --input=" + second_data +
                              "/site_floor.bag --output_dir=" + localised);
  ASSERT_EQ(result.exit_code, 0) << result.output;

  const auto first_state = state::ReadStateFile(first + "/state.pbstream");
  const auto second_state = state::ReadStateFile(second + "/state.pbstream");
  const auto localised_state =
      state::ReadStateFile(localised + "/state.pbstream");
  ASSERT_TRUE(first_state.ok() && second_state.ok() && localised_state.ok());

  // The new state holds both trajectories; the old one frozen, its records
  // unchanged.
  ASSERT_EQ(second_state->trajectories.size(), 2u);
  EXPECT_TRUE(second_state->trajectories[0].frozen());
  EXPECT_FALSE(second_state->trajectories[1].frozen());
  EXPECT_EQ(second_state->session.hours_since_pour(), 48.);
  EXPECT_EQ(second_state->session.site_name(), "site_floor");
  for (size_t i = 0; i < first_state->nodes.size(); ++i) {
    EXPECT_EQ(first_state->nodes[i].SerializeAsString(),
              second_state->nodes[i].SerializeAsString())
        << i;
  }
  int new_submaps = 0;
  for (const auto& submap : second_state->submaps) {
    new_submaps += submap.id().trajectory_id() == 1;
  }
  EXPECT_GT(new_submaps, 0);
  // Loop closures tie the new trajectory to the old map.
  int between = 0;
  for (const auto& constraint : second_state->constraints) {
    between += constraint.node_id().trajectory_id() == 1 &&
               constraint.submap_id().trajectory_id() == 0;
  }
  EXPECT_GT(between, 0);
  EXPECT_GT(second_state->thermal_clouds.size(),
            first_state->thermal_clouds.size());
  // Its thermal map is this session's.
  EXPECT_GT(second_state->thermal_map.temperature_size(), 1000);

  // Localisation only: the old map's submaps, unchanged and no new ones; the
  // old trajectory frozen with its nodes unchanged; the new trajectory's
  // nodes tied to the old submaps only, by loop closures.
  EXPECT_THAT(result.output, HasSubstr("(localisation only)"));
  ASSERT_EQ(localised_state->trajectories.size(), 2u);
  EXPECT_TRUE(localised_state->trajectories[0].frozen());
  ASSERT_EQ(localised_state->submaps.size(), first_state->submaps.size());
  for (size_t i = 0; i < first_state->submaps.size(); ++i) {
    EXPECT_EQ(first_state->submaps[i].SerializeAsString(),
              localised_state->submaps[i].SerializeAsString())
        << i;
  }
  int localised_nodes = 0;
  for (size_t i = 0; i < localised_state->nodes.size(); ++i) {
    if (i < first_state->nodes.size()) {
      EXPECT_EQ(first_state->nodes[i].SerializeAsString(),
                localised_state->nodes[i].SerializeAsString())
          << i;
    } else {
      EXPECT_EQ(localised_state->nodes[i].id().trajectory_id(), 1);
      ++localised_nodes;
    }
  }
  EXPECT_GT(localised_nodes, 20);
  int localisation_closures = 0;
  for (const auto& constraint : localised_state->constraints) {
    EXPECT_EQ(constraint.submap_id().trajectory_id(), 0);
    localisation_closures += constraint.node_id().trajectory_id() == 1;
  }
  EXPECT_GT(localisation_closures, 0);
  // trajectory.tum is the localised (newest) trajectory: the second session.
  const auto localised_poses = ReadTum(localised + "/trajectory.tum");
  ASSERT_GT(localised_poses.size(), 2u);
  EXPECT_EQ(testing::ReadFileOrEmpty(localised + "/trajectory.tum"),
            testing::ReadFileOrEmpty(localised + "/trajectory_1.tum"));

  // Accuracy of the second trajectory in the first map's frame.
  const auto first_truth = ReadTum(first_data + "/ground_truth.tum");
  const auto second_truth = ReadTum(second_data + "/ground_truth.tum");
  const auto first_ate = evaluation::ComputeAbsoluteTrajectoryError(
      ReadTum(first + "/trajectory.tum"), first_truth, kMaxInterpolationGapS);
  ASSERT_TRUE(first_ate.ok()) << first_ate.status();
  const double continued = RmseInFrame(ReadTum(second + "/trajectory.tum"),
                                       second_truth, first_ate->alignment);
  const double localised_rmse =
      RmseInFrame(ReadTum(localised + "/trajectory.tum"), second_truth,
                  first_ate->alignment);
  std::cout << "first run ATE " << first_ate->translation.rmse
            << " m; second trajectory in the first map's frame: continued "
            << continued << " m, localise-only " << localised_rmse << " m\n";
  // Regression bounds for the 20 s excerpt (the 0.05 m target is for the
  // full site, see the benchmark script). Measured with the local SLAM of
  // 2026-12-12, which drifts on the tilted site_floor: 0.039 m continued,
  // 0.039 m localise-only (the first run's own ATE 0.032 m); the bounds leave
  // room for that drift, not for a second trajectory placed off the map.
  EXPECT_LT(continued, 0.15);
  EXPECT_LT(localised_rmse, 0.15);
}

}  // namespace
}  // namespace thermal_slam
