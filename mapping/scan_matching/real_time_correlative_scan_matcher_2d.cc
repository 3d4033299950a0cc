#include "mapping/scan_matching/real_time_correlative_scan_matcher_2d.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "common/math.h"
#include "glog/logging.h"
#include "mapping/probability_values.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {
namespace {

// 1 - ValueToCorrespondenceCost(v) for every stored value v (marker bit
// included), computed once.
const std::vector<float>& ValueToProbabilityTable() {
  static const std::vector<float>* const table = [] {
    const std::vector<float>& cost_table = ValueToCorrespondenceCostTable();
    auto* probabilities = new std::vector<float>(cost_table.size());
    for (size_t i = 0; i < cost_table.size(); ++i) {
      (*probabilities)[i] = 1.f - cost_table[i];
    }
    return probabilities;
  }();
  return *table;
}

}  // namespace

absl::Status ValidateRealTimeCorrelativeScanMatcherOptions(
    const proto::RealTimeCorrelativeScanMatcherOptions2D& options) {
  const std::pair<const char*, double> fields[] = {
      {"linear_search_window", options.linear_search_window()},
      {"angular_search_window", options.angular_search_window()},
      {"translation_delta_cost_weight",
       options.translation_delta_cost_weight()},
      {"rotation_delta_cost_weight", options.rotation_delta_cost_weight()}};
  for (const auto& [name, value] : fields) {
    if (!(value >= 0.) || !std::isfinite(value)) {
      return absl::InvalidArgumentError(
          absl::StrCat("real_time_correlative_scan_matcher.", name,
                       ": expected a finite number >= 0, got ", value));
    }
  }
  return absl::OkStatus();
}

RealTimeCorrelativeScanMatcher2D::RealTimeCorrelativeScanMatcher2D(
    const proto::RealTimeCorrelativeScanMatcherOptions2D& options)
    : options_(options) {
  const absl::Status status =
      ValidateRealTimeCorrelativeScanMatcherOptions(options);
  CHECK(status.ok()) << status;
}

std::vector<Candidate2D>
RealTimeCorrelativeScanMatcher2D::GenerateExhaustiveSearchCandidates(
    const SearchParameters& search_parameters) const {
  int num_candidates = 0;
  for (const LinearBounds& bounds : search_parameters.linear_bounds) {
    num_candidates += std::max(0, bounds.max_x - bounds.min_x + 1) *
                      std::max(0, bounds.max_y - bounds.min_y + 1);
  }
  std::vector<Candidate2D> candidates;
  candidates.reserve(num_candidates);
  for (int scan_index = 0; scan_index < search_parameters.num_scans;
       ++scan_index) {
    const LinearBounds& bounds = search_parameters.linear_bounds[scan_index];
    for (int x = bounds.min_x; x <= bounds.max_x; ++x) {
      for (int y = bounds.min_y; y <= bounds.max_y; ++y) {
        candidates.emplace_back(scan_index, x, y, search_parameters);
      }
    }
  }
  return candidates;
}

void RealTimeCorrelativeScanMatcher2D::ScoreCandidates(
    const ProbabilityGrid& grid,
    const std::vector<DiscreteScan2D>& discrete_scans,
    const SearchParameters& /*search_parameters*/,
    std::vector<Candidate2D>* candidates) const {
  const std::vector<uint16_t>& cells = grid.correspondence_cost_cells();
  const std::vector<float>& probability_table = ValueToProbabilityTable();
  const CellLimits& limits = grid.limits().cell_limits();
  const int num_x = limits.num_x_cells;
  // Candidates come in runs sharing one rotated scan (as generated). Each run
  // is scored point by point: for one point, the run's offsets read a small
  // block of cells around it (cache-resident) instead of sweeping the whole
  // scan over the grid once per candidate. Every candidate still adds its
  // points' values in the scan's order, so the sums are bit-identical to the
  // candidate-by-candidate loop.
  std::vector<float> sums;
  std::vector<int> flat_offsets;
  for (size_t begin = 0; begin < candidates->size();) {
    const int scan_index = (*candidates)[begin].scan_index;
    size_t end = begin + 1;
    while (end < candidates->size() &&
           (*candidates)[end].scan_index == scan_index) {
      ++end;
    }
    const DiscreteScan2D& scan = discrete_scans[scan_index];
    const size_t run_size = end - begin;
    sums.assign(run_size, 0.f);
    if (!scan.empty()) {
      Eigen::Array2i min_offset =
          Eigen::Array2i::Constant(std::numeric_limits<int>::max());
      Eigen::Array2i max_offset =
          Eigen::Array2i::Constant(std::numeric_limits<int>::min());
      flat_offsets.resize(run_size);
      for (size_t i = 0; i < run_size; ++i) {
        const Candidate2D& candidate = (*candidates)[begin + i];
        const Eigen::Array2i offset(candidate.x_index_offset,
                                    candidate.y_index_offset);
        min_offset = min_offset.min(offset);
        max_offset = max_offset.max(offset);
        flat_offsets[i] = offset.x() + offset.y() * num_x;
      }
      Eigen::Array2i min_cell = scan.front();
      Eigen::Array2i max_cell = scan.front();
      for (const Eigen::Array2i& cell : scan) {
        min_cell = min_cell.min(cell);
        max_cell = max_cell.max(cell);
      }
      const Eigen::Array2i low = min_cell + min_offset;
      const Eigen::Array2i high = max_cell + max_offset;
      float* const run_sums = sums.data();
      if (low.x() >= 0 && low.y() >= 0 && high.x() < num_x &&
          high.y() < limits.num_y_cells) {
        // Every candidate of the run keeps the whole scan inside the grid.
        const uint16_t* const values = cells.data();
        const int* const offsets = flat_offsets.data();
        for (const Eigen::Array2i& point_cell : scan) {
          const uint16_t* const point_values =
              values + point_cell.x() + point_cell.y() * num_x;
          for (size_t i = 0; i < run_size; ++i) {
            run_sums[i] += probability_table[point_values[offsets[i]]];
          }
        }
      } else {
        for (const Eigen::Array2i& point_cell : scan) {
          for (size_t i = 0; i < run_size; ++i) {
            const Candidate2D& candidate = (*candidates)[begin + i];
            const int x = point_cell.x() + candidate.x_index_offset;
            const int y = point_cell.y() + candidate.y_index_offset;
            if (static_cast<unsigned>(x) >= static_cast<unsigned>(num_x) ||
                static_cast<unsigned>(y) >=
                    static_cast<unsigned>(limits.num_y_cells)) {
              run_sums[i] += kMinProbability;
              continue;
            }
            run_sums[i] += probability_table[cells[x + y * num_x]];
          }
        }
      }
    }
    for (size_t i = 0; i < run_size; ++i) {
      Candidate2D& candidate = (*candidates)[begin + i];
      if (scan.empty()) {
        candidate.score = 0.f;
        continue;
      }
      const double penalty =
          options_.translation_delta_cost_weight() *
              (common::Pow2(candidate.x) + common::Pow2(candidate.y)) +
          options_.rotation_delta_cost_weight() *
              common::Pow2(candidate.orientation);
      candidate.score =
          static_cast<float>(sums[i] / scan.size() * std::exp(-penalty));
    }
    begin = end;
  }
}

double RealTimeCorrelativeScanMatcher2D::Match(
    const common::Rigid2d& initial_pose_estimate,
    const sensor::PointCloud& point_cloud, const ProbabilityGrid& grid,
    common::Rigid2d* pose_estimate) const {
  CHECK(pose_estimate != nullptr);
  const Eigen::Matrix2f initial_rotation =
      initial_pose_estimate.rotation().cast<float>().toRotationMatrix();
  sensor::PointCloud rotated_point_cloud;
  rotated_point_cloud.reserve(point_cloud.size());
  for (const Eigen::Vector3f& point : point_cloud) {
    const Eigen::Vector2f xy = initial_rotation * point.head<2>();
    rotated_point_cloud.emplace_back(xy.x(), xy.y(), 0.f);
  }
  SearchParameters search_parameters(
      options_.linear_search_window(), options_.angular_search_window(),
      rotated_point_cloud, grid.limits().resolution());
  const std::vector<DiscreteScan2D> discrete_scans =
      GenerateDiscreteRotatedScans(
          grid.limits(), rotated_point_cloud, search_parameters,
          Eigen::Translation2f(
              initial_pose_estimate.translation().cast<float>()));
  std::vector<Candidate2D> candidates =
      GenerateExhaustiveSearchCandidates(search_parameters);
  ScoreCandidates(grid, discrete_scans, search_parameters, &candidates);
  if (candidates.empty()) {
    *pose_estimate = initial_pose_estimate;
    return 0.;
  }
  const Candidate2D& best =
      *std::max_element(candidates.begin(), candidates.end());
  *pose_estimate = common::Rigid2d(
      initial_pose_estimate.translation() + Eigen::Vector2d(best.x, best.y),
      initial_pose_estimate.rotation().angle() + best.orientation);
  return best.score;
}

}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam
