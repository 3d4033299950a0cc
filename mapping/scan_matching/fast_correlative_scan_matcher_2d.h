#ifndef THERMAL_SLAM_MAPPING_SCAN_MATCHING_FAST_CORRELATIVE_SCAN_MATCHER_2D_H_
#define THERMAL_SLAM_MAPPING_SCAN_MATCHING_FAST_CORRELATIVE_SCAN_MATCHER_2D_H_

#include <cstdint>
#include <vector>

#include "Eigen/Core"
#include "absl/status/status.h"
#include "common/rigid_transform.h"
#include "mapping/map_limits.h"
#include "mapping/probability_grid.h"
#include "mapping/probability_values.h"
#include "mapping/scan_matching/correlative_scan_matcher_2d.h"
#include "proto/scan_matching_options.pb.h"
#include "sensor/range_data.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {

// OK if the windows are non-negative and 1 <= branch_and_bound_depth <= 16;
// otherwise an error naming the field.
absl::Status ValidateFastCorrelativeScanMatcherOptions(
    const proto::FastCorrelativeScanMatcherOptions2D& options);

// One level of the multi-resolution pyramid: cell (x, y) holds the maximum
// probability over the width x width cells of the grid starting at (x, y), so
// that a candidate's score on it bounds the score of every finer candidate it
// covers (Hess et al. 2016, Sec. V-C, eq. (14)-(15)).
class PrecomputationGrid2D {
 public:
  // Level 0 (width 1): the grid's probabilities, quantized. Every level built
  // from it stores at least 'x_padding' columns left of the grid (value 0):
  // levels up to width x_padding + 1 then share one row stride, so a scan's
  // flat cell indices (FlatIndex) serve all of them.
  PrecomputationGrid2D(const ProbabilityGrid& grid, const CellLimits& limits,
                       int x_padding = 0);
  // The next level (width 2 * finer's): [p, p + 2w) = [p, p + w) u [p + w, p +
  // 2w) in each axis, so two lookups per cell and axis.
  explicit PrecomputationGrid2D(const PrecomputationGrid2D& finer,
                                bool /*double_width*/);

  int width() const { return width_; }
  // Distance between rows of the stored cells.
  int stride() const { return wide_limits_.num_x_cells; }
  // The index of 'cell' relative to stored cell (0, 0) minus the stored
  // origin's, for SumOfFlatIndices: x + stride() * y.
  int FlatIndex(const Eigen::Array2i& cell) const {
    return cell.x() + cell.y() * stride();
  }

  // The bound at 'cell' (in the probability grid's cell indices), quantized:
  // 0..255 for probabilities kMinProbability..kMaxProbability; 0 outside.
  int GetValue(const Eigen::Array2i& cell) const {
    const Eigen::Array2i offset_cell = cell - offset_;
    if (static_cast<unsigned>(offset_cell.x()) >=
            static_cast<unsigned>(wide_limits_.num_x_cells) ||
        static_cast<unsigned>(offset_cell.y()) >=
            static_cast<unsigned>(wide_limits_.num_y_cells)) {
      return 0;
    }
    return cells_[offset_cell.x() + offset_cell.y() * wide_limits_.num_x_cells];
  }
  // The sum of the values at 'scan' + 'offset'. When the scan's cells lie in
  // [min_cell, max_cell], a scan placed wholly inside the stored cells is
  // summed without per-cell bounds checks (the inner loop of the search).
  int Sum(const DiscreteScan2D& scan, const Eigen::Array2i& min_cell,
          const Eigen::Array2i& max_cell, const Eigen::Array2i& offset) const {
    const Eigen::Array2i low = min_cell + offset - offset_;
    const Eigen::Array2i high = max_cell + offset - offset_;
    int sum = 0;
    if (low.x() >= 0 && low.y() >= 0 && high.x() < wide_limits_.num_x_cells &&
        high.y() < wide_limits_.num_y_cells) {
      const int stride = wide_limits_.num_x_cells;
      const int base =
          (offset.x() - offset_.x()) + (offset.y() - offset_.y()) * stride;
      const uint8_t* const cells = cells_.data();
      for (const Eigen::Array2i& cell : scan) {
        sum += cells[base + cell.x() + cell.y() * stride];
      }
      return sum;
    }
    for (const Eigen::Array2i& cell : scan) sum += GetValue(cell + offset);
    return sum;
  }
  // Sum(scan, min_cell, max_cell, offset) with the scan's FlatIndex values
  // (computed for a level with the same stride()) precomputed: the inner loop
  // is one load and add per point.
  int SumOfFlatIndices(const DiscreteScan2D& scan,
                       const std::vector<int>& flat_indices,
                       const Eigen::Array2i& min_cell,
                       const Eigen::Array2i& max_cell,
                       const Eigen::Array2i& offset) const {
    const Eigen::Array2i low = min_cell + offset - offset_;
    const Eigen::Array2i high = max_cell + offset - offset_;
    if (low.x() >= 0 && low.y() >= 0 && high.x() < wide_limits_.num_x_cells &&
        high.y() < wide_limits_.num_y_cells) {
      const uint8_t* const cells =
          cells_.data() + (offset.x() - offset_.x()) +
          (offset.y() - offset_.y()) * wide_limits_.num_x_cells;
      const int* const flat = flat_indices.data();
      const size_t size = flat_indices.size();
      // Independent partial sums: the adds do not wait on each other.
      int sum0 = 0;
      int sum1 = 0;
      int sum2 = 0;
      int sum3 = 0;
      size_t i = 0;
      for (; i + 4 <= size; i += 4) {
        sum0 += cells[flat[i]];
        sum1 += cells[flat[i + 1]];
        sum2 += cells[flat[i + 2]];
        sum3 += cells[flat[i + 3]];
      }
      for (; i < size; ++i) sum0 += cells[flat[i]];
      return (sum0 + sum1) + (sum2 + sum3);
    }
    int sum = 0;
    for (const Eigen::Array2i& cell : scan) sum += GetValue(cell + offset);
    return sum;
  }
  // The probability a (mean) quantized value stands for.
  static float ToScore(float value) {
    return kMinProbability +
           (kMaxProbability - kMinProbability) * value / 255.f;
  }

