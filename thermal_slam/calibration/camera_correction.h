#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CAMERA_CORRECTION_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CAMERA_CORRECTION_H_

#include <array>

#include "Eigen/Core"
#include "common/rigid_transform.h"

namespace thermal_slam {
namespace calibration {

// The unknowns of the lidar-camera calibration, as a correction of what the
// robot file states (sensors.thermal_camera.laser_from_camera and
// time_offset). Seven numbers in three Ceres parameter blocks:
//  - rotation: a rotation vector (rad) in the laser frame; the camera's
//    rotation is exp(rotation) * the stated rotation, a small turn about the
//    laser's x, y and z axes (roll, pitch and yaw for small angles);
//  - translation: metres added to the stated translation (laser frame);
//  - time_offset: seconds added to the stated time offset.
struct CameraCorrection {
  std::array<double, 3> rotation{};
  std::array<double, 3> translation{};
  std::array<double, 1> time_offset{};
};

// The seven parameters in a fixed order (reports, covariance, fixing some).
enum Parameter : int {
  kRoll = 0,
  kPitch,
  kYaw,
  kTranslationX,
  kTranslationY,
  kTranslationZ,
  kTimeOffset,
};
inline constexpr int kNumParameters = 7;
using ParameterArray = std::array<double, kNumParameters>;

// "roll", "pitch", "yaw", "x", "y", "z", "time_offset".
const char* ParameterName(int parameter);
// The parameter in its own unit (rad, m, s).
double& ParameterValue(int parameter, CameraCorrection* correction);
double ParameterValue(int parameter, const CameraCorrection& correction);

// The stated extrinsic and time offset with 'correction' applied.
common::Rigid3d CorrectedLaserFromCamera(const common::Rigid3d& stated,
                                         const CameraCorrection& correction);

// The rotation of 'correction' as roll, pitch, yaw (rad) about the laser's
// x, y, z axes with exp(rotation) = Rz(yaw) Ry(pitch) Rx(roll), the
// convention of the simulator's mounting error.
Eigen::Vector3d CorrectionRollPitchYaw(const CameraCorrection& correction);

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CAMERA_CORRECTION_H_
