#include "mapping/scan_matching/fast_correlative_scan_matcher_2d.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "absl/strings/str_cat.h"
#include "common/math.h"
#include "glog/logging.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {
namespace {

// Deeper pyramids would have cells wider than any sensible submap.
constexpr int kMaxBranchAndBoundDepth = 16;
constexpr int kMaxQuantizedValue = 255;

// The probability of a grid cell quantized to 0..255 over [kMinProbability,
// kMaxProbability] (unknown cells: 0).
uint8_t QuantizedProbability(const float probability) {
  const float normalized =
      (probability - kMinProbability) / (kMaxProbability - kMinProbability);
  return static_cast<uint8_t>(common::Clamp(
      static_cast<int>(std::lround(normalized * kMaxQuantizedValue)), 0,
      kMaxQuantizedValue));
}

}  // namespace

absl::Status ValidateFastCorrelativeScanMatcherOptions(
    const proto::FastCorrelativeScanMatcherOptions2D& options) {
  if (!(options.linear_search_window() >= 0.) ||
      !std::isfinite(options.linear_search_window())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "fast_correlative_scan_matcher.linear_search_window: expected a "
        "finite number >= 0, got ",
        options.linear_search_window()));
  }
  if (!(options.angular_search_window() >= 0.) ||
      !std::isfinite(options.angular_search_window())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "fast_correlative_scan_matcher.angular_search_window: expected a "
        "finite number >= 0, got ",
        options.angular_search_window()));
  }
  if (options.branch_and_bound_depth() < 1 ||
      options.branch_and_bound_depth() > kMaxBranchAndBoundDepth) {
    return absl::InvalidArgumentError(absl::StrCat(
        "fast_correlative_scan_matcher.branch_and_bound_depth: expected 1 to ",
        kMaxBranchAndBoundDepth, ", got ", options.branch_and_bound_depth()));
  }
  return absl::OkStatus();
}

PrecomputationGrid2D::PrecomputationGrid2D(const ProbabilityGrid& grid,
                                           const CellLimits& limits,
                                           const int x_padding)
    : width_(1),
      grid_limits_(limits),
      x_padding_(x_padding),
      offset_(-x_padding, 0),
      wide_limits_{limits.num_x_cells + x_padding, limits.num_y_cells} {
  CHECK_GE(x_padding, 0);
  const std::vector<uint16_t>& values = grid.correspondence_cost_cells();
  CHECK_EQ(values.size(),
           static_cast<size_t>(limits.num_x_cells) * limits.num_y_cells);
  cells_.assign(
      static_cast<size_t>(wide_limits_.num_x_cells) * wide_limits_.num_y_cells,
      0);
  for (int y = 0; y < limits.num_y_cells; ++y) {
    for (int x = 0; x < limits.num_x_cells; ++x) {
      cells_[x + x_padding + y * wide_limits_.num_x_cells] =
          QuantizedProbability(1.f - ValueToCorrespondenceCost(
                                         values[x + y * limits.num_x_cells]));
    }
  }
}

PrecomputationGrid2D::PrecomputationGrid2D(const PrecomputationGrid2D& finer,
                                           bool /*double_width*/)
    : width_(2 * finer.width_),
      grid_limits_(finer.grid_limits_),
      x_padding_(finer.x_padding_),
      offset_(-std::max(width_ - 1, x_padding_), -width_ + 1),
      wide_limits_{grid_limits_.num_x_cells - offset_.x(),
                   grid_limits_.num_y_cells - offset_.y()} {
  // Stored cell s stands for grid cell p = s + offset_ and bounds [p, p +
  // width)^2 = the max of the finer level at p and p + finer width, per axis.
  const int half = finer.width_;
  const int num_x = wide_limits_.num_x_cells;
  const int num_y = wide_limits_.num_y_cells;
  // First along x, for the finer level's rows.
  const int finer_num_y = finer.wide_limits_.num_y_cells;
  std::vector<uint8_t> rows(static_cast<size_t>(num_x) * finer_num_y);
  for (int y = 0; y < finer_num_y; ++y) {
    const int grid_y = y + finer.offset_.y();
    for (int x = 0; x < num_x; ++x) {
      const int grid_x = x + offset_.x();
      rows[x + y * num_x] = static_cast<uint8_t>(
          std::max(finer.GetValue({grid_x, grid_y}),
                   finer.GetValue({grid_x + half, grid_y})));
    }
  }
  // Then along y.
  cells_.resize(static_cast<size_t>(num_x) * num_y);
  const auto row_value = [&](int x, int grid_y) -> uint8_t {
    const int y = grid_y - finer.offset_.y();
    if (y < 0 || y >= finer_num_y) return 0;
    return rows[x + y * num_x];
  };
  for (int y = 0; y < num_y; ++y) {
    const int grid_y = y + offset_.y();
    for (int x = 0; x < num_x; ++x) {
      cells_[x + y * num_x] =
          std::max(row_value(x, grid_y), row_value(x, grid_y + half));
    }
  }
}

