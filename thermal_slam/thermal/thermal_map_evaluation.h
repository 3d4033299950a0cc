#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_MAP_EVALUATION_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_MAP_EVALUATION_H_

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/rigid_transform.h"

namespace thermal_slam {
namespace thermal {

struct TemperatureSample {
  Eigen::Vector3d position;
  double temperature;  // degC
};

struct ThermalMapEvaluation {
  int num_map_points = 0;
  int num_truth_samples = 0;
  // Truth samples with a map point within max_distance, and their fraction.
  int num_covered = 0;
  double coverage = 0.;
  // |T_map - T_true| of each covered truth sample and its nearest map point.
  double mean_absolute_error = 0.;
  double median_absolute_error = 0.;
  double rmse = 0.;
  // Map points farther than max_distance from every truth sample.
  int num_far_from_truth = 0;
  double far_from_truth_fraction = 0.;
  // Map points farther than max_distance from any real surface (when a
  // surface distance function is given; else -1).
  int num_off_surface = -1;
  double off_surface_fraction = -1.;
  // With ThermalEvaluationDiagnostics::truth_seen: the truth samples the camera
  // saw, those of them covered and their fraction (-1 without).
  int num_seen = -1;
  int num_seen_covered = -1;
  double seen_coverage = -1.;
  // Counts per cause label (with the diagnostics' classifiers): off-surface map
  // points, and truth samples the camera saw that the map does not cover.
  std::map<std::string, int> off_surface_causes;
  std::map<std::string, int> uncovered_seen_causes;
};

// Optional finer measurements of EvaluateThermalMap.
struct ThermalEvaluationDiagnostics {
  // Per truth sample: whether the camera saw it (the denominator of
  // seen_coverage); empty: unknown.
  std::vector<bool> truth_seen;
  // Label of why a seen truth sample (its index) is not covered.
  std::function<std::string(size_t)> uncovered_cause;
  // Label of what an off-surface map point (truth frame) lies next to.
  std::function<std::string(const Eigen::Vector3d&)> off_surface_cause;
};

// Compares a thermal map with the true wall temperatures. 'truth_from_map'
// places the map in the truth frame (identity for a map built with true
// poses). 'surface_distance' (optional) gives the distance of a truth-frame
// point to the nearest real surface (walls, columns, obstacles, glass, floor,
// ceiling). InvalidArgument on empty inputs or a truth_seen of the wrong size.
absl::StatusOr<ThermalMapEvaluation> EvaluateThermalMap(
    const std::vector<TemperatureSample>& map,
    const std::vector<TemperatureSample>& truth,
    const common::Rigid3d& truth_from_map, double max_distance,
    const std::function<double(const Eigen::Vector3d&)>& surface_distance,
    const ThermalEvaluationDiagnostics& diagnostics = {});

// The x, y, z and temperature columns of a PLY file (thermal_map.ply,
// wall_truth.ply); errors name the file and the missing column.
absl::StatusOr<std::vector<TemperatureSample>> ReadTemperaturePly(
    const std::string& path);

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_MAP_EVALUATION_H_