 private:
  int width_;
  // The probability grid's size.
  CellLimits grid_limits_;
  int x_padding_;
  // Origin of the stored cells in the probability grid's indices:
  // (-max(width - 1, x_padding), -width + 1), so candidates partly outside the
  // grid are bounded too.
  Eigen::Array2i offset_;
  CellLimits wide_limits_;
  std::vector<uint8_t> cells_;
};

// Branch-and-bound correlative scan matcher against one (finished) submap's
// grid (Hess et al. 2016, Sec. V): finds the pose with the best score in the
// search window, exactly as an exhaustive search would, by descending a tree of
// candidate sets bounded with precomputed max-filtered grids.
class FastCorrelativeScanMatcher2D {
 public:
  FastCorrelativeScanMatcher2D(
      const ProbabilityGrid& grid,
      const proto::FastCorrelativeScanMatcherOptions2D& options);

  FastCorrelativeScanMatcher2D(const FastCorrelativeScanMatcher2D&) = delete;
  FastCorrelativeScanMatcher2D& operator=(const FastCorrelativeScanMatcher2D&) =
      delete;

  // Searches the options' window around 'initial_pose_estimate' (which maps
  // 'point_cloud' into the grid's frame). True, with 'score' and
  // 'pose_estimate', if the best score exceeds 'min_score'.
  bool Match(const common::Rigid2d& initial_pose_estimate,
             const sensor::PointCloud& point_cloud, float min_score,
             float* score, common::Rigid2d* pose_estimate) const;

  // Searches the whole grid and every rotation (global localization).
  bool MatchFullSubmap(const sensor::PointCloud& point_cloud, float min_score,
                       float* score, common::Rigid2d* pose_estimate) const;

  const MapLimits& limits() const { return limits_; }

 private:
  // The discretized scans with the bounding box of each one's cells.
  struct DiscreteScans {
    std::vector<DiscreteScan2D> scans;
    // PrecomputationGrid2D::FlatIndex of each scan's cells (every level has
    // the same stride).
    std::vector<std::vector<int>> flat_indices;
    std::vector<Eigen::Array2i> min_cells;
    std::vector<Eigen::Array2i> max_cells;
  };

  bool MatchWithSearchParameters(SearchParameters search_parameters,
                                 const common::Rigid2d& initial_pose_estimate,
                                 const sensor::PointCloud& point_cloud,
                                 float min_score, float* score,
                                 common::Rigid2d* pose_estimate) const;
  std::vector<Candidate2D> ComputeLowestResolutionCandidates(
      const DiscreteScans& discrete_scans,
      const SearchParameters& search_parameters) const;
  void ScoreCandidates(const PrecomputationGrid2D& precomputation_grid,
                       const DiscreteScans& discrete_scans,
                       std::vector<Candidate2D>* candidates) const;
  Candidate2D BranchAndBound(const DiscreteScans& discrete_scans,
                             const SearchParameters& search_parameters,
                             const std::vector<Candidate2D>& candidates,
                             int candidate_depth, float min_score) const;

  const proto::FastCorrelativeScanMatcherOptions2D options_;
  MapLimits limits_;
  // Level i has width 2^i; level 0 is the grid itself (quantized).
  std::vector<PrecomputationGrid2D> precomputation_grids_;
};

}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_SCAN_MATCHING_FAST_CORRELATIVE_SCAN_MATCHER_2D_H_
