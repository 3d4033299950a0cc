#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_SEGMENT_PRIORS_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_SEGMENT_PRIORS_H_

#include <array>
#include <vector>

#include "ceres/problem.h"
#include "thermal_slam/calibration/calibration_problem.h"
#include "thermal_slam/calibration/camera_correction.h"
#include "thermal_slam/calibration/view_projection.h"

namespace thermal_slam {
namespace calibration {

// Adds to 'problem', for the segments whose 'used' is true, each one's prior
// (residuals value / prior, per component: height, tilt x, tilt y).
void AddSegmentPriors(const SegmentPriors& priors,
                      const std::vector<bool>& used,
                      std::vector<SegmentCorrection>* segments,
                      ceres::Problem* problem);

// Moves the segments' mean into the camera's correction and leaves them with
// zero mean: the mean height goes to the camera's z, the mean tilt to its
// roll and pitch (the same to first order). The segments' means cannot be
// told from the camera's: with them held during the solve, the camera's
// height is relative to the mean floor under the robot, its roll and pitch
// relative to the IMU's mean tilt.
// Components whose 'into_camera' is false (height, tilt x, tilt y: a camera
// z, roll or pitch that is held) keep their mean.
void MoveSegmentMeans(const std::array<bool, kSegmentSize>& into_camera,
                      std::vector<SegmentCorrection>* segments,
                      CameraCorrection* correction);

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_SEGMENT_PRIORS_H_
