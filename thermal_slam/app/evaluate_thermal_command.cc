#include "thermal_slam/app/evaluate_thermal_command.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>

#include "absl/strings/str_format.h"
#include "common/lua_configuration.h"
#include "gflags/gflags.h"
#include "io/tum_trajectory.h"
#include "sensor/simulation/scenario.h"
#include "sensor/simulation/scene.h"
#include "sensor/simulation/simulator.h"
#include "thermal_slam/evaluation/trajectory_metrics.h"
#include "thermal_slam/thermal/camera_projector.h"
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
namespace {

namespace sim = sensor::simulation;

// Camera frames between two visibility checks: at 8.7 Hz and <= 0.6 m/s the
// camera moves <= 0.14 m in 2 frames, far less than any view's footprint.
constexpr int kVisibilityFrameStep = 2;
// A ray to a truth sample is blocked if it meets a surface this much (m)
// before the sample (the sample itself lies on a face).
constexpr double kVisibilityTolerance = 0.03;

// Per truth sample: whether the simulated thermal camera saw it in any frame
// (inside the image, in front of the camera, no surface in between; glass is
// opaque to long-wave infrared), and the shortest viewing range.
struct Visibility {
  std::vector<bool> seen;
  std::vector<float> min_range;
};

Visibility ComputeVisibility(
    const std::vector<thermal::TemperatureSample>& truth,
    const std::vector<io::TimedPose>& world_from_laser, const sim::Scene& scene,
    const thermal::CameraProjector& camera,
    const common::Rigid3d& laser_from_camera, const double camera_rate_hz) {
  Visibility visibility;
  visibility.seen.assign(truth.size(), false);
  visibility.min_range.assign(truth.size(),
                              std::numeric_limits<float>::infinity());
  const common::Duration frame_interval =
      common::FromSeconds(kVisibilityFrameStep / camera_rate_hz);
  common::Time next = common::Time::min();
  for (const io::TimedPose& pose : world_from_laser) {
    if (next != common::Time::min() && pose.time < next) continue;
    next = pose.time + frame_interval;
    const common::Rigid3d world_from_camera = pose.pose * laser_from_camera;
    const common::Rigid3d camera_from_world = world_from_camera.inverse();
    const Eigen::Vector3d origin = world_from_camera.translation();
    for (size_t i = 0; i < truth.size(); ++i) {
      const Eigen::Vector3d p = camera_from_world * truth[i].position;
      if (p.z() <= 0.) continue;
      const double range = p.norm();
      if (visibility.seen[i] && range >= visibility.min_range[i]) continue;
      if (!camera.Project(p, /*border=*/0.).has_value()) continue;
      const Eigen::Vector3d direction = (truth[i].position - origin) / range;
      if (scene
              .CastRay(origin, direction, range - kVisibilityTolerance,
                       /*through_glass=*/false)
              .has_value()) {
        continue;
      }
      visibility.seen[i] = true;
      visibility.min_range[i] =
          std::min(visibility.min_range[i], static_cast<float>(range));
    }
  }
  return visibility;
}

// What a point lies next to: the nearest box of the scene (distance of the
// point to the box's solid) by owner, and whether the point is beside, above
// or below it.
std::string NearestBoxLabel(const sim::Scene& scene,
                            const proto::SimSiteOptions& site,
                            const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  const sim::Box* nearest = nullptr;
  for (const sim::Box& box : scene.boxes()) {
    const Eigen::Vector2d local = box.ToLocal(p.head<2>());
    const double dx = std::max(0., std::abs(local.x()) - box.half_x);
    const double dy = std::max(0., std::abs(local.y()) - box.half_y);
    const double dz = std::max({0., box.z_min - p.z(), p.z() - box.z_max});
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (d < best) {
      best = d;
      nearest = &box;
    }
  }
  if (nearest == nullptr || best > 0.5) return "nothing within 0.5 m";
  std::string owner;
  switch (nearest->owner) {
    case sim::Owner::kWall:
      owner = "wall";
      break;
    case sim::Owner::kColumn:
      owner = "column";
      break;
    case sim::Owner::kWindowPane:
      owner = "window pane";
      break;
    case sim::Owner::kObstacle:
      owner = nearest->owner_index >= 0 &&
                      nearest->owner_index < site.obstacles_size()
                  ? site.obstacles(nearest->owner_index).name()
                  : "obstacle";
      // "handrail_12_4.5" -> "handrail"
      owner = owner.substr(0, owner.find('_'));
      break;
    default:
      owner = "other";
  }
  const char* where = p.z() > nearest->z_max   ? "above"
                      : p.z() < nearest->z_min ? "below"
                                               : "beside";
  return absl::StrFormat("%s, %s it", owner, where);
}

}  // namespace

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
  if (!FLAGS_trajectory.empty() && FLAGS_ground_truth.empty()) {
    std::cerr << "--trajectory needs --ground_truth (they align a SLAM map to "
                 "the truth frame)\n";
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
  std::unique_ptr<sim::Scene> scene;
  std::function<double(const Eigen::Vector3d&)> surface_distance;
  thermal::ThermalEvaluationDiagnostics diagnostics;
  proto::SimulationOptions scenario;
  Visibility visibility;
  if (!FLAGS_scenario.empty()) {
    const auto options = sim::LoadScenario(
        common::MakeConfigurationFileResolver(FLAGS_configuration_directory),
        FLAGS_scenario);
    if (!options.ok()) {
      std::cerr << options.status().message() << "\n";
      return 1;
    }
    scenario = *options;
    scene = std::make_unique<sim::Scene>(scenario.site());
    surface_distance = [&scene](const Eigen::Vector3d& p) {
      return scene->DistanceToNearestSurface(p);
    };
    diagnostics.off_surface_cause = [&scene,
                                     &scenario](const Eigen::Vector3d& p) {
      return NearestBoxLabel(*scene, scenario.site(), p);
    };
  }
  // What the camera saw: the true laser trajectory, the scenario's camera.
  if (scene != nullptr && !FLAGS_ground_truth.empty()) {
    const auto ground_truth = io::ReadTumTrajectory(FLAGS_ground_truth);
    if (!ground_truth.ok()) {
      std::cerr << ground_truth.status().message() << "\n";
      return 1;
    }
    const auto simulator = sim::Simulator::Create(scenario, /*seed=*/0);
    if (!simulator.ok()) {
      std::cerr << simulator.status().message() << "\n";
      return 1;
    }
    const auto camera = thermal::CameraProjector::Create(
        (*simulator)->camera().Calibration(common::Time()));
    if (!camera.ok()) {
      std::cerr << camera.status().message() << "\n";
      return 1;
    }
    visibility = ComputeVisibility(*truth, *ground_truth, *scene, *camera,
                                   (*simulator)->camera().laser_from_camera(),
                                   scenario.thermal_camera().rate_hz());
    diagnostics.truth_seen = visibility.seen;
    const double floor_z = scene->floor().nominal_height();
    diagnostics.uncovered_cause = [&](const size_t i) -> std::string {
      const double z = (*truth)[i].position.z() - floor_z;
      const double range = visibility.min_range[i];
      const char* band = z < 0.3   ? "z < 0.3 m"
                         : z > 2.7 ? "z > 2.7 m"
                                   : "z 0.3-2.7 m";
      const char* distance = range > 10.  ? "nearest view > 10 m"
                             : range > 5. ? "nearest view 5-10 m"
                                          : "nearest view < 5 m";
      return absl::StrFormat("%s, %s", band, distance);
    };
  }
  const auto result = thermal::EvaluateThermalMap(
      *map, *truth, truth_from_map, FLAGS_thermal_max_distance,
      surface_distance, diagnostics);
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
    for (const auto& [cause, count] : result->off_surface_causes) {
      std::cout << absl::StrFormat("  off surface, next to %s: %d (%.2f %%)\n",
                                   cause, count, 100. * count / map->size());
    }
  }
  if (result->num_seen >= 0) {
    std::cout << absl::StrFormat(
        "coverage of what the camera saw: %.2f %% (%d of %d truth samples "
        "seen in some frame)\n",
        100. * result->seen_coverage, result->num_seen_covered,
        result->num_seen);
    for (const auto& [cause, count] : result->uncovered_seen_causes) {
      std::cout << absl::StrFormat(
          "  seen but not covered, %s: %d (%.2f %% of seen)\n", cause, count,
          100. * count / std::max(1, result->num_seen));
    }
  }
  return 0;
}

}  // namespace app
}  // namespace thermal_slam
