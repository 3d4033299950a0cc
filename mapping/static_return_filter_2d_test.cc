#include "mapping/static_return_filter_2d.h"

#include <cmath>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace mapping {
namespace {

proto::StaticReturnFilterOptions Options() {
  proto::StaticReturnFilterOptions options;
  options.set_enabled(true);
  options.set_use_for_matching(true);
  options.set_use_for_insertion(true);
  options.set_match_radius(0.1);
  options.set_min_baseline(0.5);
  options.set_min_confirming_nodes(1);
  options.set_max_history_travel(5.);
  options.set_max_history_nodes(200);
  return options;
}

// A robot driving along +x past a static wall at y = 2 while its tilted laser
// plane meets the floor 3 m ahead along a line x = robot + 3 (a moving return).
sensor::PointCloud Scan(const float robot_x) {
  sensor::PointCloud points;
  for (float x = robot_x - 2.f; x <= robot_x + 2.f; x += 0.05f) {
    points.emplace_back(x, 2.f, 0.f);  // the wall
  }
  for (float y = -1.f; y <= 1.f; y += 0.05f) {
    points.emplace_back(robot_x + 3.f, y, 0.f);  // the floor ahead
  }
  return points;
}

// Confirms 'scan' (local frame) seen from 'origin', then remembers it.
sensor::PointCloud ConfirmAndRemember(StaticReturnFilter2D* filter,
                                      const Eigen::Vector2f& origin,
                                      const sensor::PointCloud& scan) {
  const sensor::PointCloud scan_from_origin = sensor::TransformPointCloud(
      scan, common::Rigid3f::Translation(
                Eigen::Vector3f(-origin.x(), -origin.y(), 0.f)));
  const std::vector<int> confirmed = filter->ConfirmedIndices(
      common::Rigid2d::Translation(origin.cast<double>()), scan_from_origin);
  filter->Remember(origin, scan);
  sensor::PointCloud kept;
  for (const int i : confirmed) kept.push_back(scan[i]);
  return kept;
}

int CountNearX(const sensor::PointCloud& points, const float x) {
  int count = 0;
  for (const Eigen::Vector3f& point : points) {
    if (std::abs(point.x() - x) < 1e-3f && std::abs(point.y()) <= 1.f) ++count;
  }
  return count;
}

TEST(StaticReturnFilter2DTest, DropsReturnsThatMoveWithTheRobot) {
  StaticReturnFilter2D filter(Options());
  // Nodes every 0.2 m.
  for (int i = 0; i < 20; ++i) {
    const float robot_x = 0.2f * i;
    const sensor::PointCloud scan = Scan(robot_x);
    const sensor::PointCloud kept =
        ConfirmAndRemember(&filter, Eigen::Vector2f(robot_x, 0.f), scan);
    if (robot_x < 0.5f - 1e-4f) {
      // Nothing remembered from 0.5 m away yet: all kept.
      EXPECT_EQ(kept.size(), scan.size()) << "node " << i;
      continue;
    }
    // The floor line is never where an earlier node's floor line was.
    EXPECT_EQ(CountNearX(kept, robot_x + 3.f), 0) << "node " << i;
    // The part of the wall that a node 0.5 m back also saw is kept.
    int wall_kept = 0;
    for (const Eigen::Vector3f& point : kept) {
      if (point.y() == 2.f) ++wall_kept;
    }
    EXPECT_GE(wall_kept, 60) << "node " << i;
  }
}

TEST(StaticReturnFilter2DTest, NeedsTheRequiredNumberOfConfirmingNodes) {
  proto::StaticReturnFilterOptions options = Options();
  options.set_min_confirming_nodes(2);
  StaticReturnFilter2D filter(options);
  const sensor::PointCloud post = {Eigen::Vector3f(5.f, 0.f, 0.f)};
  ConfirmAndRemember(&filter, Eigen::Vector2f(0.f, 0.f),
                     post);  // nothing to judge by yet
  // One far node saw the post: not enough.
  EXPECT_TRUE(
      ConfirmAndRemember(&filter, Eigen::Vector2f(1.f, 0.f), post).empty());
  // Two far nodes (0 and 1 m) saw it from 2 m.
  EXPECT_EQ(ConfirmAndRemember(&filter, Eigen::Vector2f(2.f, 0.f), post).size(),
            1u);
}

TEST(StaticReturnFilter2DTest, ForgetsNodesBeyondTheHistory) {
  proto::StaticReturnFilterOptions options = Options();
  options.set_max_history_travel(1.);
  StaticReturnFilter2D filter(options);
  const sensor::PointCloud post = {Eigen::Vector3f(5.f, 0.f, 0.f)};
  const sensor::PointCloud elsewhere = {Eigen::Vector3f(-5.f, 0.f, 0.f)};
  ConfirmAndRemember(&filter, Eigen::Vector2f(0.f, 0.f), post);
  ConfirmAndRemember(&filter, Eigen::Vector2f(0.8f, 0.f), elsewhere);
  ConfirmAndRemember(&filter, Eigen::Vector2f(1.6f, 0.f), elsewhere);
  // The node at 0 that saw the post is 1.6 m of travel back: forgotten.
  EXPECT_TRUE(
      ConfirmAndRemember(&filter, Eigen::Vector2f(2.4f, 0.f), post).empty());
}

TEST(StaticReturnFilter2DTest, ReturnsPointsInTheirOwnFrame) {
  StaticReturnFilter2D filter(Options());
  filter.Remember(Eigen::Vector2f(0.f, 0.f), {Eigen::Vector3f(5.f, 1.f, 0.f)});
  // Seen from (1, 0) rotated by 90 degrees, the post is at (1, -4).
  const std::vector<int> confirmed = filter.ConfirmedIndices(
      common::Rigid2d(Eigen::Vector2d(1., 0.), M_PI / 2.),
      {Eigen::Vector3f(4.f, 0.f, 0.f), Eigen::Vector3f(1.f, -4.f, 0.f),
       Eigen::Vector3f(NAN, 0.f, 0.f)});
  EXPECT_EQ(confirmed, std::vector<int>{1});
}

// Cells in every quadrant are distinct (the cell key packs signed indices;
// UBSan found a left shift of a negative index).
TEST(StaticReturnFilter2DTest, NegativeCoordinatesAreCellsLikeAnyOther) {
  StaticReturnFilter2D filter(Options());
  filter.Remember(Eigen::Vector2f(0.f, 0.f),
                  {Eigen::Vector3f(-5.f, -3.f, 0.f)});
  const std::vector<int> confirmed = filter.ConfirmedIndices(
      common::Rigid2d::Translation(Eigen::Vector2d(1., 0.)),
      {Eigen::Vector3f(5.f, 3.f, 0.f), Eigen::Vector3f(-6.f, -3.f, 0.f),
       Eigen::Vector3f(-6.f, 3.f, 0.f), Eigen::Vector3f(4.f, -3.f, 0.f),
       Eigen::Vector3f(-4.f, -5.f, 0.f)});
  EXPECT_EQ(confirmed, std::vector<int>{1});
}

// A low return (which may be the floor) counts only where a node saw a return
// that was not low: a post's foot is kept, a floor line is not, however often
// it was hit.
TEST(StaticReturnFilter2DTest, LowReturnsNeedAHigherReturnInTheirPlace) {
  StaticReturnFilter2D filter(Options());
  const sensor::PointCloud post = {Eigen::Vector3f(5.f, 0.f, 0.f)};
  const sensor::PointCloud floor_line = {Eigen::Vector3f(8.f, 1.f, 0.f)};
  const common::Rigid2d at_3({3., 0.}, 0.);
  const auto post_from_3 = sensor::TransformPointCloud(
      post, common::Rigid3f::Translation(Eigen::Vector3f(-3.f, 0.f, 0.f)));
  // Nothing remembered: nothing stands on a structure.
  EXPECT_TRUE(filter.OnStructureIndices(at_3, post_from_3).empty());
  // From the origin the post was hit high, the floor line low.
  sensor::PointCloud seen = post;
  seen.push_back(floor_line[0]);
  filter.Remember(Eigen::Vector2f::Zero(), seen, {0, 1});
  const sensor::PointCloud both_from_3 = {Eigen::Vector3f(2.f, 0.f, 0.f),
                                          Eigen::Vector3f(5.f, 1.f, 0.f),
                                          Eigen::Vector3f(6.f, 1.f, 0.f)};
  EXPECT_EQ(filter.OnStructureIndices(at_3, both_from_3),
            std::vector<int>({0}));
  // Both still confirm as returns seen from elsewhere.
  EXPECT_EQ(filter.ConfirmedIndices(at_3, both_from_3),
            std::vector<int>({0, 1}));
  // Too near the node that saw them: nothing can be judged.
  EXPECT_TRUE(filter
                  .OnStructureIndices(common::Rigid2d({0.2, 0.}, 0.),
                                      {Eigen::Vector3f(4.8f, 0.f, 0.f)})
                  .empty());
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
