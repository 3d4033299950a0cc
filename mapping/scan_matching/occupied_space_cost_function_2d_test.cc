#include "mapping/scan_matching/occupied_space_cost_function_2d.h"

#include <memory>
#include <random>
#include <vector>

#include "ceres/autodiff_cost_function.h"
#include "ceres/cubic_interpolation.h"
#include "gtest/gtest.h"
#include "mapping/probability_values.h"
#include "mapping/testing/synthetic_room.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {
namespace {

// The reference formulation: ceres's own BiCubicInterpolator over the grid
// (cells outside cost the maximum) under automatic differentiation.
class ReferenceGrid {
 public:
  enum { DATA_DIMENSION = 1 };
  explicit ReferenceGrid(const ProbabilityGrid& grid) : grid_(grid) {}
  void GetValue(const int row, const int column, double* value) const {
    const CellLimits& limits = grid_.limits().cell_limits();
    if (column < 0 || column >= limits.num_x_cells || row < 0 ||
        row >= limits.num_y_cells) {
      *value = kMaxCorrespondenceCost;
      return;
    }
    *value = ValueToCorrespondenceCostTable()
        [grid_.correspondence_cost_cells()[column + row * limits.num_x_cells]];
  }

 private:
  const ProbabilityGrid& grid_;
};

class ReferenceCost {
 public:
  ReferenceCost(const double scaling_factor,
                const sensor::PointCloud& point_cloud,
                const ProbabilityGrid& grid)
      : scaling_factor_(scaling_factor),
        point_cloud_(point_cloud),
        adapter_(grid),
        interpolator_(adapter_),
        min_(grid.limits().min()),
        inverse_resolution_(1. / grid.limits().resolution()) {}

  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    using std::cos;
    using std::sin;
    const T c = cos(pose[2]);
    const T s = sin(pose[2]);
    for (size_t i = 0; i < point_cloud_.size(); ++i) {
      const double px = point_cloud_[i].x();
      const double py = point_cloud_[i].y();
      const T x = c * px - s * py + pose[0];
      const T y = s * px + c * py + pose[1];
      const T column = (x - min_.x()) * inverse_resolution_ - 0.5;
      const T row = (y - min_.y()) * inverse_resolution_ - 0.5;
      interpolator_.Evaluate(row, column, &residual[i]);
      residual[i] = scaling_factor_ * residual[i];
    }
    return true;
  }

 private:
  const double scaling_factor_;
  const sensor::PointCloud& point_cloud_;
  const ReferenceGrid adapter_;
  const ceres::BiCubicInterpolator<ReferenceGrid> interpolator_;
  const Eigen::Vector2d min_;
  const double inverse_resolution_;
};

class OccupiedSpaceCostFunction2DTest : public ::testing::Test {
 protected:
  OccupiedSpaceCostFunction2DTest()
      : grid_(testing::MakeRoomGrid(testing::RoomWithLShapedObstacle(),
                                    testing::DefaultScanPoses(), 0.05)) {
    // Points all over the grid, along its borders and well outside it.
    const MapLimits& limits = grid_->limits();
    const Eigen::Vector2d size =
        limits.resolution() * Eigen::Vector2d(limits.cell_limits().num_x_cells,
                                              limits.cell_limits().num_y_cells);
    std::mt19937 random(42);
    std::uniform_real_distribution<double> uniform(-0.1, 1.1);
    for (int i = 0; i < 2000; ++i) {
      const Eigen::Vector2d point =
          limits.min() + Eigen::Vector2d(uniform(random) * size.x(),
                                         uniform(random) * size.y());
      points_.emplace_back(static_cast<float>(point.x()),
                           static_cast<float>(point.y()), 0.f);
    }
  }

  std::unique_ptr<ProbabilityGrid> grid_;
  sensor::PointCloud points_;
};

TEST_F(OccupiedSpaceCostFunction2DTest, MatchesCeresInterpolationBitForBit) {
  const double scaling = 0.7;
  const OccupiedSpaceCostFunction2D cost(scaling, points_, *grid_);
  const ceres::AutoDiffCostFunction<ReferenceCost, ceres::DYNAMIC, 3> reference(
      new ReferenceCost(scaling, points_, *grid_),
      static_cast<int>(points_.size()));
  ASSERT_EQ(cost.num_residuals(), static_cast<int>(points_.size()));
  ASSERT_EQ(cost.parameter_block_sizes(), std::vector<int32_t>{3});
  const size_t n = points_.size();
  for (const auto& pose : {std::vector<double>{0., 0., 0.},
                           std::vector<double>{0.013, -0.021, 0.3},
                           std::vector<double>{-0.4, 0.25, -2.1}}) {
    const double* parameters[] = {pose.data()};
    std::vector<double> residuals(n), expected_residuals(n);
    std::vector<double> jacobian(3 * n), expected_jacobian(3 * n);
    double* jacobians[] = {jacobian.data()};
    double* expected_jacobians[] = {expected_jacobian.data()};
    ASSERT_TRUE(cost.Evaluate(parameters, residuals.data(), jacobians));
    ASSERT_TRUE(reference.Evaluate(parameters, expected_residuals.data(),
                                   expected_jacobians));
    for (size_t i = 0; i < n; ++i) {
      // Exact equality: the trajectories must not change.
      ASSERT_EQ(residuals[i], expected_residuals[i]) << "point " << i;
      for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(jacobian[3 * i + k], expected_jacobian[3 * i + k])
            << "point " << i << " parameter " << k;
      }
    }
    std::vector<double> residuals_only(n);
    cost.EvaluateResiduals(pose.data(), residuals_only.data());
    EXPECT_EQ(residuals_only, residuals);
  }
}

TEST_F(OccupiedSpaceCostFunction2DTest, JacobianMatchesCentralDifferences) {
  const OccupiedSpaceCostFunction2D cost(1., points_, *grid_);
  const size_t n = points_.size();
  const double pose[3] = {0.011, 0.007, 0.2};
  const double* parameters[] = {pose};
  std::vector<double> residuals(n), jacobian(3 * n);
  double* jacobians[] = {jacobian.data()};
  ASSERT_TRUE(cost.Evaluate(parameters, residuals.data(), jacobians));
  const double step = 1e-6;
  int num_checked = 0;
  for (int k = 0; k < 3; ++k) {
    double plus[3] = {pose[0], pose[1], pose[2]};
    double minus[3] = {pose[0], pose[1], pose[2]};
    plus[k] += step;
    minus[k] -= step;
    std::vector<double> residuals_plus(n), residuals_minus(n);
    cost.EvaluateResiduals(plus, residuals_plus.data());
    cost.EvaluateResiduals(minus, residuals_minus.data());
    for (size_t i = 0; i < n; ++i) {
      const double numeric =
          (residuals_plus[i] - residuals_minus[i]) / (2. * step);
      // The interpolation is C1: central differences agree up to rounding.
      EXPECT_NEAR(jacobian[3 * i + k], numeric, 1e-4)
          << "point " << i << " parameter " << k;
      if (std::abs(numeric) > 1e-3) ++num_checked;
    }
  }
  // The scene has walls: most derivatives are not zero.
  EXPECT_GT(num_checked, 500);
}

TEST_F(OccupiedSpaceCostFunction2DTest,
       SumsAroundTranslationMatchNineEvaluations) {
  const OccupiedSpaceCostFunction2D cost(0.3, points_, *grid_);
  const double pose[3] = {0.017, -0.029, 0.4};
  std::vector<double> residuals(points_.size());
  // Half a cell (the shared stencil), a cell and four (each point on its own).
  for (const double step : {0.025, 0.05, 0.2}) {
    double sums[3][3];
    cost.SumsOfSquaresAroundTranslation(pose, step, sums);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        const double shifted[3] = {pose[0] + (i - 1) * step,
                                   pose[1] + (j - 1) * step, pose[2]};
        cost.EvaluateResiduals(shifted, residuals.data());
        double expected = 0.;
        for (const double r : residuals) expected += r * r;
        EXPECT_EQ(sums[i][j], expected)
            << "step " << step << " shift " << i << ", " << j;
      }
    }
  }
}

TEST_F(OccupiedSpaceCostFunction2DTest, OutsideTheGridCostsTheMaximum) {
  const BicubicCostInterpolator interpolator(*grid_);
  double value, d_row, d_column;
  interpolator.Evaluate(-10., -10., &value, &d_row, &d_column);
  EXPECT_DOUBLE_EQ(value, kMaxCorrespondenceCost);
  EXPECT_DOUBLE_EQ(d_row, 0.);
  EXPECT_DOUBLE_EQ(d_column, 0.);
}

}  // namespace
}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam
