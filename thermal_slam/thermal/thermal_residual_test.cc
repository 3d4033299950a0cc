#include "thermal_slam/thermal/thermal_residual.h"

#include <cmath>
#include <memory>

#include "ceres/gradient_checker.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace thermal {
namespace {

TEST(ThermalResidualTest, GradientMatchesFiniteDifferences) {
  ThermalCorrespondence c;
  c.a = Eigen::Vector3d(2.1, -0.4, 1.2);
  c.temperature_a = 24.;
  c.b = Eigen::Vector3d(1.5, 0.3, 1.1);
  c.normal_b = Eigen::Vector2d(0.6, -0.8);
  c.gradient_b = Eigen::Vector3d(1.6, 1.2, -0.7);
  c.temperature_b = 23.;
  std::unique_ptr<ceres::CostFunction> cost(
      ThermalPairCost::Create(c, 10., 2., 1.));
  double pose_i[3] = {0.3, -0.2, 0.4};
  double pose_j[3] = {0.9, 0.1, 0.1};
  std::vector<const double*> parameters = {pose_i, pose_j};
  ceres::NumericDiffOptions numeric_options;
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  ceres::GradientChecker checker(cost.get(), no_manifolds, numeric_options);
  // No ProbeResults here: its Eigen matrices are allocated inside libceres and
  // would be freed by this file, and under ASan Eigen frees with its own
  // aligned scheme while Debian's libceres (no ASan) allocates with malloc
  // (scripts/sanitize.sh: heap-buffer-overflow in handmade_aligned_free).
  EXPECT_TRUE(checker.Probe(parameters.data(), 1e-7, nullptr));
  // The temperature residual depends on the poses (it can move them).
  double residuals[3];
  double jacobian_i[3 * 3];
  double jacobian_j[3 * 3];  // row-major: row 2 is the temperature residual
  double* jacobians[] = {jacobian_i, jacobian_j};
  ASSERT_TRUE(cost->Evaluate(parameters.data(), residuals, jacobians));
  EXPECT_GT(Eigen::Map<const Eigen::Vector3d>(jacobian_j + 6).norm(), 0.1);
}

TEST(ThermalResidualTest, ValueAtIdentity) {
  ThermalCorrespondence c;
  c.a = Eigen::Vector3d(1., 0.1, 0.5);
  c.temperature_a = 21.;
  c.b = Eigen::Vector3d(1., 0., 0.5);
  c.normal_b = Eigen::Vector2d(-1., 0.);
  c.gradient_b = Eigen::Vector3d(0., 5., 0.);
  c.temperature_b = 20.;
  const ThermalPairCost cost(c, 10., 2., 1.);
  const double identity[3] = {0., 0., 0.};
  double residuals[3];
  ASSERT_TRUE(cost(identity, identity, residuals));
  EXPECT_NEAR(residuals[0], 0., 1e-12);         // on the plane
  EXPECT_NEAR(residuals[1], 2. * -0.1, 1e-12);  // t = (0, -1)
  // T_b + g . d - T_a = 20 + 5 * 0.1 - 21.
  EXPECT_NEAR(residuals[2], -0.5, 1e-12);
}

// A textured wall seen by two nodes: node j is shifted along the wall, which
// geometry alone cannot see. Optimising the thermal residuals with the
// correspondences from the cloud index recovers the shift.
TEST(ThermalResidualTest, TemperatureTermSlidesAlongATexturedWall) {
  const auto temperature = [](double y, double z) {
    return 20. + 3. * std::sin(4. * y) + 1.5 * std::cos(3. * z + y);
  };
  constexpr double kShift = 0.12;
  auto make_cloud = [&](double offset) {
    auto cloud = std::make_shared<ThermalCloud>();
    for (double y = -2.; y <= 2.; y += 0.025) {
      for (double z = -0.3; z <= 2.5; z += 0.05) {
        ThermalPoint p{};
        // In this node's frame the wall point at world y sits at y - offset.
        p.position = Eigen::Vector3f(3.f, static_cast<float>(y - offset),
                                     static_cast<float>(z));
        p.normal = Eigen::Vector2f(-1.f, 0.f);
        p.temperature = static_cast<float>(temperature(y, z));
        cloud->points.push_back(p);
      }
    }
    return cloud;
  };
  const auto cloud_i = make_cloud(0.);
  const ThermalCloudIndex index_j(make_cloud(kShift), 0.1, 8);
  double pose_i[3] = {0., 0., 0.};
  double pose_j[3] = {0., 0., 0.};  // truth: {0, kShift, 0}
  for (int iteration = 0; iteration < 4; ++iteration) {
    ceres::Problem problem;
    problem.AddParameterBlock(pose_i, 3);
    problem.SetParameterBlockConstant(pose_i);
    int num = 0;
    for (size_t k = 0; k < cloud_i->points.size(); k += 37) {
      const ThermalPoint& a = cloud_i->points[k];
      if (std::abs(a.position.y()) > 1.5) continue;
      const double c = std::cos(pose_j[2]), s = std::sin(pose_j[2]);
      const Eigen::Vector2d d(a.position.x() - pose_j[0],
                              a.position.y() - pose_j[1]);
      const Eigen::Vector3d query(c * d.x() + s * d.y(), -s * d.x() + c * d.y(),
                                  a.position.z());
      const auto b = index_j.FindNearest(query, a.temperature, 0.5);
      if (!b) continue;
      const ThermalPoint& pb = index_j.cloud().points[*b];
      problem.AddResidualBlock(
          ThermalPairCost::Create(
              ThermalCorrespondence{a.position.cast<double>(), a.temperature,
                                    pb.position.cast<double>(),
                                    pb.normal.cast<double>(),
                                    index_j.gradient(*b), pb.temperature},
              10., 0., 1.),
          nullptr, pose_i, pose_j);
      ++num;
    }
    ASSERT_GT(num, 100);
    ceres::Solver::Options options;
    options.max_num_iterations = 20;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
  }
  EXPECT_NEAR(pose_j[1], kShift, 0.02);
  EXPECT_NEAR(pose_j[0], 0., 0.01);
  EXPECT_NEAR(pose_j[2], 0., 0.01);
}

// Two nodes 2.3 m apart along a corridor wall with a random-looking thermal
// texture, placed at the same pose: the 1-D search finds the 2.3 m, though
// the clouds share only 3.7 of their 6 m of wall.
TEST(FindOffsetAlongTest, FindsTheShiftBetweenTwoViewsOfATexturedWall) {
  const auto temperature = [](double x, double z) {
    return 22. + 2. * std::sin(2.7 * x) + 1.5 * std::sin(1.3 * x + 2. * z) +
           std::cos(5.1 * x - z);
  };
  constexpr double kShift = 2.3;
  // The wall y = 1.2, x 1-7 m ahead, seen from a node at x = 'at'.
  const auto wall = [&](double at) {
    std::vector<ThermalPoint> points;
    for (double x = 1.; x <= 7.; x += 0.05) {
      for (double z = -0.3; z <= 2.5; z += 0.1) {
        ThermalPoint p{};
        p.position =
            Eigen::Vector3f(static_cast<float>(x), 1.2f, static_cast<float>(z));
        p.normal = Eigen::Vector2f(0.f, -1.f);
        p.temperature = static_cast<float>(temperature(x + at, z));
        points.push_back(p);
      }
    }
    return points;
  };
  auto cloud_j = std::make_shared<ThermalCloud>();
  cloud_j->points = wall(kShift);
  const ThermalCloudIndex index_j(cloud_j, 0.1, 8);
  std::vector<ThermalPoint> points_i;
  const std::vector<ThermalPoint> all_i = wall(0.);
  for (size_t k = 0; k < all_i.size(); k += 7) points_i.push_back(all_i[k]);
  const OffsetSearchOptions options{/*window=*/4., /*step=*/0.1,
                                    /*radius=*/0.15, /*min_partners=*/10};
  // j is 2.3 m ahead: a point of i lies 2.3 m further back in j's frame,
  // i.e. +2.3 along the direction -x.
  EXPECT_NEAR(FindOffsetAlong(points_i, common::Rigid2d::Identity(),
                              -Eigen::Vector2d::UnitX(), index_j, options),
              kShift, 1e-9);
  EXPECT_NEAR(FindOffsetAlong(points_i, common::Rigid2d::Identity(),
                              Eigen::Vector2d::UnitX(), index_j, options),
              -kShift, 1e-9);
  // Beyond the window: some offset within it, not the truth.
  const OffsetSearchOptions narrow{1., 0.1, 0.15, 10};
  EXPECT_LE(
      std::abs(FindOffsetAlong(points_i, common::Rigid2d::Identity(),
                               -Eigen::Vector2d::UnitX(), index_j, narrow)),
      1. + 1e-9);
  // Too few partners anywhere: 0.
  const OffsetSearchOptions strict{4., 0.1, 0.15, 100000};
  EXPECT_EQ(FindOffsetAlong(points_i, common::Rigid2d::Identity(),
                            -Eigen::Vector2d::UnitX(), index_j, strict),
            0.);
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
