#ifndef THERMAL_SLAM_SENSOR_ODOMETRY_DATA_H_
#define THERMAL_SLAM_SENSOR_ODOMETRY_DATA_H_

#include <string>

#include "common/rigid_transform.h"
#include "common/time.h"

namespace thermal_slam {
namespace sensor {

// Wheel odometry: the pose of the robot in its odometry frame.
struct OdometryData {
  common::Time time;
  std::string frame_id;
  common::Rigid3d pose;
};

}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_ODOMETRY_DATA_H_
