#include "thermal_slam/calibration/camera_correction.h"

#include <algorithm>
#include <cmath>

#include "Eigen/Geometry"
#include "glog/logging.h"

namespace thermal_slam {
namespace calibration {
namespace {

Eigen::Quaterniond RotationOf(const CameraCorrection& correction) {
  const Eigen::Vector3d vector(correction.rotation.data());
  const double angle = vector.norm();
  if (angle < 1e-15) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, vector / angle));
}

}  // namespace

const char* ParameterName(const int parameter) {
  static const char* const kNames[kNumParameters] = {
      "roll", "pitch", "yaw", "x", "y", "z", "time_offset"};
  CHECK(parameter >= 0 && parameter < kNumParameters) << parameter;
  return kNames[parameter];
}

double& ParameterValue(const int parameter, CameraCorrection* correction) {
  CHECK(parameter >= 0 && parameter < kNumParameters) << parameter;
  if (parameter < kTranslationX) return correction->rotation[parameter];
  if (parameter < kTimeOffset) {
    return correction->translation[parameter - kTranslationX];
  }
  return correction->time_offset[0];
}

double ParameterValue(const int parameter, const CameraCorrection& correction) {
  CameraCorrection copy = correction;
  return ParameterValue(parameter, &copy);
}

common::Rigid3d CorrectedLaserFromCamera(const common::Rigid3d& stated,
                                         const CameraCorrection& correction) {
  const Eigen::Vector3d translation(correction.translation.data());
  return common::Rigid3d(
      stated.translation() + translation,
      (RotationOf(correction) * stated.rotation()).normalized());
}

Eigen::Vector3d CorrectionRollPitchYaw(const CameraCorrection& correction) {
  const Eigen::Matrix3d r = RotationOf(correction).toRotationMatrix();
  // r = Rz(yaw) Ry(pitch) Rx(roll): r(2, 0) = -sin(pitch).
  const double pitch = std::asin(std::clamp(-r(2, 0), -1., 1.));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return Eigen::Vector3d(roll, pitch, yaw);
}

}  // namespace calibration
}  // namespace thermal_slam
