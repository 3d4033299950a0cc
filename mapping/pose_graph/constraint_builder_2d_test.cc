#include "mapping/pose_graph/constraint_builder_2d.h"

#include <memory>
#include <vector>

#include "common/math.h"
#include "common/thread_pool.h"
#include "gtest/gtest.h"
#include "mapping/pose_graph/pose_graph_options_for_testing.h"
#include "mapping/pose_graph/synthetic_room_for_testing.h"
#include "mapping/submap_2d.h"

namespace thermal_slam {
namespace mapping {
namespace {

using common::Rigid2d;

std::shared_ptr<const TrajectoryNode::Data> MakeNode(
    const sensor::PointCloud& scan) {
  auto node = std::make_shared<TrajectoryNode::Data>();
  node->filtered_gravity_aligned_point_cloud = scan;
  return node;
}

class ConstraintBuilder2DTest : public ::testing::Test {
 protected:
  ConstraintBuilder2DTest()
      : walls_(testing::SyntheticRoom()),
        drive_(testing::LoopDrive(0.2, 1.)),
        options_(testing::ShippedPoseGraphOptions().constraint_builder()) {
    options_.set_sampling_ratio(1.);
    // Two finished submaps, of the first 20 and the next 20 scans.
    proto::SubmapsOptions submaps_options = testing::ShippedSubmapsOptions();
    submaps_options.set_num_range_data(10);
    ActiveSubmaps2D active(submaps_options);
    for (int i = 0; i < 50 && static_cast<int>(finished_.size()) < 2; ++i) {
      for (const auto& submap : active.InsertRangeData(testing::ToRangeData(
               testing::SimulateScan(walls_, drive_[i], i), drive_[i]))) {
        if (submap->insertion_finished()) finished_.push_back(submap);
      }
    }
    CHECK_EQ(finished_.size(), 2u);
  }

  // The node's pose in the frame of 'submap'.
  static Rigid2d InSubmap(const Submap2D& submap, const Rigid2d& pose) {
    return submap.local_pose().ToRigid2().inverse() * pose;
  }

  static void ExpectNear(const Rigid2d& actual, const Rigid2d& expected,
                         double translation, double degrees) {
    EXPECT_LT((actual.translation() - expected.translation()).norm(),
              translation)
        << actual << " vs " << expected;
    EXPECT_LT(std::abs(common::NormalizeAngleDifference(
                  actual.rotation().angle() - expected.rotation().angle())),
              common::DegToRad(degrees))
        << actual << " vs " << expected;
  }

