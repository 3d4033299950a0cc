#include "sensor/simulation/imu_model.h"

#include "common/transform_proto.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {
namespace {

// Step of the central differences (s): small against the motion's time scale
// (seconds), large enough that double rounding stays far below the noise.
constexpr double kDifferentiationStep = 2e-3;

Eigen::Vector3d Draw(double stddev, std::mt19937_64* random) {
  std::normal_distribution<double> normal(0., 1.);
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = stddev * normal(*random);
  return v;
}

}  // namespace

ImuModel::ImuModel(const proto::SimImuOptions& options,
                   const Trajectory* trajectory, std::mt19937_64* random)
    : options_(options),
      trajectory_(trajectory),
      laser_from_imu_(common::ToRigid3(options.laser_from_imu())) {
  accelerometer_bias_ = Draw(options.accelerometer_bias_stddev(), random);
  gyroscope_bias_ = Draw(options.gyroscope_bias_stddev(), random);
}

common::Rigid3d ImuModel::WorldFromImu(double elapsed) const {
  return trajectory_->WorldFromLaser(elapsed) * laser_from_imu_;
}

void ImuModel::TrueMotion(double elapsed, Eigen::Vector3d* specific_force,
                          Eigen::Vector3d* angular_velocity) const {
  const double h = kDifferentiationStep;
  const common::Rigid3d before = WorldFromImu(elapsed - h);
  const common::Rigid3d now = WorldFromImu(elapsed);
  const common::Rigid3d after = WorldFromImu(elapsed + h);
  const Eigen::Vector3d acceleration =
      (after.translation() - 2. * now.translation() + before.translation()) /
      (h * h);
  *specific_force = now.rotation().conjugate() *
                    (acceleration + Eigen::Vector3d(0., 0., kStandardGravity));
  const Eigen::AngleAxisd delta(before.rotation().conjugate() *
                                after.rotation());
  *angular_velocity = delta.axis() * delta.angle() / (2. * h);
}

ImuData ImuModel::Measure(common::Time run_start, double elapsed,
                          std::mt19937_64* random) const {
  ImuData data;
  data.time = run_start + common::FromSeconds(elapsed);
  data.frame_id = options_.frame_id();
  Eigen::Vector3d specific_force, angular_velocity;
  TrueMotion(elapsed, &specific_force, &angular_velocity);
  data.linear_acceleration =
      specific_force + accelerometer_bias_ +
      Draw(options_.accelerometer_noise_stddev(), random);
  data.angular_velocity = angular_velocity + gyroscope_bias_ +
                          Draw(options_.gyroscope_noise_stddev(), random);
  return data;
}

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam
