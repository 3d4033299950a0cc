#ifndef THERMAL_SLAM_MAPPING_RANGE_DATA_INSERTER_2D_H_
#define THERMAL_SLAM_MAPPING_RANGE_DATA_INSERTER_2D_H_

#include <cstdint>
#include <limits>
#include <vector>

#include "absl/status/status.h"
#include "mapping/probability_grid.h"
#include "proto/submaps_options.pb.h"
#include "sensor/range_data.h"

namespace thermal_slam {
namespace mapping {

// Inserts a scan into a probability grid: the cell of each return is a hit, the
// cells crossed by each beam before it (and by each miss) are misses. Every
// cell changes at most once per scan, hits taking precedence (Hess et al. 2016,
// Sec. III-B).
// OK if 0.5 < hit_probability < 1, 0 < miss_probability < 0.5 and the
// distances are finite and >= 0; otherwise an error naming the field and the
// value.
absl::Status ValidateRangeDataInserterOptions(
    const proto::RangeDataInserterOptions2D& options);

// Calls 'visitor' with every cell the segment from 'begin' to 'end' (grid
// frame) passes through, in order, the cell of 'begin' first; the cell of 'end'
// last if 'include_end', else not at all (Amanatides & Woo 1987).
template <typename Visitor>
void CastRay(const MapLimits& limits, const Eigen::Vector2f& begin,
             const Eigen::Vector2f& end, bool include_end, Visitor&& visitor);

// CastRay's walk, updating 'grid' with 'table' in every cell it visits (all
// inside the grid), and the known-cells box once per ray: the walk is
// monotone along both axes, so the box of its first and last cells holds
// every cell it visits (ApplyLookupTable grows the box only with the cells it
// updates, but a cell it skips was updated earlier in this scan, so is in the
// box already: the box comes out the same).
void ApplyAlongRay(const Eigen::Vector2f& begin, const Eigen::Vector2f& end,
                   bool include_end, const std::vector<uint16_t>& table,
                   ProbabilityGrid* grid);

// Whether consecutive returns 'a' and 'b' (x, y) of a scan taken at 'origin'
// lie on one straight surface although they are far apart: they came from
// neighbouring beams ('beam_angle_step', rad; 0: unknown, false), and the
// returns before and after them lie on the line through them, within
// 'tolerance' (m) across it, beyond 'a' and 'b' along it. A wall seen at a
// grazing angle passes the test; the edge of a near object in front of a far
// wall does not.
bool ContinuesOneLine(const Eigen::Vector3f& before, const Eigen::Vector2f& a,
                      const Eigen::Vector2f& b, const Eigen::Vector3f& after,
                      const Eigen::Vector2f& origin, float beam_angle_step,
                      float tolerance);

class ProbabilityGridRangeDataInserter2D {
 public:
  explicit ProbabilityGridRangeDataInserter2D(
      const proto::RangeDataInserterOptions2D& options);

  // Dies on invalid options (see ValidateRangeDataInserterOptions).
  // 'range_data' in the grid's frame (x, y used), its returns in scan order
  // when options.max_surface_gap() > 0 (see RangeDataInserterOptions2D). Grows
  // 'grid' as needed; non-finite points are skipped.
  void Insert(const sensor::RangeData& range_data, ProbabilityGrid* grid) const;
  // The same, unless the grid would have to grow to more than
  // 'max_side_in_cells' cells in x or y: then 'grid' is left unchanged and
  // false is returned (true otherwise, also for range data skipped for a
  // non-finite origin).
  bool Insert(const sensor::RangeData& range_data, int max_side_in_cells,
              ProbabilityGrid* grid) const;

 private:
  proto::RangeDataInserterOptions2D options_;
  std::vector<uint16_t> hit_table_;
  std::vector<uint16_t> miss_table_;
};

template <typename Visitor>
void CastRay(const MapLimits& limits, const Eigen::Vector2f& begin,
             const Eigen::Vector2f& end, const bool include_end,
             Visitor&& visitor) {
  const Eigen::Array2i begin_cell = limits.GetCellIndex(begin);
  const Eigen::Array2i end_cell = limits.GetCellIndex(end);
  // Continuous cell coordinates: cell (i, j) spans [i, i + 1) x [j, j + 1).
  const double inverse_resolution = 1. / limits.resolution();
  const Eigen::Vector2d from =
      (begin.cast<double>() - limits.min()) * inverse_resolution;
  const Eigen::Vector2d delta =
      (end - begin).cast<double>() * inverse_resolution;
  const Eigen::Array2i step(delta.x() > 0. ? 1 : -1, delta.y() > 0. ? 1 : -1);
  // Ray parameter t in [0, 1] at the next cell border in x and y, and its
  // increment per cell.
  Eigen::Array2d t_max;
  Eigen::Array2d t_delta;
  for (int i = 0; i < 2; ++i) {
    if (delta[i] == 0.) {
      t_max[i] = std::numeric_limits<double>::infinity();
      t_delta[i] = std::numeric_limits<double>::infinity();
      continue;
    }
    const double border = step[i] > 0 ? begin_cell[i] + 1. : begin_cell[i];
    t_max[i] = (border - from[i]) / delta[i];
    t_delta[i] = step[i] / delta[i];
  }
  // Exactly |dx| + |dy| unit steps lead to the end cell; an axis whose index
  // already matches is never stepped, which keeps rounding at corners from
  // leaving the path.
  Eigen::Array2i cell = begin_cell;
  const int num_steps = (end_cell - begin_cell).abs().sum();
  for (int n = 0; n < num_steps; ++n) {
    visitor(cell);
    const bool step_x = cell.y() == end_cell.y() ||
                        (cell.x() != end_cell.x() && t_max.x() < t_max.y());
    if (step_x) {
      cell.x() += step.x();
      t_max.x() += t_delta.x();
    } else {
      cell.y() += step.y();
      t_max.y() += t_delta.y();
    }
  }
  if (include_end) visitor(cell);
}

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_RANGE_DATA_INSERTER_2D_H_
