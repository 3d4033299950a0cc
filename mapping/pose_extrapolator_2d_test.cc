#include "mapping/pose_extrapolator_2d.h"

#include <limits>
#include <string>

#include "common/math.h"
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
  options.set_max_extrapolation_s(2.);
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

// The heading counts as sensed only while the gyro measures after the last
// pose, or odometry covers the interval.
TEST(PoseExtrapolator2DTest, SaysWhetherASensorPredictedTheHeading) {
  PoseExtrapolator2D gyro(Options(true, false));
  gyro.AddYawRate(T(0.), 0.5);
  gyro.AddPose(T(0.), common::Rigid2d({0., 0.}, 0.));
  EXPECT_FALSE(gyro.HeadingFromSensors(T(0.1)));  // no reading since the pose
  gyro.AddYawRate(T(0.05), 0.5);
  EXPECT_TRUE(gyro.HeadingFromSensors(T(0.1)));
  gyro.AddPose(T(0.1), common::Rigid2d({0., 0.}, 0.05));
  EXPECT_FALSE(gyro.HeadingFromSensors(T(0.2)));  // the IMU stopped

  PoseExtrapolator2D ignored(Options(false, false));
  ignored.AddPose(T(0.), common::Rigid2d({0., 0.}, 0.));
  ignored.AddYawRate(T(0.05), 0.5);
  EXPECT_FALSE(ignored.HeadingFromSensors(T(0.1)));  // use_imu_yaw_rate off

  PoseExtrapolator2D odometry(Options(false, true));
  odometry.AddPose(T(0.), common::Rigid2d({0., 0.}, 0.));
  EXPECT_FALSE(odometry.HeadingFromSensors(T(0.1)));
  odometry.AddOdometry(T(-0.1), common::Rigid2d({1., 1.}, 0.));
  odometry.AddOdometry(T(0.05), common::Rigid2d({1.05, 1.}, 0.1));
  EXPECT_TRUE(odometry.HeadingFromSensors(T(0.1)));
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

TEST(PoseExtrapolator2DTest, OdometryPairWithWrongStampsDoesNotSetTheVelocity) {
  PoseExtrapolator2D extrapolator(Options(false, true));
  extrapolator.AddPose(T(0.), common::Rigid2d({0., 0.}, 0.));
  // 1 m/s, but the last reading's stamp was garbage and got the previous
  // stamp + 1 ms (intel-corrected.log's ODOM lines): 200 m/s from that pair.
  extrapolator.AddOdometry(T(-0.4), common::Rigid2d({0., 0.}, 0.));
  extrapolator.AddOdometry(T(-0.2), common::Rigid2d({0.2, 0.}, 0.));
  extrapolator.AddOdometry(T(-0.199), common::Rigid2d({0.4, 0.}, 0.));
  const common::Rigid2d predicted = extrapolator.ExtrapolatePose(T(0.2));
  EXPECT_NEAR(predicted.translation().x(), 0.2 * 0.4 / 0.201, 1e-6);
}

TEST(PoseExtrapolator2DTest, OdometryQueueLongerThanTheGapLimitIsUsed) {
  // 10 Hz odometry at 1 m/s: the queue spans more than max_odometry_gap_s
  // (0.5 s), but no two readings are farther apart than that.
  PoseExtrapolator2D extrapolator(Options(false, true));
  extrapolator.AddPose(T(0.), common::Rigid2d({0., 0.}, 0.));
  for (int i = 0; i <= 7; ++i) {
    extrapolator.AddOdometry(T(-0.6 + 0.1 * i),
                             common::Rigid2d({0.1 * i, 0.}, 0.));
  }
  // The queue keeps -0.5 s .. 0.1 s: 0.6 s, in 0.1 s steps.
  const common::Rigid2d predicted = extrapolator.ExtrapolatePose(T(0.2));
  EXPECT_NEAR(predicted.translation().x(), 0.2, 1e-6);
}

TEST(PoseExtrapolator2DTest, SparseOdometryTurnIsFollowedExactly) {
  // Scans 2 s apart with a reading at each (Radish logs): the robot drove
  // 1 m and turned 30 degrees since the last scan. A constant velocity from
  // the readings before would predict the previous step again.
  proto::PoseExtrapolatorOptions options = Options(false, true);
  options.set_max_odometry_gap_s(3.);  // readings 2 s apart are fresh here
  PoseExtrapolator2D extrapolator(options);
  const common::Rigid2d o0({5., 5.}, 1.);
  const common::Rigid2d o1 = o0 * common::Rigid2d({0.1, 0.}, -0.5);
  const common::Rigid2d step({0.9, 0.2}, common::DegToRad(30.));
  const common::Rigid2d o2 = o1 * step;
  const common::Rigid2d pose({-1., 2.}, 0.3);
  extrapolator.AddOdometry(T(-2.), o0);
  extrapolator.AddPose(T(-2.), pose * o1.inverse() * o0);
  extrapolator.AddOdometry(T(0.), o1);
  extrapolator.AddPose(T(0.), pose);
  extrapolator.AddOdometry(T(2.), o2);
  const common::Rigid2d predicted = extrapolator.ExtrapolatePose(T(2.));
  const common::Rigid2d expected = pose * step;
  EXPECT_NEAR(predicted.translation().x(), expected.translation().x(), 1e-9);
  EXPECT_NEAR(predicted.translation().y(), expected.translation().y(), 1e-9);
  EXPECT_NEAR(predicted.rotation().angle(), expected.rotation().angle(), 1e-9);
}

TEST(PoseExtrapolator2DTest, OdometryIsInterpolatedBetweenReadings) {
  PoseExtrapolator2D extrapolator(Options(false, true));
  extrapolator.AddOdometry(T(0.), common::Rigid2d({0., 0.}, 0.));
  extrapolator.AddOdometry(T(0.4), common::Rigid2d({0.4, 0.}, 0.8));
  extrapolator.AddPose(T(0.1), common::Rigid2d({0., 0.}, 0.));
  const common::Rigid2d predicted = extrapolator.ExtrapolatePose(T(0.3));
  // From 1/4 to 3/4 of the way: half the rotation, and the translation
  // between the two interpolated poses, seen from the first one.
  const common::Rigid2d at_quarter({0.1, 0.}, 0.2);
  const common::Rigid2d at_three_quarters({0.3, 0.}, 0.6);
  const common::Rigid2d expected = at_quarter.inverse() * at_three_quarters;
  EXPECT_NEAR(predicted.translation().x(), expected.translation().x(), 1e-9);
  EXPECT_NEAR(predicted.translation().y(), expected.translation().y(), 1e-9);
  EXPECT_NEAR(predicted.rotation().angle(), 0.4, 1e-9);
}

TEST(PoseExtrapolator2DTest, OdometryContinuesAtMostTheExtrapolationLimit) {
  PoseExtrapolator2D extrapolator(Options(false, true));  // limit 2 s
  extrapolator.AddOdometry(T(-0.2), common::Rigid2d({0., 0.}, 0.));
  extrapolator.AddOdometry(T(0.), common::Rigid2d({0.2, 0.}, 0.));
  extrapolator.AddPose(T(0.), common::Rigid2d({0., 0.}, 0.));
  // 1 m/s for 2 s, not 100 s.
  EXPECT_NEAR(extrapolator.ExtrapolatePose(T(100.)).translation().x(), 2.,
              1e-9);
}

TEST(PoseExtrapolator2DTest, VelocityStopsAtTheExtrapolationLimit) {
  PoseExtrapolator2D extrapolator(Options(false, false));
  extrapolator.AddPose(T(0.), common::Rigid2d({0., 0.}, 0.));
  extrapolator.AddPose(T(0.1), common::Rigid2d({0.1, 0.}, 0.01));
  // 1 m/s and 0.1 rad/s, carried for 2 s at most.
  const common::Rigid2d near = extrapolator.ExtrapolatePose(T(1.1));
  EXPECT_NEAR(near.translation().norm(), 1.1, 1e-3);
  const common::Rigid2d far = extrapolator.ExtrapolatePose(T(4.295e9));
  EXPECT_NEAR(far.translation().norm(), 0.1 + 2., 1e-2);
  EXPECT_NEAR(far.rotation().angle(), 0.01 + 0.2, 1e-9);
}

TEST(PoseExtrapolator2DTest, ValidatesOptions) {
  proto::PoseExtrapolatorOptions options;
  options.set_pose_queue_duration_s(0.5);
  options.set_max_odometry_gap_s(0.5);
  options.set_max_extrapolation_s(10.);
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
  options.set_max_odometry_gap_s(0.5);
  options.set_max_extrapolation_s(std::numeric_limits<double>::infinity());
  EXPECT_NE(ValidatePoseExtrapolatorOptions(options).message().find(
                "pose_extrapolator.max_extrapolation_s"),
            std::string::npos);
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