FastCorrelativeScanMatcher2D::FastCorrelativeScanMatcher2D(
    const ProbabilityGrid& grid,
    const proto::FastCorrelativeScanMatcherOptions2D& options)
    : options_(options), limits_(grid.limits()) {
  const absl::Status status =
      ValidateFastCorrelativeScanMatcherOptions(options);
  CHECK(status.ok()) << status;
  precomputation_grids_.reserve(options.branch_and_bound_depth());
  // Padding for the widest level: all levels share one stride.
  precomputation_grids_.emplace_back(
      grid, limits_.cell_limits(),
      (1 << (options.branch_and_bound_depth() - 1)) - 1);
  for (int i = 1; i < options.branch_and_bound_depth(); ++i) {
    precomputation_grids_.emplace_back(precomputation_grids_.back(),
                                       /*double_width=*/true);
    CHECK_EQ(precomputation_grids_.back().stride(),
             precomputation_grids_.front().stride());
  }
}

bool FastCorrelativeScanMatcher2D::Match(
    const common::Rigid2d& initial_pose_estimate,
    const sensor::PointCloud& point_cloud, const float min_score, float* score,
    common::Rigid2d* pose_estimate) const {
  // The angular step depends only on the points' ranges.
  const SearchParameters search_parameters(options_.linear_search_window(),
                                           options_.angular_search_window(),
                                           point_cloud, limits_.resolution());
  return MatchWithSearchParameters(search_parameters, initial_pose_estimate,
                                   point_cloud, min_score, score,
                                   pose_estimate);
}

bool FastCorrelativeScanMatcher2D::MatchFullSubmap(
    const sensor::PointCloud& point_cloud, const float min_score, float* score,
    common::Rigid2d* pose_estimate) const {
  // Centred on the grid, a window reaching past every border (ShrinkToFit
  // then drops the offsets that put the whole scan outside), all rotations.
  const CellLimits& cell_limits = limits_.cell_limits();
  const Eigen::Vector2d center =
      limits_.max() -
      0.5 * limits_.resolution() *
          Eigen::Vector2d(cell_limits.num_x_cells, cell_limits.num_y_cells);
  const double linear_window =
      limits_.resolution() *
      (std::max(cell_limits.num_x_cells, cell_limits.num_y_cells) + 1);
  const SearchParameters search_parameters(linear_window, common::kPi,
                                           point_cloud, limits_.resolution());
  return MatchWithSearchParameters(search_parameters,
                                   common::Rigid2d(center, 0.), point_cloud,
                                   min_score, score, pose_estimate);
}

bool FastCorrelativeScanMatcher2D::MatchWithSearchParameters(
    SearchParameters search_parameters,
    const common::Rigid2d& initial_pose_estimate,
    const sensor::PointCloud& point_cloud, const float min_score, float* score,
    common::Rigid2d* pose_estimate) const {
  CHECK(score != nullptr);
  CHECK(pose_estimate != nullptr);
  if (point_cloud.empty()) return false;
  const Eigen::Matrix2f rotation =
      initial_pose_estimate.rotation().cast<float>().toRotationMatrix();
  sensor::PointCloud rotated;
  rotated.reserve(point_cloud.size());
  for (const Eigen::Vector3f& point : point_cloud) {
    const Eigen::Vector2f xy = rotation * point.head<2>();
    rotated.emplace_back(xy.x(), xy.y(), 0.f);
  }
  DiscreteScans discrete_scans;
  discrete_scans.scans = GenerateDiscreteRotatedScans(
      limits_, rotated, search_parameters,
      Eigen::Translation2f(initial_pose_estimate.translation().cast<float>()));
  search_parameters.ShrinkToFit(discrete_scans.scans, limits_.cell_limits());
  for (const DiscreteScan2D& scan : discrete_scans.scans) {
    Eigen::Array2i min_cell = Eigen::Array2i::Zero();
    Eigen::Array2i max_cell = Eigen::Array2i::Zero();
    if (!scan.empty()) min_cell = max_cell = scan.front();
    for (const Eigen::Array2i& cell : scan) {
      min_cell = min_cell.min(cell);
      max_cell = max_cell.max(cell);
    }
    discrete_scans.min_cells.push_back(min_cell);
    discrete_scans.max_cells.push_back(max_cell);
    std::vector<int> flat_indices;
    flat_indices.reserve(scan.size());
    for (const Eigen::Array2i& cell : scan) {
      flat_indices.push_back(precomputation_grids_.front().FlatIndex(cell));
    }
    discrete_scans.flat_indices.push_back(std::move(flat_indices));
  }

  const std::vector<Candidate2D> lowest_resolution_candidates =
      ComputeLowestResolutionCandidates(discrete_scans, search_parameters);
  const Candidate2D best = BranchAndBound(
      discrete_scans, search_parameters, lowest_resolution_candidates,
      static_cast<int>(precomputation_grids_.size()) - 1, min_score);
  if (best.score <= min_score) return false;
  *score = best.score;
  *pose_estimate = common::Rigid2d(
      initial_pose_estimate.translation() + Eigen::Vector2d(best.x, best.y),
      initial_pose_estimate.rotation().angle() + best.orientation);
  return true;
}

