#include "thermal_slam/evaluation/trajectory_metrics.h"

#include "gtest/gtest.h"

namespace thermal_slam {
namespace evaluation {
namespace {

common::Time T(double s) { return common::TimeFromSeconds(100. + s); }

std::vector<io::TimedPose> Circle(int n, const common::Rigid2d& transform,
                                  double noise) {
  std::vector<io::TimedPose> poses;
  for (int i = 0; i < n; ++i) {
    const double a = 2. * M_PI * i / n;
    const common::Rigid2d pose(
        Eigen::Vector2d(5. * std::cos(a), 5. * std::sin(a)), a + M_PI / 2);
    const common::Rigid2d moved =
        transform * pose *
        common::Rigid2d(Eigen::Vector2d(i % 2 ? noise : -noise, 0.), 0.);
    poses.push_back(
        io::TimedPose{T(0.1 * i), common::Rigid3d::FromRigid2(moved)});
  }
  return poses;
}

TEST(TrajectoryMetricsTest, StatisticsByHand) {
  const ErrorStatistics s = ComputeStatistics({1., 2., 3., 6.});
  EXPECT_EQ(s.count, 4);
  EXPECT_DOUBLE_EQ(s.mean, 3.);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.max, 6.);
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(50. / 4.));
  EXPECT_DOUBLE_EQ(s.standard_deviation, std::sqrt((4. + 1. + 0. + 9.) / 4.));
}

TEST(TrajectoryMetricsTest, AteIsZeroAfterRigidAlignment) {
  const auto truth = Circle(100, common::Rigid2d::Identity(), 0.);
  const auto estimate =
      Circle(100, common::Rigid2d(Eigen::Vector2d(3., -2.), 0.7), 0.);
  const auto ate = ComputeAbsoluteTrajectoryError(estimate, truth, 0.5);
  ASSERT_TRUE(ate.ok()) << ate.status();
  EXPECT_LT(ate->translation.max, 1e-9);
  EXPECT_LT(ate->rotation.max, 1e-9);
}

TEST(TrajectoryMetricsTest, AteMeasuresNoise) {
  const auto truth = Circle(100, common::Rigid2d::Identity(), 0.);
  const auto estimate = Circle(100, common::Rigid2d::Identity(), 0.05);
  const auto ate = ComputeAbsoluteTrajectoryError(estimate, truth, 0.5);
  ASSERT_TRUE(ate.ok());
  EXPECT_NEAR(ate->translation.rmse, 0.05, 0.005);
  // The squared errors' mean is the squared RMSE.
  EXPECT_NEAR(ate->squared_translation.mean,
              ate->translation.rmse * ate->translation.rmse, 1e-12);
  EXPECT_EQ(ate->squared_translation.count, ate->translation.count);
}

TEST(TrajectoryMetricsTest, RelationsOfAPerfectEstimateAreZero) {
  const auto truth = Circle(50, common::Rigid2d::Identity(), 0.);
  const auto estimate =
      Circle(50, common::Rigid2d(Eigen::Vector2d(1., 1.), 2.), 0.);
  std::vector<io::Relation> relations;
  for (int i = 0; i + 5 < 50; i += 5) {
    relations.push_back(
        io::Relation{truth[i].time, truth[i + 5].time,
                     truth[i].pose.inverse() * truth[i + 5].pose});
  }
  relations.push_back(
      io::Relation{T(1000.), T(1001.), common::Rigid3d::Identity()});
  const auto error = ComputeRelationsError(estimate, relations, 1e-3);
  ASSERT_TRUE(error.ok()) << error.status();
  EXPECT_EQ(error->translation.count, 9);
  EXPECT_EQ(error->num_relations_unmatched, 1);
  EXPECT_LT(error->translation.max, 1e-9);
  EXPECT_LT(error->rotation.max, 1e-9);
}

TEST(TrajectoryMetricsTest, RelationsErrorByHand) {
  // Estimate moved 1.1 m forward where the truth says 1.0 m.
  const std::vector<io::TimedPose> estimate = {
      {T(0.), common::Rigid3d::Identity()},
      {T(1.), common::Rigid3d::Translation(Eigen::Vector3d(1.1, 0., 0.))}};
  const std::vector<io::Relation> relations = {
      {T(0.), T(1.),
       common::Rigid3d::Translation(Eigen::Vector3d(1.0, 0., 0.))}};
  const auto error = ComputeRelationsError(estimate, relations, 1e-3);
  ASSERT_TRUE(error.ok());
  EXPECT_NEAR(error->translation.mean, 0.1, 1e-12);
  EXPECT_NEAR(error->squared_translation.mean, 0.01, 1e-12);
}

}  // namespace
}  // namespace evaluation
}  // namespace thermal_slam
