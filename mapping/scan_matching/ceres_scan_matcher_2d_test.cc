#include "mapping/scan_matching/ceres_scan_matcher_2d.h"

#include "Eigen/Eigenvalues"
#include "common/math.h"
#include "gtest/gtest.h"
#include "mapping/scan_matching/scan_matcher_test_util.h"
#include "mapping/testing/synthetic_room.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {
namespace {

proto::CeresScanMatcherOptions2D Options() {
  proto::CeresScanMatcherOptions2D options;
  options.set_occupied_space_weight(1.);
  options.set_translation_weight(0.1);
  options.set_rotation_weight(0.1);
  options.mutable_ceres_solver_options()->set_use_nonmonotonic_steps(true);
  options.mutable_ceres_solver_options()->set_max_num_iterations(50);
  options.mutable_ceres_solver_options()->set_num_threads(1);
  return options;
}

class CeresScanMatcher2DTest : public ::testing::Test {
 protected:
  CeresScanMatcher2DTest()
      : room_(testing::RoomWithLShapedObstacle()),
        grid_(testing::MakeRoomGrid(room_, testing::DefaultScanPoses(), 0.05)),
        true_pose_({5., 3.}, 0.3),
        scan_(testing::ScanFrom(room_, true_pose_)) {}

  const std::vector<testing::Segment> room_;
  const std::unique_ptr<ProbabilityGrid> grid_;
  const common::Rigid2d true_pose_;
  const sensor::PointCloud scan_;
};

TEST_F(CeresScanMatcher2DTest, RecoversKnownOffset) {
  const CeresScanMatcher2D matcher(Options());
  const common::Rigid2d initial(
      true_pose_.translation() + Eigen::Vector2d(0.1, -0.05),
      true_pose_.rotation().angle() + common::DegToRad(2.));
  common::Rigid2d pose;
  ceres::Solver::Summary summary;
  matcher.Match(initial.translation(), initial, scan_, *grid_, &pose, &summary);
  EXPECT_TRUE(summary.IsSolutionUsable());
  EXPECT_LT(summary.final_cost, summary.initial_cost);
  // Sub-cell accuracy from the interpolated grid.
  ExpectNearPose(true_pose_, pose, 0.02, common::DegToRad(0.25));
}

TEST_F(CeresScanMatcher2DTest, RegularisationPullsTowardsTarget) {
  // Without the scan, the solution is the target translation and the initial
  // angle.
  const CeresScanMatcher2D matcher(Options());
  const common::Rigid2d initial({1., 2.}, 0.4);
  common::Rigid2d pose;
  matcher.Match(Eigen::Vector2d(1.3, 1.9), initial, {}, *grid_, &pose, nullptr);
  ExpectNearPose(common::Rigid2d({1.3, 1.9}, 0.4), pose, 1e-6, 1e-6);
}

TEST_F(CeresScanMatcher2DTest, ValidatesOptions) {
  auto options = Options();
  EXPECT_TRUE(ValidateCeresScanMatcherOptions(options).ok());
  options.mutable_ceres_solver_options()->set_max_num_iterations(0);
  EXPECT_NE(ValidateCeresScanMatcherOptions(options).message().find(
                "max_num_iterations"),
            std::string::npos);
}

// Two long parallel walls (a corridor along x): sliding the scan along the
// walls changes nothing, across them a lot; in a room both directions are
// constrained.
TEST(CeresScanMatcher2DCurvatureTest, FlatAlongACorridorCurvedInARoom) {
  const CeresScanMatcher2D matcher(Options());
  const std::vector<testing::Segment> corridor = {{{-20., 1.}, {40., 1.}},
                                                  {{-20., 4.}, {40., 4.}}};
  std::vector<common::Rigid2d> poses;
  for (double x = 0.; x <= 8.; x += 0.5)
    poses.emplace_back(Eigen::Vector2d(x, 2.5), 0.);
  const auto corridor_grid = testing::MakeRoomGrid(corridor, poses, 0.05);
  const common::Rigid2d pose({4., 2.5}, 0.);
  const Eigen::Matrix2d corridor_hessian = matcher.TranslationCostHessian(
      pose, testing::ScanFrom(corridor, pose, 360, 8.), *corridor_grid, 0.025);
  EXPECT_GT(corridor_hessian(1, 1), 20.);
  EXPECT_LT(std::abs(corridor_hessian(0, 0)), 0.01 * corridor_hessian(1, 1));

  const std::vector<testing::Segment> room = testing::RoomWithLShapedObstacle();
  const auto room_grid =
      testing::MakeRoomGrid(room, testing::DefaultScanPoses(), 0.05);
  const common::Rigid2d room_pose({5., 3.}, 0.3);
  const Eigen::Matrix2d room_hessian = matcher.TranslationCostHessian(
      room_pose, testing::ScanFrom(room, room_pose), *room_grid, 0.025);
  const Eigen::Vector2d eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(room_hessian)
          .eigenvalues();
  EXPECT_GT(eigenvalues.minCoeff(), 0.2 * eigenvalues.maxCoeff());
  EXPECT_GT(eigenvalues.minCoeff(), 20.);
}

}  // namespace
}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam
