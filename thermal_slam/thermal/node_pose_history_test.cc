#include "thermal_slam/thermal/node_pose_history.h"

#include "gtest/gtest.h"

namespace thermal_slam {
namespace thermal {
namespace {

common::Time At(double seconds) {
  return common::TimeFromSeconds(1000. + seconds);
}

TEST(NodePoseHistoryTest, InterpolatesPoseAndGravityToTheFrameStamp) {
  NodePoseHistory history(common::FromSeconds(10.));
  NodePoseHistory::Pose a;
  a.local_pose =
      common::Rigid3d::FromRigid2(common::Rigid2d(Eigen::Vector2d(1., 2.), 0.));
  NodePoseHistory::Pose b;
  b.local_pose = common::Rigid3d::FromRigid2(
      common::Rigid2d(Eigen::Vector2d(1.4, 2.2), 0.2));
  b.gravity_alignment =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.04, Eigen::Vector3d::UnitX()));
  history.Add(At(0.), a);
  history.Add(At(0.4), b);
  // A thermal frame 0.1 s after the first node: a quarter of the way.
  const auto pose = history.Interpolate(At(0.1), common::FromSeconds(0.05));
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->local_pose.translation().x(), 1.1, 1e-9);
  EXPECT_NEAR(pose->local_pose.translation().y(), 2.05, 1e-9);
  EXPECT_NEAR(Eigen::AngleAxisd(pose->local_pose.rotation()).angle(), 0.05,
              1e-9);
  EXPECT_NEAR(Eigen::AngleAxisd(pose->gravity_alignment).angle(), 0.01, 1e-9);
  // The laser frame includes the gravity alignment.
  const common::Rigid3d local_from_laser =
      NodePoseHistory::LocalFromLaser(*pose);
  EXPECT_TRUE(local_from_laser.rotation().isApprox(pose->local_pose.rotation() *
                                                   pose->gravity_alignment));
}

TEST(NodePoseHistoryTest, ClampsWithinTheExtrapolationLimitOnly) {
  NodePoseHistory history(common::FromSeconds(10.));
  EXPECT_FALSE(history.Interpolate(At(0.), common::FromSeconds(1.)));
  NodePoseHistory::Pose a;
  a.local_pose = common::Rigid3d::Translation(Eigen::Vector3d(3., 0., 0.));
  history.Add(At(1.), a);
  const auto near = history.Interpolate(At(1.05), common::FromSeconds(0.1));
  ASSERT_TRUE(near.has_value());
  EXPECT_NEAR(near->local_pose.translation().x(), 3., 1e-12);
  EXPECT_FALSE(history.Interpolate(At(1.2), common::FromSeconds(0.1)));
  EXPECT_FALSE(history.Interpolate(At(0.8), common::FromSeconds(0.1)));
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
