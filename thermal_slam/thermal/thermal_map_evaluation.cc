#include "thermal_slam/thermal/thermal_map_evaluation.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "common/kd_tree.h"
#include "io/ply_writer.h"

namespace thermal_slam {
namespace thermal {
namespace {

using SampleAdaptor = common::PointsAdaptor<Eigen::Vector3d, double>;
using SampleTree = common::KdTree<SampleAdaptor, double, 3>;

// Index and squared distance of the nearest point of 'tree'.
std::pair<uint32_t, double> Nearest(const SampleTree& tree,
                                    const Eigen::Vector3d& query) {
  uint32_t index = 0;
  double distance_squared = 0.;
  tree.knnSearch(query.data(), 1, &index, &distance_squared);
  return {index, distance_squared};
}

}  // namespace

absl::StatusOr<ThermalMapEvaluation> EvaluateThermalMap(
    const std::vector<TemperatureSample>& map,
    const std::vector<TemperatureSample>& truth,
    const common::Rigid3d& truth_from_map, const double max_distance,
    const std::function<double(const Eigen::Vector3d&)>& surface_distance,
    const ThermalEvaluationDiagnostics& diagnostics) {
  if (!diagnostics.truth_seen.empty() &&
      diagnostics.truth_seen.size() != truth.size()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "truth_seen has ", diagnostics.truth_seen.size(),
        " entries but the wall truth has ", truth.size(), " samples"));
  }
  if (map.empty())
    return absl::InvalidArgumentError("the thermal map is empty");
  if (truth.empty()) {
    return absl::InvalidArgumentError("the wall truth has no samples");
  }
  std::vector<Eigen::Vector3d> map_points, truth_points;
  for (const TemperatureSample& s : map) {
    map_points.push_back(truth_from_map * s.position);
  }
  for (const TemperatureSample& s : truth) truth_points.push_back(s.position);
  SampleAdaptor map_adaptor{&map_points};
  SampleAdaptor truth_adaptor{&truth_points};
  const SampleTree map_tree(3, map_adaptor,
                            nanoflann::KDTreeSingleIndexAdaptorParams(10));
  const SampleTree truth_tree(3, truth_adaptor,
                              nanoflann::KDTreeSingleIndexAdaptorParams(10));
  const double max_squared = max_distance * max_distance;

  ThermalMapEvaluation result;
  result.num_map_points = static_cast<int>(map.size());
  result.num_truth_samples = static_cast<int>(truth.size());
  std::vector<double> errors;
  const bool with_seen = !diagnostics.truth_seen.empty();
  if (with_seen) {
    result.num_seen = 0;
    result.num_seen_covered = 0;
  }
  for (size_t i = 0; i < truth.size(); ++i) {
    const auto [index, distance_squared] = Nearest(map_tree, truth_points[i]);
    const bool covered = distance_squared <= max_squared;
    if (with_seen && diagnostics.truth_seen[i]) {
      ++result.num_seen;
      if (covered) {
        ++result.num_seen_covered;
      } else if (diagnostics.uncovered_cause) {
        ++result.uncovered_seen_causes[diagnostics.uncovered_cause(i)];
      }
    }
    if (!covered) continue;
    errors.push_back(std::abs(map[index].temperature - truth[i].temperature));
  }
  if (with_seen && result.num_seen > 0) {
    result.seen_coverage =
        static_cast<double>(result.num_seen_covered) / result.num_seen;
  }
  result.num_covered = static_cast<int>(errors.size());
  result.coverage = static_cast<double>(errors.size()) / truth.size();
  if (!errors.empty()) {
    double sum = 0., sum_squared = 0.;
    for (const double e : errors) {
      sum += e;
      sum_squared += e * e;
    }
    result.mean_absolute_error = sum / errors.size();
    result.rmse = std::sqrt(sum_squared / errors.size());
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2,
                     errors.end());
    result.median_absolute_error = errors[errors.size() / 2];
  }
  result.num_far_from_truth = 0;
  if (surface_distance) result.num_off_surface = 0;
  for (const Eigen::Vector3d& p : map_points) {
    if (Nearest(truth_tree, p).second > max_squared)
      ++result.num_far_from_truth;
    if (surface_distance && surface_distance(p) > max_distance) {
      ++result.num_off_surface;
      if (diagnostics.off_surface_cause) {
        ++result.off_surface_causes[diagnostics.off_surface_cause(p)];
      }
    }
  }
  result.far_from_truth_fraction =
      static_cast<double>(result.num_far_from_truth) / map.size();
  if (surface_distance) {
    result.off_surface_fraction =
        static_cast<double>(result.num_off_surface) / map.size();
  }
  return result;
}

absl::StatusOr<std::vector<TemperatureSample>> ReadTemperaturePly(
    const std::string& path) {
  absl::StatusOr<io::PlyVertices> vertices = io::ReadPly(path);
  if (!vertices.ok()) return vertices.status();
  const std::vector<float>* columns[4];
  const char* names[4] = {"x", "y", "z", "temperature"};
  for (int k = 0; k < 4; ++k) {
    columns[k] = vertices->FloatProperty(names[k]);
    if (columns[k] == nullptr) {
      return absl::InvalidArgumentError(
          absl::StrCat(path, ": no float vertex property '", names[k],
                       "' (expected x, y, z and temperature)"));
    }
  }
  std::vector<TemperatureSample> samples;
  samples.reserve(vertices->num_vertices());
  for (size_t i = 0; i < vertices->num_vertices(); ++i) {
    const TemperatureSample sample{
        Eigen::Vector3d((*columns[0])[i], (*columns[1])[i], (*columns[2])[i]),
        (*columns[3])[i]};
    if (!sample.position.allFinite() || !std::isfinite(sample.temperature)) {
      return absl::InvalidArgumentError(absl::StrCat(
          path, ": vertex ", i, " has a non-finite position or temperature"));
    }
    samples.push_back(sample);
  }
  return samples;
}

}  // namespace thermal
}  // namespace thermal_slam