  const std::vector<testing::Segment> walls_;
  const std::vector<Rigid2d> drive_;
  proto::ConstraintBuilderOptions options_;
  std::vector<std::shared_ptr<const Submap2D>> finished_;
};

TEST_F(ConstraintBuilder2DTest, LocalSearchFindsKnownOffset) {
  common::ThreadPool pool(1);
  ConstraintBuilder2D builder(options_, &pool);
  // A viewpoint the submap was not built from.
  const Rigid2d truth = drive_[8] * Rigid2d({0.2, 0.4}, common::DegToRad(25.));
  // The guess is off, inside the shipped 1 m, 5 degree window.
  const Rigid2d estimate = truth * Rigid2d({0.5, -0.3}, common::DegToRad(4.));
  builder.MaybeAddConstraint(
      {0, 0}, finished_[0], {0, 7},
      MakeNode(testing::SimulateScan(walls_, truth, 1000)),
      InSubmap(*finished_[0], estimate));
  const std::vector<Constraint> constraints = builder.WaitForAllComputations();
  ASSERT_EQ(constraints.size(), 1u);
  const Constraint& c = constraints[0];
  EXPECT_EQ(c.submap_id, (SubmapId{0, 0}));
  EXPECT_EQ(c.node_id, (NodeId{0, 7}));
  EXPECT_EQ(c.tag, Constraint::INTER_SUBMAP);
  EXPECT_EQ(c.pose.translation_weight,
            options_.loop_closure_translation_weight());
  ExpectNear(c.pose.zbar_ij.ToRigid2(), InSubmap(*finished_[0], truth), 0.02,
             0.3);
  EXPECT_EQ(builder.statistics().local_searches, 1);
  EXPECT_EQ(builder.statistics().local_matches, 1);
  // Nothing left for the next call.
  EXPECT_TRUE(builder.WaitForAllComputations().empty());
}

TEST_F(ConstraintBuilder2DTest, GlobalSearchFindsThePoseWithoutAGuess) {
  common::ThreadPool pool(1);
  ConstraintBuilder2D builder(options_, &pool);
  const Rigid2d truth =
      drive_[30] * Rigid2d({-0.1, 0.3}, common::DegToRad(-40.));
  builder.AddGlobalConstraintSearch(
      {0, 1}, finished_[1], {1, 3},
      MakeNode(testing::SimulateScan(walls_, truth, 1000)));
  const std::vector<Constraint> constraints = builder.WaitForAllComputations();
  ASSERT_EQ(constraints.size(), 1u);
  // Within half a cell (0.05 m) and 0.3 degrees.
  ExpectNear(constraints[0].pose.zbar_ij.ToRigid2(),
             InSubmap(*finished_[1], truth), 0.025, 0.3);
  EXPECT_EQ(builder.statistics().global_matches, 1);
}

TEST_F(ConstraintBuilder2DTest, RejectsScansFromElsewhere) {
  common::ThreadPool pool(1);
  ConstraintBuilder2D builder(options_, &pool);
  // A scan of a different, bare 20 m x 3 m corridor.
  const std::vector<testing::Segment> corridor = {{{-10., -1.5}, {10., -1.5}},
                                                  {{10., -1.5}, {10., 1.5}},
                                                  {{10., 1.5}, {-10., 1.5}},
                                                  {{-10., 1.5}, {-10., -1.5}}};
  const auto node =
      MakeNode(testing::SimulateScan(corridor, Rigid2d::Identity()));
  builder.MaybeAddConstraint({0, 0}, finished_[0], {0, 1}, node,
                             InSubmap(*finished_[0], drive_[5]));
  builder.AddGlobalConstraintSearch({0, 0}, finished_[0], {0, 2}, node);
  EXPECT_TRUE(builder.WaitForAllComputations().empty());
  EXPECT_EQ(builder.statistics().local_searches, 1);
  EXPECT_EQ(builder.statistics().global_searches, 1);
}

TEST_F(ConstraintBuilder2DTest, SamplesAndSkipsDistantPairs) {
  options_.set_sampling_ratio(0.5);
  common::ThreadPool pool(0);
  ConstraintBuilder2D builder(options_, &pool);
  const auto node = MakeNode(testing::SimulateScan(walls_, drive_[10]));
  // Too far for a local search: not even tried.
  builder.MaybeAddConstraint(
      {0, 0}, finished_[0], {0, 0}, node,
      Rigid2d({options_.max_constraint_distance() + 0.1, 0.}, 0.));
  EXPECT_EQ(builder.statistics().local_searches, 0);
  for (int i = 0; i < 6; ++i) {
    builder.MaybeAddConstraint({0, 0}, finished_[0], {0, i}, node,
                               InSubmap(*finished_[0], drive_[10]));
  }
  EXPECT_EQ(builder.statistics().local_searches, 3);
  EXPECT_EQ(builder.WaitForAllComputations().size(), 3u);
  EXPECT_EQ(builder.num_cached_matchers(), 1);
  builder.DeleteScanMatcher({0, 0});
  EXPECT_EQ(builder.num_cached_matchers(), 0);
}

TEST_F(ConstraintBuilder2DTest, FreedMatchersKeepSamplingAndResults) {
  // Two builders see the same searches; one frees its matchers in between.
  options_.set_sampling_ratio(0.5);
  common::ThreadPool pool(0);
  ConstraintBuilder2D kept(options_, &pool);
  ConstraintBuilder2D freed(options_, &pool);
  const auto node = MakeNode(testing::SimulateScan(walls_, drive_[10]));
  const Rigid2d guess = InSubmap(*finished_[0], drive_[10]);
  std::vector<Constraint> from_kept;
  std::vector<Constraint> from_freed;
  for (int round = 0; round < 2; ++round) {
    for (int i = 0; i < 3; ++i) {
      const NodeId id{0, 3 * round + i};
      kept.MaybeAddConstraint({0, 0}, finished_[0], id, node, guess);
      freed.MaybeAddConstraint({0, 0}, finished_[0], id, node, guess);
    }
    for (const Constraint& c : kept.WaitForAllComputations()) {
      from_kept.push_back(c);
    }
    for (const Constraint& c : freed.WaitForAllComputations()) {
      from_freed.push_back(c);
    }
    EXPECT_EQ(freed.num_cached_matchers(), 1);
    freed.FreeCachedMatchers();
    EXPECT_EQ(freed.num_cached_matchers(), 0);
  }
  // Sampling went on where it was: 3 of the 6 pulses searched, as without
  // freeing.
  EXPECT_EQ(freed.statistics().local_searches, 3);
  EXPECT_EQ(kept.statistics().local_searches, 3);
  ASSERT_EQ(from_freed.size(), from_kept.size());
  ASSERT_FALSE(from_kept.empty());
  for (size_t i = 0; i < from_kept.size(); ++i) {
    EXPECT_EQ(from_freed[i].node_id, from_kept[i].node_id);
    EXPECT_EQ(from_freed[i].pose.zbar_ij.translation(),
              from_kept[i].pose.zbar_ij.translation());
    EXPECT_EQ(from_freed[i].pose.zbar_ij.rotation().coeffs(),
              from_kept[i].pose.zbar_ij.rotation().coeffs());
  }
}

// Between two long parallel walls nothing fixes a match along them: with
// min_translation_curvature the corridor match is rejected and counted, the
// room match (walls across every direction) is kept.
TEST_F(ConstraintBuilder2DTest, RejectsMatchesAlongParallelWalls) {
  const std::vector<testing::Segment> corridor = {{{-20., -1.}, {20., -1.}},
                                                  {{-20., 1.}, {20., 1.}}};
  proto::SubmapsOptions submaps_options = testing::ShippedSubmapsOptions();
  submaps_options.set_num_range_data(10);
  ActiveSubmaps2D active(submaps_options);
  std::shared_ptr<const Submap2D> corridor_submap;
  for (int i = 0; i < 30 && corridor_submap == nullptr; ++i) {
    const Rigid2d pose({0.2 * i, 0.}, 0.);
    for (const auto& submap : active.InsertRangeData(testing::ToRangeData(
             testing::SimulateScan(corridor, pose, i), pose))) {
      if (submap->insertion_finished()) corridor_submap = submap;
    }
  }
  ASSERT_NE(corridor_submap, nullptr);
  options_.set_min_translation_curvature(20.);
  common::ThreadPool pool(0);
  ConstraintBuilder2D builder(options_, &pool);
  const Rigid2d in_corridor({1., 0.1}, 0.);
  builder.MaybeAddConstraint(
      {0, 0}, corridor_submap, {0, 0},
      MakeNode(testing::SimulateScan(corridor, in_corridor, 500)),
      InSubmap(*corridor_submap, in_corridor));
  EXPECT_TRUE(builder.WaitForAllComputations().empty());
  EXPECT_EQ(builder.statistics().degenerate_matches, 1);
  EXPECT_EQ(builder.statistics().local_matches, 0);

  const Rigid2d in_room = drive_[8] * Rigid2d({0.2, 0.3}, 0.);
  builder.MaybeAddConstraint(
      {0, 1}, finished_[0], {0, 1},
      MakeNode(testing::SimulateScan(walls_, in_room, 501)),
      InSubmap(*finished_[0], in_room));
  const std::vector<Constraint> constraints = builder.WaitForAllComputations();
  ASSERT_EQ(constraints.size(), 1u);
  ExpectNear(constraints[0].pose.zbar_ij.ToRigid2(),
             InSubmap(*finished_[0], in_room), 0.05, 1.);
  EXPECT_EQ(builder.statistics().degenerate_matches, 1);
}

// Many searches on 1 and 2 threads give the same constraints, in the same
// order, every time.
TEST_F(ConstraintBuilder2DTest, DeterministicForAFixedThreadCount) {
  const auto run = [this](int num_threads) {
    common::ThreadPool pool(num_threads);
    ConstraintBuilder2D builder(options_, &pool);
    // Scheduled in an order different from the result order.
    for (int i = 24; i >= 0; i -= 3) {
      const Rigid2d truth = drive_[i] * Rigid2d({0.1, -0.2}, 0.2);
      const auto node = MakeNode(testing::SimulateScan(walls_, truth, 1000));
      for (int s = 1; s >= 0; --s) {
        builder.MaybeAddConstraint(
            {0, s}, finished_[s], {0, i}, node,
            InSubmap(*finished_[s], truth * Rigid2d({0.3, 0.2}, -0.05)));
      }
    }
    return builder.WaitForAllComputations();
  };
  const std::vector<Constraint> one = run(1);
  const std::vector<Constraint> two = run(2);
  const std::vector<Constraint> two_again = run(2);
  EXPECT_GE(one.size(), 12u);  // most pairs overlap
  for (const std::vector<Constraint>* other : {&two, &two_again}) {
    ASSERT_EQ(other->size(), one.size());
    for (size_t k = 0; k < one.size(); ++k) {
      EXPECT_EQ((*other)[k].submap_id, one[k].submap_id);
      EXPECT_EQ((*other)[k].node_id, one[k].node_id);
      EXPECT_EQ((*other)[k].pose.zbar_ij.translation(),
                one[k].pose.zbar_ij.translation());
      EXPECT_EQ((*other)[k].pose.zbar_ij.rotation().coeffs(),
                one[k].pose.zbar_ij.rotation().coeffs());
    }
  }
  for (size_t k = 1; k < one.size(); ++k) {
    EXPECT_TRUE(ConstraintOrder(one[k - 1], one[k]));
  }
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
