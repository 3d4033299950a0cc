#include "thermal_slam/app/evaluate_thermal_command.h"

#include <iostream>
#include <memory>

#include "absl/strings/str_format.h"
#include "common/lua_configuration.h"
#include "gflags/gflags.h"
#include "io/tum_trajectory.h"
#include "sensor/simulation/scenario.h"
#include "sensor/simulation/scene.h"
#include "thermal_slam/evaluation/trajectory_metrics.h"
#include "thermal_slam/thermal/thermal_map_evaluation.h"

DEFINE_string(thermal_map, "",
              "evaluate_thermal: the thermal map (PLY with x, y, z, "
              "temperature), e.g. OUT/thermal_map.ply.");
DEFINE_string(wall_truth, "",
              "evaluate_thermal: the true wall temperatures (simulate's "
              "wall_truth.ply).");
DEFINE_double(thermal_max_distance, 0.10,
              "evaluate_thermal: a truth sample is covered by a map point "
              "within this distance (m); a map point farther than this from "
              "every truth sample / real surface counts as off.");
// Shared with `evaluate` and `simulate`.
DECLARE_string(trajectory);
DECLARE_string(ground_truth);
DECLARE_double(max_interpolation_gap_s);
DECLARE_string(scenario);
DECLARE_string(configuration_directory);

namespace thermal_slam {
namespace app {

int RunEvaluateThermalCommand(const std::vector<std::string>& arguments) {
  if (!arguments.empty()) {
    std::cerr << "evaluate_thermal takes no positional arguments (got '"
              << arguments[0] << "')\n";
    return 1;
  }
  if (FLAGS_thermal_map.empty() || FLAGS_wall_truth.empty()) {
    std::cerr << "--thermal_map and --wall_truth are required\n";
    return 1;
  }
  if (FLAGS_trajectory.empty() != FLAGS_ground_truth.empty()) {
    std::cerr << "--trajectory and --ground_truth go together (they align a "
                 "SLAM map to the truth frame)\n";
    return 1;
  }
  const auto map = thermal::ReadTemperaturePly(FLAGS_thermal_map);
  if (!map.ok()) {
    std::cerr << map.status().message() << "\n";
    return 1;
  }
  const auto truth = thermal::ReadTemperaturePly(FLAGS_wall_truth);
  if (!truth.ok()) {
    std::cerr << truth.status().message() << "\n";
    return 1;
  }
  // A map built with SLAM poses lives in the SLAM frame: align it with the
  // trajectory's ATE alignment.
  common::Rigid3d truth_from_map = common::Rigid3d::Identity();
  if (!FLAGS_trajectory.empty()) {
    const auto estimate = io::ReadTumTrajectory(FLAGS_trajectory);
    const auto ground_truth = io::ReadTumTrajectory(FLAGS_ground_truth);
    if (!estimate.ok() || !ground_truth.ok()) {
      std::cerr << (!estimate.ok() ? estimate.status() : ground_truth.status())
                       .message()
                << "\n";
      return 1;
    }
    const auto ate = evaluation::ComputeAbsoluteTrajectoryError(
        *estimate, *ground_truth, FLAGS_max_interpolation_gap_s);
    if (!ate.ok()) {
      std::cerr << ate.status().message() << "\n";
      return 1;
    }
    truth_from_map = common::Rigid3d::FromRigid2(ate->alignment);
    std::cout << absl::StrFormat("trajectory ATE: rmse %.3f m, mean %.3f m\n",
                                 ate->translation.rmse, ate->translation.mean);
  }
  std::unique_ptr<sensor::simulation::Scene> scene;
  std::function<double(const Eigen::Vector3d&)> surface_distance;
  if (!FLAGS_scenario.empty()) {
    const auto options = sensor::simulation::LoadScenario(
        common::MakeConfigurationFileResolver(FLAGS_configuration_directory),
        FLAGS_scenario);
    if (!options.ok()) {
      std::cerr << options.status().message() << "\n";
      return 1;
    }
    scene = std::make_unique<sensor::simulation::Scene>(options->site());
    surface_distance = [&scene](const Eigen::Vector3d& p) {
      return scene->DistanceToNearestSurface(p);
    };
  }
  const auto result =
      thermal::EvaluateThermalMap(*map, *truth, truth_from_map,
                                  FLAGS_thermal_max_distance, surface_distance);
  if (!result.ok()) {
    std::cerr << result.status().message() << "\n";
    return 1;
  }
  std::cout << absl::StrFormat(
      "thermal map: %d points; wall truth: %d samples\n"
      "coverage: %.2f %% (%d truth samples with a map point within %.2f m)\n"
      "temperature error over covered samples: mean %.3f degC, median %.3f "
      "degC, rmse %.3f degC\n"
      "map points farther than %.2f m from every truth sample: %d (%.2f %%)\n",
      result->num_map_points, result->num_truth_samples,
      100. * result->coverage, result->num_covered, FLAGS_thermal_max_distance,
      result->mean_absolute_error, result->median_absolute_error, result->rmse,
      FLAGS_thermal_max_distance, result->num_far_from_truth,
      100. * result->far_from_truth_fraction);
  if (result->num_off_surface >= 0) {
    std::cout << absl::StrFormat(
        "map points farther than %.2f m from any real surface: %d (%.2f %%)\n",
        FLAGS_thermal_max_distance, result->num_off_surface,
        100. * result->off_surface_fraction);
  }
  return 0;
}

}  // namespace app
}  // namespace thermal_slam