std::vector<Candidate2D>
FastCorrelativeScanMatcher2D::ComputeLowestResolutionCandidates(
    const DiscreteScans& discrete_scans,
    const SearchParameters& search_parameters) const {
  const int step = 1 << (precomputation_grids_.size() - 1);
  std::vector<Candidate2D> candidates;
  for (int scan_index = 0; scan_index < search_parameters.num_scans;
       ++scan_index) {
    const LinearBounds& bounds = search_parameters.linear_bounds[scan_index];
    for (int x = bounds.min_x; x <= bounds.max_x; x += step) {
      for (int y = bounds.min_y; y <= bounds.max_y; y += step) {
        candidates.emplace_back(scan_index, x, y, search_parameters);
      }
    }
  }
  ScoreCandidates(precomputation_grids_.back(), discrete_scans, &candidates);
  return candidates;
}

void FastCorrelativeScanMatcher2D::ScoreCandidates(
    const PrecomputationGrid2D& precomputation_grid,
    const DiscreteScans& discrete_scans,
    std::vector<Candidate2D>* candidates) const {
  for (Candidate2D& candidate : *candidates) {
    const int index = candidate.scan_index;
    const DiscreteScan2D& scan = discrete_scans.scans[index];
    const int sum = precomputation_grid.SumOfFlatIndices(
        scan, discrete_scans.flat_indices[index],
        discrete_scans.min_cells[index], discrete_scans.max_cells[index],
        Eigen::Array2i(candidate.x_index_offset, candidate.y_index_offset));
    candidate.score = PrecomputationGrid2D::ToScore(
        static_cast<float>(sum) / static_cast<float>(scan.size()));
  }
  std::sort(candidates->begin(), candidates->end(),
            std::greater<Candidate2D>());
}

Candidate2D FastCorrelativeScanMatcher2D::BranchAndBound(
    const DiscreteScans& discrete_scans,
    const SearchParameters& search_parameters,
    const std::vector<Candidate2D>& candidates, const int candidate_depth,
    const float min_score) const {
  if (candidate_depth == 0) {
    // Leaves: scored on the grid itself, sorted best first.
    return candidates.empty() ? Candidate2D(0, 0, 0, search_parameters)
                              : candidates.front();
  }
  Candidate2D best(0, 0, 0, search_parameters);
  best.score = min_score;
  const int half_width = 1 << (candidate_depth - 1);
  std::vector<Candidate2D> children;
  for (const Candidate2D& candidate : candidates) {
    // Sorted: no later candidate (nor any of its children) can do better.
    if (candidate.score <= best.score) break;
    const LinearBounds& bounds =
        search_parameters.linear_bounds[candidate.scan_index];
    children.clear();
    for (const int dx : {0, half_width}) {
      const int x = candidate.x_index_offset + dx;
      if (x > bounds.max_x) break;
      for (const int dy : {0, half_width}) {
        const int y = candidate.y_index_offset + dy;
        if (y > bounds.max_y) break;
        children.emplace_back(candidate.scan_index, x, y, search_parameters);
      }
    }
    ScoreCandidates(precomputation_grids_[candidate_depth - 1], discrete_scans,
                    &children);
    const Candidate2D child_best =
        BranchAndBound(discrete_scans, search_parameters, children,
                       candidate_depth - 1, best.score);
    if (child_best.score > best.score) best = child_best;
  }
  return best;
}

}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam
