#include "common/rigid_transform.h"

#include "common/transform_proto.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace common {
namespace {

TEST(Rigid2Test, ComposeAndInvert) {
  const Rigid2d a(Eigen::Vector2d(1., 2.), 0.5);
  const Rigid2d b(Eigen::Vector2d(-3., 0.5), -2.0);
  const Rigid2d identity = a * a.inverse();
  EXPECT_NEAR(identity.translation().norm(), 0., 1e-12);
  EXPECT_NEAR(identity.normalized_angle(), 0., 1e-12);
  const Eigen::Vector2d p(0.3, -0.7);
  EXPECT_NEAR(((a * b) * p - a * (b * p)).norm(), 0., 1e-12);
  // Rotating (1, 0) by 90 degrees gives (0, 1).
  const Eigen::Vector2d q =
      Rigid2d::Rotation(kPi / 2) * Eigen::Vector2d(1., 0.);
  EXPECT_NEAR(q.x(), 0., 1e-12);
  EXPECT_NEAR(q.y(), 1., 1e-12);
}

TEST(Rigid2Test, InterpolatesAcrossPi) {
  const Rigid2d start(Eigen::Vector2d(0., 0.), kPi - 0.1);
  const Rigid2d end(Eigen::Vector2d(2., 4.), -kPi + 0.1);
  const Rigid2d middle = Interpolate(start, end, 0.5);
  EXPECT_NEAR(std::abs(middle.normalized_angle()), kPi, 1e-12);
  EXPECT_NEAR(middle.translation().x(), 1., 1e-12);
  EXPECT_NEAR(middle.translation().y(), 2., 1e-12);
}

TEST(Rigid3Test, ComposeInvertAndYaw) {
  const Rigid3d a =
      Rigid3d::FromRollPitchYaw(Eigen::Vector3d(1., 2., 3.), 0.1, -0.2, 0.3);
  const Rigid3d b =
      Rigid3d::FromRollPitchYaw(Eigen::Vector3d(-1., 0., 0.5), 0., 0., 1.2);
  const Eigen::Vector3d p(0.4, 0.5, -0.6);
  EXPECT_NEAR(((a * b) * p - a * (b * p)).norm(), 0., 1e-12);
  EXPECT_NEAR((a.inverse() * (a * p) - p).norm(), 0., 1e-12);
  EXPECT_NEAR(b.yaw(), 1.2, 1e-12);
  const Rigid2d planar =
      Rigid3d::FromRigid2(Rigid2d(Eigen::Vector2d(1., 2.), 0.7)).ToRigid2();
  EXPECT_NEAR(planar.rotation().angle(), 0.7, 1e-12);
  EXPECT_NEAR(planar.translation().y(), 2., 1e-12);
}

TEST(Rigid3Test, InterpolationEndsAndMiddle) {
  const Rigid3d start =
      Rigid3d::FromRollPitchYaw(Eigen::Vector3d::Zero(), 0., 0., 0.);
  const Rigid3d end =
      Rigid3d::FromRollPitchYaw(Eigen::Vector3d(2., 0., 0.), 0., 0., 1.);
  const Rigid3d middle = Interpolate(start, end, 0.5);
  EXPECT_NEAR(middle.yaw(), 0.5, 1e-12);
  EXPECT_NEAR(middle.translation().x(), 1., 1e-12);
  EXPECT_NEAR(Interpolate(start, end, 1.).yaw(), 1., 1e-12);
}

TEST(TransformProtoTest, RoundTrip) {
  const Rigid3d rigid =
      Rigid3d::FromRollPitchYaw(Eigen::Vector3d(1., -2., 3.), 0.3, 0.2, -0.1);
  const Rigid3d back = ToRigid3(ToProto(rigid));
  EXPECT_NEAR((back.translation() - rigid.translation()).norm(), 0., 1e-15);
  EXPECT_NEAR(back.rotation().angularDistance(rigid.rotation()), 0., 1e-12);
  const Rigid2d rigid2(Eigen::Vector2d(0.5, 0.25), -1.);
  EXPECT_NEAR(ToRigid2(ToProto(rigid2)).rotation().angle(), -1., 1e-15);
  // The proto default (all zero) quaternion is the identity.
  EXPECT_TRUE(ToRigid3(proto::Rigid3d())
                  .rotation()
                  .isApprox(Eigen::Quaterniond::Identity()));
}

}  // namespace
}  // namespace common
}  // namespace thermal_slam
