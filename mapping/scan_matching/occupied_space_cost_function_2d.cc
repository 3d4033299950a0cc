#include "mapping/scan_matching/occupied_space_cost_function_2d.h"

#include <cmath>

#include "mapping/probability_values.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {
namespace {

// Catmull-Rom spline through p0..p3 at x in [0, 1] between p1 and p2, with
// its derivative; the operations and their order are those of
// ceres::CubicHermiteSpline, so results are bit-identical to it.
inline void CubicHermiteSpline(const double p0, const double p1,
                               const double p2, const double p3, const double x,
                               double* f, double* dfdx) {
  const double a = 0.5 * (-p0 + 3.0 * p1 - 3.0 * p2 + p3);
  const double b = 0.5 * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3);
  const double c = 0.5 * (-p0 + p2);
  const double d = p1;
  *f = d + x * (c + x * (b + x * a));
  if (dfdx != nullptr) *dfdx = c + x * (2.0 * b + 3.0 * a * x);
}

}  // namespace

BicubicCostInterpolator::BicubicCostInterpolator(const ProbabilityGrid& grid)
    : cells_(grid.correspondence_cost_cells()),
      cost_table_(ValueToCorrespondenceCostTable()),
      num_x_(grid.limits().cell_limits().num_x_cells),
      num_y_(grid.limits().cell_limits().num_y_cells) {}

double BicubicCostInterpolator::CellCost(const int row,
                                         const int column) const {
  if (static_cast<unsigned>(column) >= static_cast<unsigned>(num_x_) ||
      static_cast<unsigned>(row) >= static_cast<unsigned>(num_y_)) {
    return kMaxCorrespondenceCost;
  }
  return cost_table_[cells_[column + row * num_x_]];
}

void BicubicCostInterpolator::Evaluate(const double row, const double column,
                                       double* value, double* d_row,
                                       double* d_column) const {
  const int r = std::floor(row);
  const int c = std::floor(column);
  // p[i][j]: the cost of cell (column c - 1 + j, row r - 1 + i).
  double p[4][4];
  if (r >= 1 && c >= 1 && r + 2 < num_y_ && c + 2 < num_x_) {
    const float* const table = cost_table_.data();
    const uint16_t* cell = cells_.data() + (c - 1) + (r - 1) * num_x_;
    for (int i = 0; i < 4; ++i, cell += num_x_) {
      for (int j = 0; j < 4; ++j) p[i][j] = table[cell[j]];
    }
  } else {
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) p[i][j] = CellCost(r - 1 + i, c - 1 + j);
    }
  }
  // Along each row first, then across the rows (as ceres does).
  const double x = column - c;
  double f[4];
  double df_dcolumn[4];
  for (int i = 0; i < 4; ++i) {
    CubicHermiteSpline(p[i][0], p[i][1], p[i][2], p[i][3], x, &f[i],
                       d_column != nullptr ? &df_dcolumn[i] : nullptr);
  }
  const double y = row - r;
  CubicHermiteSpline(f[0], f[1], f[2], f[3], y, value, d_row);
  if (d_column != nullptr) {
    CubicHermiteSpline(df_dcolumn[0], df_dcolumn[1], df_dcolumn[2],
                       df_dcolumn[3], y, d_column, nullptr);
  }
}

OccupiedSpaceCostFunction2D::OccupiedSpaceCostFunction2D(
    const double scaling_factor, const sensor::PointCloud& point_cloud,
    const ProbabilityGrid& grid)
    : scaling_factor_(scaling_factor),
      point_cloud_(point_cloud),
      interpolator_(grid),
      min_(grid.limits().min()),
      inverse_resolution_(1. / grid.limits().resolution()) {
  set_num_residuals(static_cast<int>(point_cloud.size()));
  mutable_parameter_block_sizes()->push_back(3);
}

void OccupiedSpaceCostFunction2D::EvaluateResiduals(const double* pose,
                                                    double* residuals) const {
  Evaluate(&pose, residuals, nullptr);
}

void OccupiedSpaceCostFunction2D::SumsOfSquaresAroundTranslation(
    const double* pose, const double step, double sums[3][3]) const {
  // Shifts as the caller of EvaluateResiduals would add them to the pose.
  const double shifts[3] = {-step, 0., step};
  double shifted_x[3];
  double shifted_y[3];
  for (int k = 0; k < 3; ++k) {
    shifted_x[k] = pose[0] + shifts[k];
    shifted_y[k] = pose[1] + shifts[k];
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) sums[i][j] = 0.;
  }
  const double cos_theta = std::cos(pose[2]);
  const double sin_theta = std::sin(pose[2]);
  constexpr int kMaxBlock = 5;
  for (size_t n = 0; n < point_cloud_.size(); ++n) {
    const double px = point_cloud_[n].x();
    const double py = point_cloud_[n].y();
    const double rotated_x = cos_theta * px - sin_theta * py;
    const double rotated_y = sin_theta * px + cos_theta * py;
    double columns[3];
    double rows[3];
    int cells_x[3];
    int cells_y[3];
    for (int k = 0; k < 3; ++k) {
      columns[k] = GridColumn(rotated_x + shifted_x[k]);
      rows[k] = GridRow(rotated_y + shifted_y[k]);
      cells_x[k] = std::floor(columns[k]);
      cells_y[k] = std::floor(rows[k]);
    }
    // Shifts grow with k, so do the cells.
    const int low_x = cells_x[0] - 1;
    const int low_y = cells_y[0] - 1;
    if (cells_x[2] + 2 - low_x >= kMaxBlock ||
        cells_y[2] + 2 - low_y >= kMaxBlock) {
      // A step over a cell: evaluate each shifted point on its own.
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          double value;
          interpolator_.Evaluate(rows[j], columns[i], &value, nullptr, nullptr);
          const double residual = scaling_factor_ * value;
          sums[i][j] += residual * residual;
        }
      }
      continue;
    }
    // The costs of the cells all 9 stencils read, then the splines along
    // each needed row at each of the 3 columns, then across the rows.
    double block[kMaxBlock][kMaxBlock];
    const int height = cells_y[2] + 2 - low_y + 1;
    const int width = cells_x[2] + 2 - low_x + 1;
    for (int r = 0; r < height; ++r) {
      for (int c = 0; c < width; ++c) {
        block[r][c] = interpolator_.CellCost(low_y + r, low_x + c);
      }
    }
    double along_rows[3][kMaxBlock];
    for (int i = 0; i < 3; ++i) {
      const int first = cells_x[i] - 1 - low_x;
      const double x = columns[i] - cells_x[i];
      for (int r = 0; r < height; ++r) {
        CubicHermiteSpline(block[r][first], block[r][first + 1],
                           block[r][first + 2], block[r][first + 3], x,
                           &along_rows[i][r], nullptr);
      }
    }
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const int first = cells_y[j] - 1 - low_y;
        double value;
        CubicHermiteSpline(along_rows[i][first], along_rows[i][first + 1],
                           along_rows[i][first + 2], along_rows[i][first + 3],
                           rows[j] - cells_y[j], &value, nullptr);
        const double residual = scaling_factor_ * value;
        sums[i][j] += residual * residual;
      }
    }
  }
}

bool OccupiedSpaceCostFunction2D::Evaluate(double const* const* parameters,
                                           double* residuals,
                                           double** jacobians) const {
  const double* const pose = parameters[0];
  double* const jacobian = jacobians != nullptr ? jacobians[0] : nullptr;
  const double cos_theta = std::cos(pose[2]);
  const double sin_theta = std::sin(pose[2]);
  for (size_t i = 0; i < point_cloud_.size(); ++i) {
    const double px = point_cloud_[i].x();
    const double py = point_cloud_[i].y();
    const double x = cos_theta * px - sin_theta * py + pose[0];
    const double y = sin_theta * px + cos_theta * py + pose[1];
    const double column = GridColumn(x);
    const double row = GridRow(y);
    if (jacobian == nullptr) {
      double value;
      interpolator_.Evaluate(row, column, &value, nullptr, nullptr);
      residuals[i] = scaling_factor_ * value;
      continue;
    }
    double value, d_row, d_column;
    interpolator_.Evaluate(row, column, &value, &d_row, &d_column);
    residuals[i] = scaling_factor_ * value;
    // Chain rule in the order automatic differentiation evaluates it: d
    // column / d(x, y, theta) = (1, 0, -sin px - cos py) / resolution, d row
    // = (0, 1, cos px - sin py) / resolution.
    const double d_column_d_theta =
        (-sin_theta * px - cos_theta * py) * inverse_resolution_;
    const double d_row_d_theta =
        (cos_theta * px + -sin_theta * py) * inverse_resolution_;
    double* const row_of_jacobian = jacobian + 3 * i;
    row_of_jacobian[0] = scaling_factor_ * (d_column * inverse_resolution_);
    row_of_jacobian[1] = scaling_factor_ * (d_row * inverse_resolution_);
    row_of_jacobian[2] =
        scaling_factor_ * (d_row * d_row_d_theta + d_column * d_column_d_theta);
  }
  return true;
}

}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam
