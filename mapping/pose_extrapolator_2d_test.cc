#include "mapping/pose_extrapolator_2d.h"

#include <string>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace mapping {
namespace {

proto::PoseExtrapolatorOptions Options(bool use_imu, bool use_odometry) {
  proto::PoseExtrapolatorOptions options;
  options.set_pose_queue_duration_s(0.5);
  options.set_use_imu_yaw_rate(use_imu);
  options.set_use_odometry(use_odometry);
  options.set_max_odometry_gap_s(0.5);
  return options;
}

common::Time T(double seconds) {
  return common::TimeFromSeconds(1000. + seconds);
}

TEST(PoseExtrapolator2DTest, ConstantVelocity) {
  PoseExtrapolator2D extrapolator(Options(false, false));
  extrapolator.AddPose(T(0.), common::Rigid2d({0., 0.}, 0.));
  extrapolator.AddPose(T(0.1), common::Rigid2d({0.05, 0.}, 0.));
  const common::Rigid2d predicted = extrapolator.ExtrapolatePose(T(0.2));
  EXPECT_NEAR(predicted.translation().x(), 0.10, 1e-9);
  EXPECT_NEAR(predicted.translation().y(), 0., 1e-9);
}

TEST(PoseExtrapolator2DTest, VelocityIsInTheLaserFrame) {
  // Driving forward while facing +y.
  PoseExtrapolator2D extrapolator(Options(false, false));
  extrapolator.AddPose(T(0.), common::Rigid2d({0., 0.}, M_PI / 2));
  extrapolator.AddPose(T(0.1), common::Rigid2d({0., 0.05}, M_PI / 2));
  const common::Rigid2d predicted = extrapolator.ExtrapolatePose(T(0.3));
  EXPECT_NEAR(predicted.translation().y(), 0.15, 1e-9);
  EXPECT_NEAR(predicted.translation().x(), 0., 1e-9);
}

TEST(PoseExtrapolator2DTest, ImuYawRateOverridesPoseRotation) {
  PoseExtrapolator2D extrapolator(Options(true, false));
  extrapolator.AddYawRate(T(0.), 0.5);
  extrapolator.AddPose(T(0.), common::Rigid2d({0., 0.}, 0.));
  extrapolator.AddYawRate(T(0.05), 1.0);
  const common::Rigid2d predicted = extrapolator.ExtrapolatePose(T(0.15));
  EXPECT_NEAR(predicted.rotation().angle(), 0.5 * 0.05 + 1.0 * 0.1, 1e-9);
}

TEST(PoseExtrapolator2DTest, StaleOdometryIsIgnored) {
  PoseExtrapolator2D extrapolator(Options(false, true));
  extrapolator.AddPose(T(0.), common::Rigid2d({0., 0.}, 0.));
  extrapolator.AddPose(T(0.1), common::Rigid2d({0., 0.}, 0.));
  // Odometry repeats one value, then jumps after a long gap: no fresh pair
  // within the gap limit, so the pose-derived (zero) velocity is kept.
  extrapolator.AddOdometry(T(-1.0), common::Rigid2d({5., 0.}, 0.));
  extrapolator.AddOdometry(T(0.05), common::Rigid2d({5., 0.}, 0.));
  extrapolator.AddOdometry(T(0.1), common::Rigid2d({6., 0.}, 1.));
  const common::Rigid2d predicted = extrapolator.ExtrapolatePose(T(0.2));
  EXPECT_NEAR(predicted.translation().norm(), 0., 1e-9);
  EXPECT_NEAR(predicted.rotation().angle(), 0., 1e-9);
}

TEST(PoseExtrapolator2DTest, FreshOdometryGivesVelocity) {
  PoseExtrapolator2D extrapolator(Options(false, true));
  extrapolator.AddPose(T(0.), common::Rigid2d({0., 0.}, 0.));
  extrapolator.AddOdometry(T(-0.1), common::Rigid2d({1., 1.}, 0.));
  extrapolator.AddOdometry(T(0.), common::Rigid2d({1.05, 1.}, 0.));
  const common::Rigid2d predicted = extrapolator.ExtrapolatePose(T(0.2));
  EXPECT_NEAR(predicted.translation().x(), 0.1, 1e-9);
}

TEST(PoseExtrapolator2DTest, ValidatesOptions) {
  proto::PoseExtrapolatorOptions options;
  options.set_pose_queue_duration_s(0.5);
  options.set_max_odometry_gap_s(0.5);
  EXPECT_TRUE(ValidatePoseExtrapolatorOptions(options).ok());
  options.set_pose_queue_duration_s(-1.);
  EXPECT_NE(ValidatePoseExtrapolatorOptions(options).message().find(
                "pose_extrapolator.pose_queue_duration_s"),
            std::string::npos);
  options.set_pose_queue_duration_s(0.5);
  options.set_max_odometry_gap_s(0.);
  EXPECT_NE(ValidatePoseExtrapolatorOptions(options).message().find(
                "pose_extrapolator.max_odometry_gap_s"),
            std::string::npos);
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
