#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATION_OUTPUT_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATION_OUTPUT_H_

#include <string>
#include <vector>

#include "common/rigid_transform.h"
#include "thermal_slam/calibration/camera_calibrator.h"

namespace thermal_slam {
namespace calibration {

// The summary `calibrate_camera` prints: the data used, how well the views
// and edges agree with the stated and with the calibrated values, each
// parameter's correction with its standard deviation (or why it was kept as
// stated), and the values to use.
std::string CalibrationSummary(const CameraCalibrationResult& result);

// Where a calibration came from, for the file's comments.
struct CalibrationProvenance {
  std::string robot;                // the robot file calibrated
  std::vector<std::string> inputs;  // the recordings
};

// The Lua file `calibrate_camera` writes: a robot file includes it at its end
// (after its own sensors.thermal_camera settings, before `return options`),
// and it sets options.sensors.thermal_camera.laser_from_camera and
// time_offset to the calibrated values; comments give the corrections, their
// standard deviations and the parameters kept as stated.
std::string CalibrationLua(const CameraCalibrationResult& result,
                           const CalibrationProvenance& provenance);

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATION_OUTPUT_H_
