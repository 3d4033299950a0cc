#include "mapping/scan_matching/real_time_correlative_scan_matcher_2d.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "common/math.h"
#include "common/options_checks.h"
#include "glog/logging.h"
#include "mapping/probability_values.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {
namespace {

// Relative margin between a rotation's score bound and the best score before
// the rotation is skipped (covers the different rounding of the two).
constexpr double kBoundMargin = 1e-4;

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
  return common::CheckFinite(
      "real_time_correlative_scan_matcher.",
      {{"linear_search_window", options.linear_search_window()},
       {"angular_search_window", options.angular_search_window()},
       {"sensed_heading_angular_search_window",
        options.sensed_heading_angular_search_window()},
       {"translation_delta_cost_weight",
        options.translation_delta_cost_weight()},
       {"rotation_delta_cost_weight", options.rotation_delta_cost_weight()}},
      /*positive=*/false);
}

RealTimeCorrelativeScanMatcher2D::RealTimeCorrelativeScanMatcher2D(
    const proto::RealTimeCorrelativeScanMatcherOptions2D& options)
    : options_(options) {
  const absl::Status status =
      ValidateRealTimeCorrelativeScanMatcherOptions(options);
  CHECK(status.ok()) << status;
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

std::vector<float> RealTimeCorrelativeScanMatcher2D::RotationScoreBounds(
    const ProbabilityGrid& grid,
    const std::vector<DiscreteScan2D>& discrete_scans,
    const SearchParameters& search_parameters) const {
  const std::vector<uint16_t>& cells = grid.correspondence_cost_cells();
  const std::vector<float>& probability_table = ValueToProbabilityTable();
  const CellLimits& limits = grid.limits().cell_limits();
  const int num_x = limits.num_x_cells;
  const int num_y = limits.num_y_cells;
  Eigen::Array2i min_cell =
      Eigen::Array2i::Constant(std::numeric_limits<int>::max());
  Eigen::Array2i max_cell =
      Eigen::Array2i::Constant(std::numeric_limits<int>::min());
  for (const DiscreteScan2D& scan : discrete_scans) {
    for (const Eigen::Array2i& cell : scan) {
      min_cell = min_cell.min(cell);
      max_cell = max_cell.max(cell);
    }
  }
  std::vector<float> bounds(search_parameters.num_scans, 0.f);
  if ((min_cell > max_cell).any()) return bounds;
  // The offsets of all rotations (ShrinkToFit is not used here, so they are
  // the same, but take the union to be safe).
  LinearBounds window = search_parameters.linear_bounds.front();
  for (const LinearBounds& linear : search_parameters.linear_bounds) {
    window.min_x = std::min(window.min_x, linear.min_x);
    window.max_x = std::max(window.max_x, linear.max_x);
    window.min_y = std::min(window.min_y, linear.min_y);
    window.max_y = std::max(window.max_y, linear.max_y);
  }
  // Per cell c touched by some rotated scan: the largest value any offset of
  // the window reads at c + offset, computed on first use (-1 = not yet).
  // The scans touch a few thousand cells of a box of up to millions: the
  // entries used are reset afterwards instead of clearing the whole box
  // every call (3 % of local SLAM's time on site_floor).
  const int box_x = max_cell.x() - min_cell.x() + 1;
  const int box_y = max_cell.y() - min_cell.y() + 1;
  thread_local std::vector<float> window_max;
  thread_local std::vector<size_t> used_entries;
  const size_t box_size = static_cast<size_t>(box_x) * box_y;
  if (window_max.size() < box_size) window_max.resize(box_size, -1.f);
  const auto value_at = [&](const int x, const int y) {
    if (static_cast<unsigned>(x) >= static_cast<unsigned>(num_x) ||
        static_cast<unsigned>(y) >= static_cast<unsigned>(num_y)) {
      return kMinProbability;
    }
    return probability_table[cells[x + y * num_x]];
  };
  for (int scan_index = 0; scan_index < search_parameters.num_scans;
       ++scan_index) {
    const DiscreteScan2D& scan = discrete_scans[scan_index];
    if (scan.empty()) continue;
    // Float sums are monotone in each term, so adding the per-point maxima
    // in the scan's order bounds every candidate's sum of this rotation.
    float sum = 0.f;
    for (const Eigen::Array2i& cell : scan) {
      const size_t index = static_cast<size_t>(cell.x() - min_cell.x()) +
                           static_cast<size_t>(cell.y() - min_cell.y()) * box_x;
      float& maximum = window_max[index];
      if (maximum < 0.f) {
        used_entries.push_back(index);
        if (cell.x() + window.min_x >= 0 && cell.y() + window.min_y >= 0 &&
            cell.x() + window.max_x < num_x &&
            cell.y() + window.max_y < num_y) {
          // The whole window inside the grid: no bounds checks.
          const uint16_t* row = cells.data() + (cell.x() + window.min_x) +
                                (cell.y() + window.min_y) * num_x;
          for (int dy = window.min_y; dy <= window.max_y; ++dy, row += num_x) {
            for (int dx = 0; dx <= window.max_x - window.min_x; ++dx) {
              maximum = std::max(maximum, probability_table[row[dx]]);
            }
          }
        } else {
          for (int dy = window.min_y; dy <= window.max_y; ++dy) {
            for (int dx = window.min_x; dx <= window.max_x; ++dx) {
              maximum =
                  std::max(maximum, value_at(cell.x() + dx, cell.y() + dy));
            }
          }
        }
      }
      sum += maximum;
    }
    // The translation penalty is >= 0: leaving it out keeps a bound.
    const double orientation =
        (scan_index - search_parameters.num_angular_perturbations) *
        search_parameters.angular_perturbation_step_size;
    bounds[scan_index] =
        static_cast<float>(sum / scan.size() *
                           std::exp(-options_.rotation_delta_cost_weight() *
                                    common::Pow2(orientation)));
  }
  for (const size_t index : used_entries) window_max[index] = -1.f;
  used_entries.clear();
  return bounds;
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
  // Exhaustive search with rotations pruned by an upper bound (Olson 2009's
  // branch-and-bound idea on one level): a rotation whose bound is below the
  // best score found cannot hold the maximum, so the result is the one of
  // scoring every candidate, ties included (first in generation order).
  const std::vector<float> bounds =
      RotationScoreBounds(grid, discrete_scans, search_parameters);
  std::vector<int> order(search_parameters.num_scans);
  for (int i = 0; i < search_parameters.num_scans; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return bounds[a] > bounds[b]; });
  std::optional<Candidate2D> best;
  std::vector<Candidate2D> candidates;
  for (const int scan_index : order) {
    // The bound and the scores round differently: a margin keeps the pruning
    // safe.
    if (best.has_value() &&
        static_cast<double>(bounds[scan_index]) * (1. + kBoundMargin) <
            best->score) {
      break;
    }
    const LinearBounds& linear = search_parameters.linear_bounds[scan_index];
    candidates.clear();
    for (int x = linear.min_x; x <= linear.max_x; ++x) {
      for (int y = linear.min_y; y <= linear.max_y; ++y) {
        candidates.emplace_back(scan_index, x, y, search_parameters);
      }
    }
    ScoreCandidates(grid, discrete_scans, search_parameters, &candidates);
    for (const Candidate2D& candidate : candidates) {
      // Ties go to the first candidate in generation order (scan, x, y), as
      // std::max_element over all candidates would pick.
      if (!best.has_value() || candidate.score > best->score ||
          (candidate.score == best->score &&
           candidate.scan_index < best->scan_index)) {
        best = candidate;
      }
    }
  }
  if (!best.has_value()) {
    *pose_estimate = initial_pose_estimate;
    return 0.;
  }
  *pose_estimate = common::Rigid2d(
      initial_pose_estimate.translation() + Eigen::Vector2d(best->x, best->y),
      initial_pose_estimate.rotation().angle() + best->orientation);
  return best->score;
}

}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam
