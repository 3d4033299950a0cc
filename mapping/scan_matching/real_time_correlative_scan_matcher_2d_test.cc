#include "mapping/scan_matching/real_time_correlative_scan_matcher_2d.h"

#include <algorithm>
#include <cmath>

#include "common/math.h"
#include "gtest/gtest.h"
#include "mapping/probability_values.h"
#include "mapping/scan_matching/scan_matcher_test_util.h"
#include "mapping/testing/synthetic_room.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {
namespace {

proto::RealTimeCorrelativeScanMatcherOptions2D Options() {
  proto::RealTimeCorrelativeScanMatcherOptions2D options;
  options.set_linear_search_window(0.2);
  options.set_angular_search_window(common::DegToRad(5.));
  options.set_translation_delta_cost_weight(0.1);
  options.set_rotation_delta_cost_weight(0.1);
  return options;
}

TEST(RealTimeCorrelativeScanMatcher2DTest, RecoversKnownOffset) {
  const auto room = testing::RoomWithLShapedObstacle();
  const auto grid =
      testing::MakeRoomGrid(room, testing::DefaultScanPoses(), 0.05);
  const RealTimeCorrelativeScanMatcher2D matcher(Options());
  const common::Rigid2d true_pose({5., 3.}, 0.3);
  const sensor::PointCloud scan = testing::ScanFrom(room, true_pose);
  const common::Rigid2d initial(
      true_pose.translation() + Eigen::Vector2d(0.1, -0.05),
      true_pose.rotation().angle() + common::DegToRad(2.));
  common::Rigid2d pose;
  const double score = matcher.Match(initial, scan, *grid, &pose);
  ExpectNearPose(true_pose, pose, 0.05, common::DegToRad(0.5));
  EXPECT_GT(score, 0.5);
  EXPECT_LE(score, 1.);

  // The initial estimate scores worse.
  common::Rigid2d unused;
  RealTimeCorrelativeScanMatcher2D no_search([] {
    auto options = Options();
    options.set_linear_search_window(0.);
    options.set_angular_search_window(0.);
    return options;
  }());
  EXPECT_LT(no_search.Match(initial, scan, *grid, &unused), score);
}

// The per-point scoring gives the same bits as scoring each candidate on its
// own, inside the grid and for candidates partly outside it.
TEST(RealTimeCorrelativeScanMatcher2DTest, ScoresEqualCandidateByCandidate) {
  const auto room = testing::RoomWithLShapedObstacle();
  const auto grid =
      testing::MakeRoomGrid(room, testing::DefaultScanPoses(), 0.05);
  const RealTimeCorrelativeScanMatcher2D matcher(Options());
  const sensor::PointCloud scan =
      testing::ScanFrom(room, common::Rigid2d({5., 3.}, 0.3));
  const SearchParameters parameters(4, 3, 0.01, 0.05);
  const CellLimits& limits = grid->limits().cell_limits();
  for (const Eigen::Vector2f& translation :
       {Eigen::Vector2f(5.f, 3.f), Eigen::Vector2f(0.2f, 0.1f)}) {
    const std::vector<DiscreteScan2D> discrete_scans =
        DiscretizeScans(grid->limits(), GenerateRotatedScans(scan, parameters),
                        Eigen::Translation2f(translation));
    std::vector<Candidate2D> candidates;
    for (int scan_index = 0; scan_index < parameters.num_scans; ++scan_index) {
      for (int x = -4; x <= 4; ++x) {
        for (int y = -4; y <= 4; ++y) {
          candidates.emplace_back(scan_index, x, y, parameters);
        }
      }
    }
    matcher.ScoreCandidates(*grid, discrete_scans, parameters, &candidates);
    for (const Candidate2D& candidate : candidates) {
      float sum = 0.f;
      for (const Eigen::Array2i& cell : discrete_scans[candidate.scan_index]) {
        const Eigen::Array2i moved =
            cell +
            Eigen::Array2i(candidate.x_index_offset, candidate.y_index_offset);
        if (moved.x() < 0 || moved.y() < 0 || moved.x() >= limits.num_x_cells ||
            moved.y() >= limits.num_y_cells) {
          sum += kMinProbability;
        } else {
          sum += 1.f - grid->GetCorrespondenceCost(moved);
        }
      }
      const double penalty =
          0.1 * (common::Pow2(candidate.x) + common::Pow2(candidate.y)) +
          0.1 * common::Pow2(candidate.orientation);
      const float expected =
          static_cast<float>(sum / discrete_scans[candidate.scan_index].size() *
                             std::exp(-penalty));
      ASSERT_EQ(candidate.score, expected)
          << "scan " << candidate.scan_index << " offset "
          << candidate.x_index_offset << ", " << candidate.y_index_offset;
    }
  }
}

// Match prunes rotations by a bound: its pose and score must be those of the
// best of all candidates (first in generation order on ties).
TEST(RealTimeCorrelativeScanMatcher2DTest, PrunedSearchEqualsExhaustive) {
  const auto room = testing::RoomWithLShapedObstacle();
  const auto grid =
      testing::MakeRoomGrid(room, testing::DefaultScanPoses(), 0.05);
  auto options = Options();
  options.set_angular_search_window(common::DegToRad(20.));
  const RealTimeCorrelativeScanMatcher2D matcher(options);
  const sensor::PointCloud scan =
      testing::ScanFrom(room, common::Rigid2d({5., 3.}, 0.3));
  for (const common::Rigid2d& initial :
       {common::Rigid2d({5.1, 2.95}, 0.33), common::Rigid2d({4.7, 3.3}, 0.1),
        common::Rigid2d({0.3, 0.2}, -1.)}) {
    common::Rigid2d pose;
    const double score = matcher.Match(initial, scan, *grid, &pose);

    const Eigen::Matrix2f rotation =
        initial.rotation().cast<float>().toRotationMatrix();
    sensor::PointCloud rotated;
    for (const Eigen::Vector3f& point : scan) {
      const Eigen::Vector2f xy = rotation * point.head<2>();
      rotated.emplace_back(xy.x(), xy.y(), 0.f);
    }
    const SearchParameters parameters(options.linear_search_window(),
                                      options.angular_search_window(), rotated,
                                      grid->limits().resolution());
    const std::vector<DiscreteScan2D> discrete_scans = DiscretizeScans(
        grid->limits(), GenerateRotatedScans(rotated, parameters),
        Eigen::Translation2f(initial.translation().cast<float>()));
    std::vector<Candidate2D> candidates;
    for (int scan_index = 0; scan_index < parameters.num_scans; ++scan_index) {
      const LinearBounds& bounds = parameters.linear_bounds[scan_index];
      for (int x = bounds.min_x; x <= bounds.max_x; ++x) {
        for (int y = bounds.min_y; y <= bounds.max_y; ++y) {
          candidates.emplace_back(scan_index, x, y, parameters);
        }
      }
    }
    matcher.ScoreCandidates(*grid, discrete_scans, parameters, &candidates);
    const Candidate2D& best =
        *std::max_element(candidates.begin(), candidates.end());
    EXPECT_EQ(score, best.score);
    EXPECT_EQ(pose.translation().x(), initial.translation().x() + best.x);
    EXPECT_EQ(pose.translation().y(), initial.translation().y() + best.y);
    EXPECT_EQ(
        pose.rotation().angle(),
        common::Rigid2d({0., 0.}, initial.rotation().angle() + best.orientation)
            .rotation()
            .angle());
  }
}

TEST(RealTimeCorrelativeScanMatcher2DTest, ValidatesOptions) {
  auto options = Options();
  EXPECT_TRUE(ValidateRealTimeCorrelativeScanMatcherOptions(options).ok());
  options.set_rotation_delta_cost_weight(-1.);
  EXPECT_NE(
      ValidateRealTimeCorrelativeScanMatcherOptions(options).message().find(
          "rotation_delta_cost_weight"),
      std::string::npos);
}

}  // namespace
}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam
