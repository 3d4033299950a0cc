#include "sensor/imu_gravity.h"

#include <cmath>
#include <limits>
#include <string>

#include "common/math.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace sensor {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

proto::ImuGravityOptions Options(double time_constant) {
  proto::ImuGravityOptions options;
  options.set_use_imu(true);
  options.set_max_imu_time_offset_s(0.05);
  options.set_orientation_filter_time_constant_s(time_constant);
  options.set_floor_margin(0.);
  options.set_ceiling_margin(0.);
  options.set_buffer_duration_s(1.);
  return options;
}

ImuData Reading(double t, const Eigen::Vector3d& acceleration) {
  ImuData data;
  data.time = common::TimeFromSeconds(t);
  data.linear_acceleration = acceleration;
  return data;
}

TEST(GravityEstimatorTest, NearestReadingWithinWindow) {
  GravityEstimator estimator(Options(0.), Eigen::Quaterniond::Identity());
  estimator.AddImuData(Reading(1.00, {0., 0., 9.81}));
  estimator.AddImuData(Reading(1.01, {9.81, 0., 0.}));
  const auto up = estimator.UpDirectionAt(common::TimeFromSeconds(1.008));
  ASSERT_TRUE(up.has_value());
  EXPECT_NEAR(up->x(), 1., 1e-12);
  EXPECT_FALSE(
      estimator.UpDirectionAt(common::TimeFromSeconds(2.)).has_value());
  estimator.AddImuData(Reading(0.5, {0., 0., 9.81}));
  EXPECT_EQ(estimator.num_out_of_order_readings(), 1);
}

TEST(GravityEstimatorTest, AppliesImuMountingRotation) {
  // An IMU mounted upside down: its +z points down, so it measures -9.81 on z.
  const Eigen::Quaterniond laser_from_imu(
      Eigen::AngleAxisd(common::kPi, Eigen::Vector3d::UnitX()));
  GravityEstimator estimator(Options(0.), laser_from_imu);
  estimator.AddImuData(Reading(1., {0., 0., -9.81}));
  const auto up = estimator.UpDirectionAt(common::TimeFromSeconds(1.));
  ASSERT_TRUE(up.has_value());
  EXPECT_NEAR(up->z(), 1., 1e-9);
}

TEST(GravityEstimatorTest, FilterSmoothsNoise) {
  GravityEstimator raw(Options(0.), Eigen::Quaterniond::Identity());
  GravityEstimator filtered(Options(0.5), Eigen::Quaterniond::Identity());
  for (int i = 0; i < 200; ++i) {
    const double noise = (i % 2 == 0 ? 1. : -1.) * 0.5;  // +-0.5 m/s^2 on x
    const ImuData reading = Reading(0.01 * i, {noise, 0., 9.81});
    raw.AddImuData(reading);
    filtered.AddImuData(reading);
  }
  const common::Time t = common::TimeFromSeconds(1.98);
  EXPECT_GT(std::abs(raw.UpDirectionAt(t)->x()), 0.04);
  EXPECT_LT(std::abs(filtered.UpDirectionAt(t)->x()), 0.01);
}

// A filter with a long time constant must not start from one raw reading: the
// first reading's error (0.5 m/s^2 on x, ~3 degrees) is averaged away by the
// following level ones, as fast as a mean of all readings would.
TEST(GravityEstimatorTest, FilterStartsFromTheMeanOfItsFirstReadings) {
  GravityEstimator filtered(Options(3.), Eigen::Quaterniond::Identity());
  filtered.AddImuData(Reading(0., {0.5, 0., 9.81}));
  for (int i = 1; i < 50; ++i) {
    filtered.AddImuData(Reading(0.005 * i, {0., 0., 9.81}));
  }
  // The mean of 50 readings: 0.5 / 50 / 9.81 = 0.001. Starting from the
  // first reading alone, exp(-0.25 / 3) of its 0.05 would be left.
  const Eigen::Vector3d up =
      *filtered.UpDirectionAt(common::TimeFromSeconds(0.245));
  EXPECT_NEAR(up.x(), 0.5 / 50. / 9.81, 2e-4);
}

TEST(ProjectOntoHorizontalPlaneTest, TiltedScanLandsOnTheLevelPlane) {
  // Laser pitched by 5 degrees: its x axis points 5 degrees up. A point
  // 4 m ahead along the laser's x is 4*cos(5deg) ahead horizontally.
  const double pitch = common::DegToRad(5.);
  const Eigen::Vector3d up(std::sin(pitch), 0.,
                           std::cos(pitch));  // up in laser frame
  const PointCloud points = {{4.f, 0.f, 0.f}, {0.f, 2.f, 0.f}};
  const PointCloud projected =
      ProjectOntoHorizontalPlane(points, up, -kInfinity, kInfinity);
  ASSERT_EQ(projected.size(), 2u);
  EXPECT_NEAR(projected[0].x(), 4. * std::cos(pitch), 1e-5);
  EXPECT_NEAR(projected[0].y(), 0., 1e-6);
  EXPECT_EQ(projected[0].z(), 0.f);
  EXPECT_NEAR(projected[1].y(), 2., 1e-5);
  // With a ceiling 0.3 m above the laser the first point (0.35 m above) is
  // dropped; with the floor 0.3 m below, both stay.
  EXPECT_EQ(ProjectOntoHorizontalPlane(points, up, -kInfinity, 0.3).size(), 1u);
  EXPECT_EQ(ProjectOntoHorizontalPlane(points, up, -0.3, kInfinity).size(), 2u);
  EXPECT_EQ(ProjectOntoHorizontalPlane(points, up, 0.36, kInfinity).size(), 0u);
}

TEST(GravityEstimatorTest, ValidatesOptions) {
  proto::ImuGravityOptions options;
  options.set_max_imu_time_offset_s(0.05);
  options.set_buffer_duration_s(1.);
  EXPECT_TRUE(ValidateImuGravityOptions(options).ok());
  options.set_floor_margin(-0.1);
  EXPECT_EQ(ValidateImuGravityOptions(options).message(),
            "imu_gravity.floor_margin: expected a finite number >= 0, got "
            "-0.1");
  options.set_floor_margin(0.);
  options.set_floor_margin_per_meter(std::numeric_limits<double>::infinity());
  EXPECT_EQ(ValidateImuGravityOptions(options).message(),
            "imu_gravity.floor_margin_per_meter: expected a finite number >= "
            "0, got inf");
  options.set_floor_margin_per_meter(0.01);
  options.set_buffer_duration_s(std::nan(""));
  EXPECT_NE(ValidateImuGravityOptions(options).message().find(
                "imu_gravity.buffer_duration_s"),
            std::string::npos);
}

}  // namespace
}  // namespace sensor
}  // namespace thermal_slam
