#include "mapping/scan_matching/correlative_scan_matcher_2d.h"

#include <cmath>
#include <random>

#include "common/math.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {
namespace {

TEST(SearchParametersTest, AngularStepKeepsFarthestPointWithinACell) {
  const sensor::PointCloud points = {Eigen::Vector3f(-6.f, 8.f, 0.f),
                                     Eigen::Vector3f(1.f, 0.f, 0.f)};
  const double resolution = 0.05;
  const SearchParameters parameters(0.3, common::DegToRad(10.), points,
                                    resolution);
  // The farthest point (10 m) moves by the chord 2 d sin(step / 2) < r.
  const double chord =
      2. * 10. * std::sin(parameters.angular_perturbation_step_size / 2.);
  EXPECT_LT(chord, resolution);
  EXPECT_GT(chord, 0.99 * resolution);
  EXPECT_GE(parameters.num_angular_perturbations *
                parameters.angular_perturbation_step_size,
            common::DegToRad(10.));
  EXPECT_EQ(parameters.num_scans, 2 * parameters.num_angular_perturbations + 1);
  ASSERT_EQ(parameters.linear_bounds.size(),
            static_cast<size_t>(parameters.num_scans));
  EXPECT_EQ(parameters.linear_bounds[0].min_x, -6);
  EXPECT_EQ(parameters.linear_bounds[0].max_y, 6);
}

TEST(CorrelativeScanMatcher2DTest, RotatesDiscretizesAndShrinks) {
  const sensor::PointCloud points = {Eigen::Vector3f(1.f, 0.f, 0.f)};
  const SearchParameters parameters(3, 1, common::kPi / 2., 0.1);
  const std::vector<sensor::PointCloud> scans =
      GenerateRotatedScans(points, parameters);
  ASSERT_EQ(scans.size(), 3u);
  EXPECT_NEAR(scans[0][0].y(), -1.f, 1e-6f);  // -90 degrees
  EXPECT_NEAR(scans[1][0].x(), 1.f, 1e-6f);
  EXPECT_NEAR(scans[2][0].y(), 1.f, 1e-6f);  // +90 degrees

  const MapLimits limits(0.1, Eigen::Vector2d(2., 2.), CellLimits{20, 20});
  const std::vector<DiscreteScan2D> discrete =
      DiscretizeScans(limits, scans, Eigen::Translation2f(1.05f, 1.05f));
  // (1, 0) + (1.05, 1.05) = (2.05, 1.05): cell (20, 10), just outside.
  EXPECT_TRUE((discrete[1][0] == Eigen::Array2i(20, 10)).all());
  EXPECT_TRUE((discrete[2][0] == Eigen::Array2i(10, 20)).all());

  SearchParameters shrunk = parameters;
  shrunk.ShrinkToFit(discrete, limits.cell_limits());
  // Scan 1's point needs x offset <= -1 to be inside.
  EXPECT_EQ(shrunk.linear_bounds[1].max_x, -1);
  EXPECT_EQ(shrunk.linear_bounds[1].min_x, -3);
  EXPECT_EQ(shrunk.linear_bounds[1].max_y, 3);

  const Candidate2D candidate(2, -1, 2, parameters);
  EXPECT_NEAR(candidate.x, -0.1, 1e-12);
  EXPECT_NEAR(candidate.y, 0.2, 1e-12);
  EXPECT_NEAR(candidate.orientation, common::kPi / 2., 1e-12);
}

TEST(CorrelativeScanMatcher2DTest, FusedDiscretizationMatchesTwoStepOne) {
  // Points on both sides of the map's origin (negative cell indices, where
  // floor differs from truncation) and on exact cell borders.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coordinate(-20.f, 20.f);
  sensor::PointCloud points;
  for (int i = 0; i < 500; ++i) {
    points.emplace_back(coordinate(rng), coordinate(rng), 0.f);
  }
  points.emplace_back(0.5f, -0.25f, 0.f);
  points.emplace_back(-1.f, 2.f, 0.f);
  // Points that the unrotated scan puts on cell borders (up to float
  // rounding), where multiplying by 1 / resolution may round across.
  for (int i = -40; i <= 40; ++i) {
    points.emplace_back(static_cast<float>(-0.7 - 0.731 + 0.05 * i),
                        static_cast<float>(-6.2 + 2.04 + 0.05 * i), 0.f);
  }
  const SearchParameters parameters(0.2, common::DegToRad(15.), points, 0.05);
  const MapLimits limits(0.05, Eigen::Vector2d(3.3, -1.7), CellLimits{80, 90});
  const Eigen::Translation2f translation(0.731f, -2.04f);
  const std::vector<DiscreteScan2D> expected = DiscretizeScans(
      limits, GenerateRotatedScans(points, parameters), translation);
  const std::vector<DiscreteScan2D> fused =
      GenerateDiscreteRotatedScans(limits, points, parameters, translation);
  ASSERT_EQ(fused.size(), expected.size());
  for (size_t scan = 0; scan < expected.size(); ++scan) {
    ASSERT_EQ(fused[scan].size(), expected[scan].size());
    for (size_t i = 0; i < expected[scan].size(); ++i) {
      ASSERT_TRUE((fused[scan][i] == expected[scan][i]).all())
          << "scan " << scan << " point " << i << ": "
          << fused[scan][i].transpose() << " vs "
          << expected[scan][i].transpose();
    }
  }
}

}  // namespace
}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam
