#ifndef THERMAL_SLAM_SENSOR_SIMULATION_IMU_MODEL_H_
#define THERMAL_SLAM_SENSOR_SIMULATION_IMU_MODEL_H_

#include <random>

#include "Eigen/Core"
#include "common/rigid_transform.h"
#include "common/time.h"
#include "proto/simulation_options.pb.h"
#include "sensor/imu_data.h"
#include "sensor/simulation/trajectory.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {

// Standard gravity (m/s^2), ISO 80000-3.
constexpr double kStandardGravity = 9.80665;

// A strapdown IMU rigidly mounted on the robot: specific force
// f = R_world_imu^T (a_world + g z) and body angular velocity, from the
// trajectory by central differences, plus constant biases (drawn once from the
// seed) and white noise. No orientation estimate.
class ImuModel {
 public:
  ImuModel(const proto::SimImuOptions& options, const Trajectory* trajectory,
           std::mt19937_64* random);

  // The true specific force and angular velocity in the IMU frame.
  void TrueMotion(double elapsed, Eigen::Vector3d* specific_force,
                  Eigen::Vector3d* angular_velocity) const;

  ImuData Measure(common::Time run_start, double elapsed,
                  std::mt19937_64* random) const;

  const Eigen::Vector3d& accelerometer_bias() const {
    return accelerometer_bias_;
  }
  const Eigen::Vector3d& gyroscope_bias() const { return gyroscope_bias_; }

 private:
  common::Rigid3d WorldFromImu(double elapsed) const;

  const proto::SimImuOptions& options_;
  const Trajectory* trajectory_;
  common::Rigid3d laser_from_imu_;
  Eigen::Vector3d accelerometer_bias_;
  Eigen::Vector3d gyroscope_bias_;
};

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_SIMULATION_IMU_MODEL_H_
