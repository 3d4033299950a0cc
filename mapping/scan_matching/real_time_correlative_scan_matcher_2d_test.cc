#include "mapping/scan_matching/real_time_correlative_scan_matcher_2d.h"

#include "common/math.h"
#include "gtest/gtest.h"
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
