#include "mapping/scan_matching/fast_correlative_scan_matcher_2d.h"

#include <algorithm>
#include <random>

#include "common/math.h"
#include "gtest/gtest.h"
#include "mapping/scan_matching/scan_matcher_test_util.h"
#include "mapping/testing/synthetic_room.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {
namespace {

proto::FastCorrelativeScanMatcherOptions2D Options(int depth) {
  proto::FastCorrelativeScanMatcherOptions2D options;
  options.set_linear_search_window(1.);
  options.set_angular_search_window(common::DegToRad(10.));
  options.set_branch_and_bound_depth(depth);
  return options;
}

TEST(PrecomputationGrid2DTest, IsTheMaximumOverTheWindow) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> probability(kMinProbability,
                                                    kMaxProbability);
  ProbabilityGrid grid(
      MapLimits(0.05, Eigen::Vector2d(1., 1.), CellLimits{13, 9}));
  for (int y = 0; y < 9; ++y) {
    for (int x = 0; x < 13; ++x) {
      if ((x + y) % 3 != 0) grid.SetProbability({x, y}, probability(rng));
    }
  }
  const PrecomputationGrid2D level0(grid, grid.limits().cell_limits());
  std::vector<PrecomputationGrid2D> levels = {level0};
  for (int i = 1; i < 5; ++i) levels.emplace_back(levels.back(), true);
  for (const PrecomputationGrid2D& level : levels) {
    const int width = level.width();
    for (int y = -20; y < 30; ++y) {
      for (int x = -20; x < 30; ++x) {
        int expected = 0;
        for (int dy = 0; dy < width; ++dy) {
          for (int dx = 0; dx < width; ++dx) {
            expected = std::max(expected, level0.GetValue({x + dx, y + dy}));
          }
        }
        ASSERT_EQ(level.GetValue({x, y}), expected)
            << "width " << width << " at " << x << ", " << y;
      }
    }
  }
  // Level 0 quantizes the probabilities.
  EXPECT_EQ(level0.GetValue({0, 0}), 0);  // unknown
  const float p = grid.GetProbability({1, 0});
  EXPECT_NEAR(PrecomputationGrid2D::ToScore(level0.GetValue({1, 0})), p,
              0.5f / 255.f * (kMaxProbability - kMinProbability) + 1e-6f);
}

// Sum() takes the unchecked path when the placed scan lies inside the stored
// cells and the checked one otherwise: both must equal the per-cell lookups.
TEST(PrecomputationGrid2DTest, SumEqualsCellByCellLookups) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> probability(kMinProbability,
                                                    kMaxProbability);
  ProbabilityGrid grid(
      MapLimits(0.05, Eigen::Vector2d(1., 1.), CellLimits{17, 11}));
  for (int y = 0; y < 11; ++y) {
    for (int x = 0; x < 17; ++x) {
      if ((x * y) % 4 != 1) grid.SetProbability({x, y}, probability(rng));
    }
  }
  std::vector<PrecomputationGrid2D> levels;
  levels.emplace_back(grid, grid.limits().cell_limits());
  for (int i = 1; i < 4; ++i) levels.emplace_back(levels.back(), true);
  const DiscreteScan2D scan = {{0, 0}, {3, 2}, {5, 9}, {-1, 4}, {8, 1}};
  Eigen::Array2i min_cell = scan.front();
  Eigen::Array2i max_cell = scan.front();
  for (const Eigen::Array2i& cell : scan) {
    min_cell = min_cell.min(cell);
    max_cell = max_cell.max(cell);
  }
  for (const PrecomputationGrid2D& level : levels) {
    for (int dy = -15; dy <= 15; ++dy) {
      for (int dx = -15; dx <= 25; ++dx) {
        const Eigen::Array2i offset(dx, dy);
        int expected = 0;
        for (const Eigen::Array2i& cell : scan) {
          expected += level.GetValue(cell + offset);
        }
        ASSERT_EQ(level.Sum(scan, min_cell, max_cell, offset), expected)
            << "width " << level.width() << " offset " << dx << ", " << dy;
      }
    }
  }
}

// Padded levels (as the matcher builds them) hold the same values as
// unpadded ones, share one stride, and SumOfFlatIndices equals Sum on both
// the unchecked and the checked path.
TEST(PrecomputationGrid2DTest, PaddedLevelsShareStrideAndValues) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> probability(kMinProbability,
                                                    kMaxProbability);
  ProbabilityGrid grid(
      MapLimits(0.05, Eigen::Vector2d(1., 1.), CellLimits{19, 12}));
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 19; ++x) {
      if ((x + 2 * y) % 5 != 0) grid.SetProbability({x, y}, probability(rng));
    }
  }
  constexpr int kDepth = 4;
  std::vector<PrecomputationGrid2D> plain;
  std::vector<PrecomputationGrid2D> padded;
  plain.emplace_back(grid, grid.limits().cell_limits());
  padded.emplace_back(grid, grid.limits().cell_limits(),
                      (1 << (kDepth - 1)) - 1);
  for (int i = 1; i < kDepth; ++i) {
    plain.emplace_back(plain.back(), true);
    padded.emplace_back(padded.back(), true);
  }
  const DiscreteScan2D scan = {{0, 0}, {3, 2},   {5, 9}, {-1, 4},
                               {8, 1}, {18, 11}, {12, 0}};
  Eigen::Array2i min_cell = scan.front();
  Eigen::Array2i max_cell = scan.front();
  for (const Eigen::Array2i& cell : scan) {
    min_cell = min_cell.min(cell);
    max_cell = max_cell.max(cell);
  }
  std::vector<int> flat_indices;
  for (const Eigen::Array2i& cell : scan) {
    flat_indices.push_back(padded.front().FlatIndex(cell));
  }
  for (int level = 0; level < kDepth; ++level) {
    EXPECT_EQ(padded[level].stride(), padded.front().stride());
    for (int y = -20; y < 30; ++y) {
      for (int x = -20; x < 30; ++x) {
        ASSERT_EQ(padded[level].GetValue({x, y}), plain[level].GetValue({x, y}))
            << "level " << level << " at " << x << ", " << y;
      }
    }
    for (int dy = -15; dy <= 15; ++dy) {
      for (int dx = -25; dx <= 25; ++dx) {
        const Eigen::Array2i offset(dx, dy);
        ASSERT_EQ(padded[level].SumOfFlatIndices(scan, flat_indices, min_cell,
                                                 max_cell, offset),
                  plain[level].Sum(scan, min_cell, max_cell, offset))
            << "level " << level << " offset " << dx << ", " << dy;
      }
    }
  }
}

class FastCorrelativeScanMatcher2DTest : public ::testing::Test {
 protected:
  FastCorrelativeScanMatcher2DTest()
      : room_(testing::RoomWithLShapedObstacle()),
        grid_(testing::MakeRoomGrid(room_, testing::DefaultScanPoses(), 0.05)) {
  }

  const std::vector<testing::Segment> room_;
  const std::unique_ptr<ProbabilityGrid> grid_;
};

TEST_F(FastCorrelativeScanMatcher2DTest, RecoversKnownOffset) {
  const FastCorrelativeScanMatcher2D matcher(*grid_, Options(6));
  const common::Rigid2d true_pose({5., 3.}, 0.3);
  const sensor::PointCloud scan = testing::ScanFrom(room_, true_pose);
  const common::Rigid2d initial(
      true_pose.translation() + Eigen::Vector2d(0.1, -0.05),
      true_pose.rotation().angle() + common::DegToRad(2.));
  float score = 0.f;
  common::Rigid2d pose;
  ASSERT_TRUE(matcher.Match(initial, scan, 0.5f, &score, &pose));
  ExpectNearPose(true_pose, pose, 0.05, common::DegToRad(0.5));
  EXPECT_GT(score, 0.5f);
  // A min_score above the best score: no match.
  float unused_score;
  common::Rigid2d unused_pose;
  EXPECT_FALSE(
      matcher.Match(initial, scan, score, &unused_score, &unused_pose));
}

TEST_F(FastCorrelativeScanMatcher2DTest, SameOptimumAsExhaustiveSearch) {
  // Depth 1 scores every candidate on the finest grid: an exhaustive search.
  const FastCorrelativeScanMatcher2D exhaustive(*grid_, Options(1));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> offset(-0.4, 0.4);
  std::uniform_real_distribution<double> angle(-0.15, 0.15);
  for (const int depth : {3, 5, 7}) {
    const FastCorrelativeScanMatcher2D fast(*grid_, Options(depth));
    for (int trial = 0; trial < 3; ++trial) {
      const common::Rigid2d true_pose({4. + offset(rng), 3. + offset(rng)},
                                      angle(rng) * 10.);
      // A sparse scan with noise so that scores differ between candidates.
      sensor::PointCloud scan = testing::ScanFrom(room_, true_pose, 90);
      std::normal_distribution<float> noise(0.f, 0.03f);
      for (Eigen::Vector3f& point : scan) {
        point.x() += noise(rng);
        point.y() += noise(rng);
      }
      const common::Rigid2d initial(
          true_pose.translation() + Eigen::Vector2d(offset(rng), offset(rng)),
          true_pose.rotation().angle() + angle(rng));
      float exhaustive_score = 0.f;
      float fast_score = 0.f;
      common::Rigid2d exhaustive_pose;
      common::Rigid2d fast_pose;
      ASSERT_TRUE(exhaustive.Match(initial, scan, 0.f, &exhaustive_score,
                                   &exhaustive_pose));
      ASSERT_TRUE(fast.Match(initial, scan, 0.f, &fast_score, &fast_pose));
      EXPECT_FLOAT_EQ(fast_score, exhaustive_score) << "depth " << depth;
      ExpectNearPose(exhaustive_pose, fast_pose, 1e-6, 1e-9);
      ExpectNearPose(true_pose, fast_pose, 0.08, common::DegToRad(1.));
    }
  }
}

TEST_F(FastCorrelativeScanMatcher2DTest, MatchFullSubmapFindsLargeRotation) {
  const FastCorrelativeScanMatcher2D matcher(*grid_, Options(7));
  const common::Rigid2d true_pose({7.2, 4.5}, common::DegToRad(150.));
  const sensor::PointCloud scan = testing::ScanFrom(room_, true_pose);
  float score = 0.f;
  common::Rigid2d pose;
  ASSERT_TRUE(matcher.MatchFullSubmap(scan, 0.5f, &score, &pose));
  ExpectNearPose(true_pose, pose, 0.05, common::DegToRad(0.5));
  EXPECT_GT(score, 0.5f);
}

TEST(FastCorrelativeScanMatcher2DOptionsTest, ValidatesOptions) {
  auto options = Options(7);
  EXPECT_TRUE(ValidateFastCorrelativeScanMatcherOptions(options).ok());
  options.set_branch_and_bound_depth(0);
  EXPECT_NE(ValidateFastCorrelativeScanMatcherOptions(options).message().find(
                "branch_and_bound_depth"),
            std::string::npos);
}

}  // namespace
}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam
