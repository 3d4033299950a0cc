#ifndef THERMAL_SLAM_SENSOR_CAMERA_CALIBRATION_H_
#define THERMAL_SLAM_SENSOR_CAMERA_CALIBRATION_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "common/time.h"

namespace thermal_slam {
namespace sensor {

enum class DistortionModel {
  kNone,
  kPlumbBob,     // OpenCV radial-tangential: k1 k2 p1 p2 [k3]
  kEquidistant,  // OpenCV fisheye: k1 k2 k3 k4
};

// Intrinsics of a pinhole camera with lens distortion (ROS CameraInfo).
struct CameraCalibration {
  common::Time time;
  std::string frame_id;
  int width = 0;
  int height = 0;
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  DistortionModel distortion_model = DistortionModel::kNone;
  std::vector<double> distortion_coefficients;
};

}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_CAMERA_CALIBRATION_H_
