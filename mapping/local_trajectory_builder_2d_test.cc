#include "mapping/local_trajectory_builder_2d.h"

#include "gtest/gtest.h"

namespace thermal_slam {
namespace mapping {
namespace {

// A corridor along x: no curvature along it, much across it.
TEST(FuseWithPredictionTest, KeepsThePredictionAlongTheUnconstrainedAxis) {
  const common::Rigid2d predicted({1.0, 2.0}, 0.1);
  const common::Rigid2d matched({0.7, 2.03}, 0.12);
  Eigen::Matrix2d hessian;
  hessian << 0.5, 0., 0., 400.;
  const common::Rigid2d fused =
      FuseWithPrediction(predicted, matched, hessian, 1., /*degenerate=*/0.);
  // x: (0.5 * 0.7 + 1 * 1.0) / 1.5; y: (400 * 2.03 + 2.0) / 401.
  EXPECT_NEAR(fused.translation().x(), 0.9, 1e-9);
  EXPECT_NEAR(fused.translation().y(), (400. * 2.03 + 2.) / 401., 1e-9);
  EXPECT_DOUBLE_EQ(fused.rotation().angle(), 0.12);
  // Below the degenerate curvature the prediction wins outright.
  const common::Rigid2d remapped =
      FuseWithPrediction(predicted, matched, hessian, 1., /*degenerate=*/8.);
  EXPECT_NEAR(remapped.translation().x(), 1.0, 1e-9);
}

// The same corridor turned by 30 degrees: the fusion works per eigenvector,
// not per axis; negative curvature counts as none.
TEST(FuseWithPredictionTest,
     WorksAlongEigenvectorsAndIgnoresNegativeCurvature) {
  const Eigen::Rotation2Dd rotation(0.5236);
  const Eigen::Vector2d along = rotation * Eigen::Vector2d::UnitX();
  const Eigen::Vector2d across = rotation * Eigen::Vector2d::UnitY();
  const Eigen::Matrix2d hessian =
      -3. * along * along.transpose() + 1e4 * across * across.transpose();
  const common::Rigid2d matched(Eigen::Vector2d(2., 1.), 0.);
  const common::Rigid2d predicted(
      Eigen::Vector2d(2., 1.) + 0.4 * along + 0.2 * across, 0.);
  const common::Rigid2d fused =
      FuseWithPrediction(predicted, matched, hessian, 10., 0.);
  const Eigen::Vector2d moved = fused.translation() - matched.translation();
  EXPECT_NEAR(moved.dot(along), 0.4, 1e-9);
  EXPECT_NEAR(moved.dot(across), 0.2 * 10. / (1e4 + 10.), 1e-9);
}

// Where the scan constrains everything the match is kept (up to the weight
// of the prediction).
TEST(FuseWithPredictionTest, WellConstrainedMatchBarelyMoves) {
  const common::Rigid2d predicted({0., 0.}, 0.);
  const common::Rigid2d matched({0.05, -0.02}, 0.);
  const common::Rigid2d fused = FuseWithPrediction(
      predicted, matched, Eigen::Matrix2d::Identity() * 200., 1., 8.);
  EXPECT_LT((fused.translation() - matched.translation()).norm(), 3e-4);
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
