#ifndef THERMAL_SLAM_MAPPING_MAP_LIMITS_H_
#define THERMAL_SLAM_MAPPING_MAP_LIMITS_H_

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "proto/grid_2d.pb.h"

namespace thermal_slam {
namespace mapping {

struct CellLimits {
  int num_x_cells = 0;
  int num_y_cells = 0;
};

// The geometry of a 2D grid: square cells of side 'resolution' metres, cell
// (i, j) covering [min.x + i r, min.x + (i + 1) r) x [min.y + j r, min.y + (j +
// 1) r) with min = max - r (num_x_cells, num_y_cells). The x index grows with x
// and the y index with y; flat index = x + num_x_cells * y.
class MapLimits {
 public:
  MapLimits(double resolution, const Eigen::Vector2d& max,
            const CellLimits& cell_limits);

  double resolution() const { return resolution_; }
  // The corner of the grid with the largest coordinates.
  const Eigen::Vector2d& max() const { return max_; }
  // The corner with the smallest coordinates.
  const Eigen::Vector2d& min() const { return min_; }
  const CellLimits& cell_limits() const { return cell_limits_; }

  // The cell containing 'point' (possibly outside the grid).
  Eigen::Array2i GetCellIndex(const Eigen::Vector2f& point) const;
  Eigen::Vector2f GetCellCenter(const Eigen::Array2i& cell) const;
  bool Contains(const Eigen::Array2i& cell) const;

  proto::MapLimits2D ToProto() const;
  // Fails on a non-positive or non-finite resolution, non-finite max or
  // negative / too large cell counts.
  static absl::StatusOr<MapLimits> FromProto(const proto::MapLimits2D& proto);

 private:
  double resolution_;
  Eigen::Vector2d max_;
  Eigen::Vector2d min_;
  CellLimits cell_limits_;
};

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_MAP_LIMITS_H_
