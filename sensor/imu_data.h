#ifndef THERMAL_SLAM_SENSOR_IMU_DATA_H_
#define THERMAL_SLAM_SENSOR_IMU_DATA_H_

#include <optional>
#include <string>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "common/time.h"

namespace thermal_slam {
namespace sensor {

// One IMU reading in the IMU frame.
struct ImuData {
  common::Time time;
  std::string frame_id;
  // Specific force (m/s^2): at rest it points up, +9.81 along the frame's up
  // axis.
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s
  // Orientation of the IMU frame in a gravity-aligned world frame, when the
  // sensor estimates one (ROS marks its absence with covariance[0] = -1).
  std::optional<Eigen::Quaterniond> orientation;
};

}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_IMU_DATA_H_
