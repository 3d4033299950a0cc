#ifndef THERMAL_SLAM_MAPPING_PROBABILITY_GRID_H_
#define THERMAL_SLAM_MAPPING_PROBABILITY_GRID_H_

#include <cstdint>
#include <vector>

#include "Eigen/Core"
#include "absl/base/attributes.h"
#include "absl/status/statusor.h"
#include "glog/logging.h"
#include "mapping/map_limits.h"
#include "mapping/probability_values.h"
#include "proto/grid_2d.pb.h"

namespace thermal_slam {
namespace mapping {

// A 2D occupancy grid. Each cell holds a quantized correspondence cost (1 -
// occupancy probability, see probability_values.h); updates multiply the
// occupancy odds through precomputed lookup tables (Hess et al. 2016, eq. (2)).
class ProbabilityGrid {
 public:
  explicit ProbabilityGrid(const MapLimits& limits);

  const MapLimits& limits() const { return limits_; }

  // The occupancy probability of 'cell'; kMinProbability for unknown cells and
  // cells outside the grid.
  float GetProbability(const Eigen::Array2i& cell) const;
  // 1 - GetProbability(cell): kMaxCorrespondenceCost when unknown or outside.
  float GetCorrespondenceCost(const Eigen::Array2i& cell) const;
  bool IsKnown(const Eigen::Array2i& cell) const;

  // Sets the probability of 'cell' (clamped to [kMinProbability,
  // kMaxProbability]); grows the grid if 'cell' is outside.
  void SetProbability(const Eigen::Array2i& cell, float probability);

  // Replaces the value v of 'cell' by table[v] unless the cell was already
  // updated since the last FinishUpdate() (then returns false). 'cell' must be
  // inside the grid (call GrowLimits first). The table comes from
  // ComputeLookupTableToApplyOdds.
  // Always inlined: ray casting calls it for every cell a beam crosses (a
  // fifth of local SLAM's time on site_floor), and most calls find the cell
  // already updated by another beam of the same scan.
  ABSL_ATTRIBUTE_ALWAYS_INLINE bool ApplyLookupTable(
      const Eigen::Array2i& cell, const std::vector<uint16_t>& table) {
    if (!ApplyLookupTableWithoutKnownBox(cell, table)) return false;
    GrowKnownBox(cell);
    return true;
  }
  // ApplyLookupTable without growing the known-cells box: for the cells of a
  // ray, whose box the caller grows once with IncludeInKnownBox, from the
  // ray's first and last cell.
  ABSL_ATTRIBUTE_ALWAYS_INLINE bool ApplyLookupTableWithoutKnownBox(
      const Eigen::Array2i& cell, const std::vector<uint16_t>& table) {
    DCHECK_EQ(table.size(), static_cast<size_t>(kValueCount));
    DCHECK(limits_.Contains(cell)) << cell.transpose();
    const int flat_index = ToFlatIndex(cell);
    uint16_t& value = cells_[flat_index];
    if (value >= kUpdateMarker) return false;
    update_indices_.push_back(flat_index);
    value = table[value];
    DCHECK_GE(value, kUpdateMarker);
    return true;
  }
  void IncludeInKnownBox(const Eigen::Array2i& cell) { GrowKnownBox(cell); }
  // Ends the current scan's updates: clears the update markers.
  void FinishUpdate();

  // Grows the grid (doubling its size about its centre as often as needed) so
  // that 'point' falls inside; existing cells keep their values and positions.
  // Returns the offset added to every cell index (zero if nothing changed).
  Eigen::Array2i GrowLimits(const Eigen::Vector2f& point);
  // The cell limits the grid would have after GrowLimits(min) and
  // GrowLimits(max), without growing it: to refuse data that would make it
  // too large.
  CellLimits GrownCellLimits(const Eigen::Vector2f& min,
                             const Eigen::Vector2f& max) const;

  // The smallest box holding every known cell: 'offset' is its lowest cell and
  // 'limits' its size (0 x 0 when no cell is known).
  void ComputeCroppedLimits(Eigen::Array2i* offset, CellLimits* limits) const;
  // A copy restricted to the known cells' bounding box (a 1 x 1 unknown grid
  // when nothing is known).
  ProbabilityGrid ComputeCroppedGrid() const;

  // Raw storage for fast readers (scan matchers): value of cell (x, y) at
  // x + num_x_cells * y, without update markers outside an update.
  const std::vector<uint16_t>& correspondence_cost_cells() const {
    return cells_;
  }
  int ToFlatIndex(const Eigen::Array2i& cell) const {
    return cell.x() + limits_.cell_limits().num_x_cells * cell.y();
  }

  proto::ProbabilityGrid2D ToProto() const;
  // Fails with a message naming the field on inconsistent sizes, out-of-range
  // values or an invalid known-cells box.
  static absl::StatusOr<ProbabilityGrid> FromProto(
      const proto::ProbabilityGrid2D& proto);

 private:
  // 'limits' doubled in each direction about its centre; '*offset' is added to
  // every old cell index.
  static MapLimits DoubledAboutCentre(const MapLimits& limits,
                                      Eigen::Array2i* offset);

  void GrowKnownBox(const Eigen::Array2i& cell) {
    known_min_ = known_min_.min(cell);
    known_max_ = known_max_.max(cell);
  }

  MapLimits limits_;
  std::vector<uint16_t> cells_;
  // Flat indices of the cells updated since the last FinishUpdate().
  std::vector<int> update_indices_;
  // Inclusive bounding box of known cells; min > max when empty.
  Eigen::Array2i known_min_;
  Eigen::Array2i known_max_;
};

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_PROBABILITY_GRID_H_
