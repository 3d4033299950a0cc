#include "mapping/scan_matching/scan_to_scans_matcher_2d.h"

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "common/math.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "mapping/scan_matching/scan_matcher_test_util.h"
#include "mapping/testing/synthetic_room.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {
namespace {

proto::ScanToScansMatcherOptions2D Options() {
  proto::ScanToScansMatcherOptions2D options;
  options.set_num_reference_scans(3);
  options.set_resolution(0.05);
  options.set_likelihood_sigma(0.1);
  options.set_linear_search_window(2.);
  options.set_angular_search_window(common::DegToRad(90.));
  options.set_linear_search_step(0.1);
  options.set_angular_search_step(common::DegToRad(1.));
  options.set_num_refined_candidates(30);
  options.set_min_refinement_step(0.005);
  options.set_trigger_score(0.7);
  options.set_min_score_gain(0.05);
  options.set_max_range(50.);
  return options;
}

// The reference scan's returns in the local (world) frame.
sensor::PointCloud ReturnsFrom(const std::vector<testing::Segment>& room,
                               const common::Rigid2d& pose) {
  return testing::RangeDataFrom(room, pose).returns;
}

// 'points' moved 100 m along x: the same room somewhere else.
sensor::PointCloud ShiftedInX(sensor::PointCloud points) {
  for (Eigen::Vector3f& point : points) point.x() += 100.f;
  return points;
}

// The room seen from 'pose', and the same room 100 m away (it shares no point
// with the first) seen from 'far_away'; 'scan' is a scan of the first.
struct TwoPlaces {
  std::vector<testing::Segment> room = testing::RoomWithLShapedObstacle();
  common::Rigid2d pose = common::Rigid2d({3., 3.}, 0.2);
  common::Rigid2d far_away = common::Rigid2d({103., 3.}, 0.2);
  sensor::PointCloud returns = ReturnsFrom(room, pose);
  sensor::PointCloud far_returns = ShiftedInX(returns);
  sensor::PointCloud scan = testing::ScanFrom(room, pose);
};

// Options whose field, around either place, covers both.
proto::ScanToScansMatcherOptions2D ReachingBothPlaces() {
  proto::ScanToScansMatcherOptions2D options = Options();
  options.set_max_range(150.);
  return options;
}

TEST(ScanToScansMatcher2DTest, FindsAStepFarFromTheLastPose) {
  const auto room = testing::RoomWithLShapedObstacle();
  const common::Rigid2d reference_pose({3., 3.}, 0.2);
  ScanToScansMatcher2D matcher(Options());
  matcher.AddReferenceScan(reference_pose, ReturnsFrom(room, reference_pose));
  // 1.4 m and 50 degrees away: far outside local SLAM's 0.1 m window.
  const common::Rigid2d true_pose({4.2, 3.7}, 0.2 + common::DegToRad(50.));
  common::Rigid2d pose;
  const double score =
      matcher.Match(testing::ScanFrom(room, true_pose, 180), &pose);
  // The field is looked up by cell: the pose is found to within a cell.
  ExpectNearPose(true_pose, pose, 0.06, common::DegToRad(0.5));
  EXPECT_GT(score, 0.8);
  EXPECT_LE(score, 1.);
}

TEST(ScanToScansMatcher2DTest, ScoresTheTruePoseHighAndAShiftedOneLow) {
  const auto room = testing::RoomWithLShapedObstacle();
  const common::Rigid2d pose({3., 3.}, 0.2);
  ScanToScansMatcher2D matcher(Options());
  matcher.AddReferenceScan(pose, ReturnsFrom(room, pose));
  const sensor::PointCloud scan = testing::ScanFrom(room, pose);
  EXPECT_GT(matcher.Score(pose, scan), 0.9);
  const common::Rigid2d shifted({3.4, 3.4}, 0.2 + common::DegToRad(10.));
  EXPECT_LT(matcher.Score(shifted, scan), 0.3);
}

TEST(ScanToScansMatcher2DTest, KeepsOnlyTheLastReferences) {
  const TwoPlaces places;
  proto::ScanToScansMatcherOptions2D options = ReachingBothPlaces();
  options.set_num_reference_scans(2);
  ScanToScansMatcher2D two(options);
  two.AddReferenceScan(places.pose, places.returns);
  two.AddReferenceScan(places.far_away, places.far_returns);
  EXPECT_GT(two.Score(places.pose, places.scan), 0.9);
  EXPECT_GT(two.Score(places.far_away, places.scan), 0.9);

  options.set_num_reference_scans(1);
  ScanToScansMatcher2D one(options);
  one.AddReferenceScan(places.pose, places.returns);
  one.AddReferenceScan(places.far_away, places.far_returns);
  EXPECT_LT(one.Score(places.pose, places.scan), 0.01);
  EXPECT_GT(one.Score(places.far_away, places.scan), 0.9);
}

// The fallback references are older scans kept beyond num_reference_scans:
// UseFallbackReferences scores against them too, until the next reference.
TEST(ScanToScansMatcher2DTest, FallbackReferencesReachFurtherBack) {
  const TwoPlaces places;
  proto::ScanToScansMatcherOptions2D options = ReachingBothPlaces();
  options.set_num_reference_scans(1);
  options.set_num_fallback_reference_scans(2);
  ScanToScansMatcher2D matcher(options);
  matcher.AddReferenceScan(places.pose, places.returns);
  // Nothing older to fall back on.
  EXPECT_FALSE(matcher.UseFallbackReferences());
  matcher.AddReferenceScan(places.far_away, places.far_returns);
  EXPECT_LT(matcher.Score(places.pose, places.scan), 0.01);
  EXPECT_TRUE(matcher.UseFallbackReferences());
  EXPECT_GT(matcher.Score(places.pose, places.scan), 0.9);
  EXPECT_GT(matcher.Score(places.far_away, places.scan), 0.9);
  EXPECT_FALSE(matcher.UseFallbackReferences());  // already in use
  // A new reference: back to the newest one alone; the oldest one is dropped.
  matcher.AddReferenceScan(places.far_away, places.far_returns);
  EXPECT_LT(matcher.Score(places.pose, places.scan), 0.01);
  EXPECT_TRUE(matcher.UseFallbackReferences());
  EXPECT_LT(matcher.Score(places.pose, places.scan), 0.01);
  EXPECT_GT(matcher.Score(places.far_away, places.scan), 0.9);
}

TEST(ScanToScansMatcher2DTest, FieldCoversOnlyWhatTheWindowCanReach) {
  const TwoPlaces places;
  // max_range 50 m + window 2 m around the newest reference (x = 103 m): the
  // room at x <= 10 m is kept as a reference but lies outside the field.
  ScanToScansMatcher2D matcher(Options());
  matcher.AddReferenceScan(places.pose, places.returns);
  matcher.AddReferenceScan(places.far_away, places.far_returns);
  EXPECT_LT(matcher.Score(places.pose, places.scan), 0.01);
  EXPECT_GT(matcher.Score(places.far_away, places.scan), 0.9);
}

// A square room seen from its centre looks the same turned by 90 degrees:
// the true turn and the turn 90 degrees more score the same, and the weight
// decides for the smaller one.
TEST(ScanToScansMatcher2DTest, MotionWeightPicksTheSmallerOfEquallyGoodTurns) {
  const std::vector<testing::Segment> square = {{{0., 0.}, {8., 0.}},
                                                {{8., 0.}, {8., 8.}},
                                                {{8., 8.}, {0., 8.}},
                                                {{0., 8.}, {0., 0.}}};
  const common::Rigid2d center({4., 4.}, 0.);
  proto::ScanToScansMatcherOptions2D options = Options();
  options.set_rotation_delta_cost_weight(0.1);
  ScanToScansMatcher2D matcher(options);
  matcher.AddReferenceScan(center, ReturnsFrom(square, center));
  EXPECT_DOUBLE_EQ(matcher.MotionWeight(center), 1.);
  EXPECT_NEAR(matcher.MotionWeight(common::Rigid2d({4., 4.}, common::kPi / 2.)),
              std::exp(-0.1 * common::Pow2(common::kPi / 2.)), 1e-12);
  const common::Rigid2d true_pose({4., 4.}, common::DegToRad(10.));
  const common::Rigid2d turned_further({4., 4.}, common::DegToRad(100.));
  const sensor::PointCloud scan = testing::ScanFrom(square, true_pose);
  EXPECT_NEAR(matcher.Score(true_pose, scan),
              matcher.Score(turned_further, scan), 0.01);
  common::Rigid2d pose;
  matcher.Match(scan, &pose);
  // Not -80, 100 or 190 degrees; the weight pulls it slightly towards 0.
  ExpectNearPose(true_pose, pose, 0.06, common::DegToRad(1.));
}

// 30 returns 1 m away that the reference did not see (clutter) and 5 at 10 m
// that it did: by the beams the scan fits 5 / 35 of its wall's fit, by range
// 50 / 80.
TEST(ScanToScansMatcher2DTest, RangeWeightsLetFarWallsOutvoteNearClutter) {
  sensor::PointCloud wall;
  for (int i = 0; i < 5; ++i) wall.emplace_back(10.f, 0.1f * i, 0.f);
  sensor::PointCloud scan = wall;
  for (int i = 0; i < 30; ++i) {
    const double angle = common::DegToRad(180. + 3. * i);
    scan.emplace_back(std::cos(angle), std::sin(angle), 0.f);
  }
  const common::Rigid2d origin = common::Rigid2d::Identity();
  proto::ScanToScansMatcherOptions2D options = Options();
  ScanToScansMatcher2D by_beams(options);
  by_beams.AddReferenceScan(origin, wall);
  // The field is sampled at cell centres: the wall fits not quite 1.
  const double wall_fit = by_beams.Score(origin, wall);
  EXPECT_GT(wall_fit, 0.9);
  EXPECT_NEAR(by_beams.Score(origin, scan), wall_fit * 5. / 35., 1e-3);
  options.set_point_weight_max_range(20.);
  ScanToScansMatcher2D by_range(options);
  by_range.AddReferenceScan(origin, wall);
  EXPECT_NEAR(by_range.Score(origin, scan), wall_fit * 50. / 80., 1e-3);
  // Capped at 2 m, the wall's points weigh 2 each: 10 / 40.
  options.set_point_weight_max_range(2.);
  ScanToScansMatcher2D capped(options);
  capped.AddReferenceScan(origin, wall);
  EXPECT_NEAR(capped.Score(origin, scan), wall_fit * 10. / 40., 1e-3);
}

TEST(ScanToScansMatcher2DTest, ValidationNamesTheField) {
  EXPECT_TRUE(ValidateScanToScansMatcherOptions(Options()).ok());
  // Off: nothing else is read.
  EXPECT_TRUE(
      ValidateScanToScansMatcherOptions(proto::ScanToScansMatcherOptions2D())
          .ok());
  // Each bad value and the start of the message that must name it.
  const std::vector<std::pair<
      std::function<void(proto::ScanToScansMatcherOptions2D*)>, std::string>>
      cases = {
          {[](auto* o) { o->set_num_reference_scans(-1); },
           "scan_to_scans_matcher.num_reference_scans: expected an integer "
           ">= 0, got -1"},
          {[](auto* o) { o->set_likelihood_sigma(0.); },
           "scan_to_scans_matcher.likelihood_sigma: expected a finite number "
           "> 0"},
          {[](auto* o) { o->set_trigger_score(std::nan("")); },
           "scan_to_scans_matcher.trigger_score"},
          {[](auto* o) { o->set_max_rematch_score_loss(-0.1); },
           "scan_to_scans_matcher.max_rematch_score_loss: expected a finite "
           "number >= 0, got -0.1"},
          {[](auto* o) {
             o->set_min_search_score(std::numeric_limits<double>::infinity());
           },
           "scan_to_scans_matcher.min_search_score: expected a finite number "
           ">= 0, got inf"},
          {[](auto* o) { o->set_num_fallback_reference_scans(3); },
           "scan_to_scans_matcher.num_fallback_reference_scans: expected 0 "
           "(no second search) or more than num_reference_scans (3), got 3"},
          {[](auto* o) { o->set_point_weight_max_range(-1.); },
           "scan_to_scans_matcher.point_weight_max_range: expected a finite "
           "number >= 0, got -1"},
          {[](auto* o) { o->set_num_refined_candidates(0); },
           "scan_to_scans_matcher.num_refined_candidates: expected an "
           "integer >= 1, got 0"},
      };
  for (const auto& [set_bad_value, message] : cases) {
    proto::ScanToScansMatcherOptions2D options = Options();
    set_bad_value(&options);
    EXPECT_THAT(ValidateScanToScansMatcherOptions(options).message(),
                ::testing::HasSubstr(message));
  }
}

}  // namespace
}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam
