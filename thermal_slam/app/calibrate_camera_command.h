#ifndef THERMAL_SLAM_THERMAL_SLAM_APP_CALIBRATE_CAMERA_COMMAND_H_
#define THERMAL_SLAM_THERMAL_SLAM_APP_CALIBRATE_CAMERA_COMMAND_H_

#include <string>
#include <vector>

namespace thermal_slam {
namespace app {

// `thermal_slam calibrate_camera --configuration_basename=ROBOT.lua
// --input=BAG --output=OUT.lua`: estimates the thermal camera's extrinsic
// and time offset from an ordinary recording
// (calibration::CalibrateRecording), prints them with their uncertainty and
// writes a Lua file a robot file can include.
int RunCalibrateCameraCommand(const std::vector<std::string>& arguments);

}  // namespace app
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_APP_CALIBRATE_CAMERA_COMMAND_H_
