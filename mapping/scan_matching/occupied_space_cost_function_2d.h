#ifndef THERMAL_SLAM_MAPPING_SCAN_MATCHING_OCCUPIED_SPACE_COST_FUNCTION_2D_H_
#define THERMAL_SLAM_MAPPING_SCAN_MATCHING_OCCUPIED_SPACE_COST_FUNCTION_2D_H_

#include <cstdint>
#include <vector>

#include "Eigen/Core"
#include "ceres/cost_function.h"
#include "mapping/probability_grid.h"
#include "sensor/range_data.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {

// The grid's correspondence costs (1 - probability) smoothed by bicubic
// (Catmull-Rom) interpolation over cell centres, with its gradient: exactly
// the arithmetic of ceres::BiCubicInterpolator over the cells, where a cell
// outside the grid costs kMaxCorrespondenceCost, but inlined and reading the
// 4 x 4 neighbourhood directly when it lies inside the grid. Scan matching
// evaluates it for every point in every solver iteration (Hess et al. 2016,
// eq. (CS)), so this is the hot loop of local SLAM.
class BicubicCostInterpolator {
 public:
  // 'grid' must outlive the interpolator and not change while it is used.
  explicit BicubicCostInterpolator(const ProbabilityGrid& grid);

  // The cost at continuous (row, column) = (y, x) cell coordinates, cell
  // (i, j)'s centre at integer (j, i); 'd_row' and 'd_column' may be null.
  void Evaluate(double row, double column, double* value, double* d_row,
                double* d_column) const;

  // The cost of cell (x = column, y = row) as the interpolation reads it.
  double CellCost(int row, int column) const;

 private:
  const std::vector<uint16_t>& cells_;
  const std::vector<float>& cost_table_;
  const int num_x_;
  const int num_y_;
};

// Residual k: scaling_factor * M(T p_k), with M the interpolated cost of the
// grid cell under point p_k moved by the pose T = (x, y, theta) (the one
// parameter block), and analytic Jacobians. Identical values and derivatives
// to ceres::AutoDiffCostFunction over the same expression, at a fraction of
// the cost (no Jets, no out-of-line spline calls).
class OccupiedSpaceCostFunction2D : public ceres::CostFunction {
 public:
  // 'point_cloud' and 'grid' must outlive the cost function.
  OccupiedSpaceCostFunction2D(double scaling_factor,
                              const sensor::PointCloud& point_cloud,
                              const ProbabilityGrid& grid);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

  // The residuals alone at 'pose' (x, y, theta), one per point.
  void EvaluateResiduals(const double* pose, double* residuals) const;

  // sums[i][j] = the sum over the points of the squared residuals at 'pose'
  // moved by ((i - 1) step, (j - 1) step) in translation: bit-identical to
  // summing EvaluateResiduals' output in point order at each of the 9 poses,
  // but the shifted points share cells and splines (for a step up to a cell).
  void SumsOfSquaresAroundTranslation(const double* pose, double step,
                                      double sums[3][3]) const;

 private:
  // Continuous grid coordinates of a point in the grid's frame: cell (i, j)
  // has its centre at min + r (i + 0.5, j + 0.5), which the interpolator puts
  // at integer (column j, row i).
  double GridColumn(double x) const {
    return (x - min_.x()) * inverse_resolution_ - 0.5;
  }
  double GridRow(double y) const {
    return (y - min_.y()) * inverse_resolution_ - 0.5;
  }

  const double scaling_factor_;
  const sensor::PointCloud& point_cloud_;
  const BicubicCostInterpolator interpolator_;
  const Eigen::Vector2d min_;
  const double inverse_resolution_;
};

}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_SCAN_MATCHING_OCCUPIED_SPACE_COST_FUNCTION_2D_H_
