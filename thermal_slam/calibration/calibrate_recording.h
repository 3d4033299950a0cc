#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATE_RECORDING_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATE_RECORDING_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "proto/thermal_slam_options.pb.h"
#include "thermal_slam/calibration/camera_calibrator.h"

namespace thermal_slam {
namespace calibration {

struct RecordingCalibrationOptions {
  // The recording (any registered source).
  std::vector<std::string> inputs;
  // A state of `thermal_slam run` on the same inputs to take the trajectory
  // and the walls from instead of running SLAM (empty: run it).
  std::string state;
  // Where the SLAM run writes its outputs; empty: a temporary folder, removed
  // afterwards.
  std::string slam_output_dir;
  bool show_progress = false;
  // Images kept for the calibration, spread evenly over the recording.
  int max_images = 1000;
  CameraCalibratorOptions calibrator;
};

struct RecordingCalibration {
  CameraCalibrationResult result;
  int64_t num_images_read = 0;
  // Wall time (s): reading the images, SLAM (or reading the state), the
  // calibration itself.
  double read_seconds = 0.;
  double slam_seconds = 0.;
  double calibration_seconds = 0.;
};

// `thermal_slam calibrate_camera`: reads the recording's thermal images
// (ReadThermalImages: errors name the key or the file), runs SLAM on it as
// `run` does but with the thermal plugin off (the trajectory from the laser
// and the IMU alone, which a wrong extrinsic cannot bend), takes the walls
// and the trajectory from the resulting state and calibrates the camera
// against them (CalibrateCamera), starting from the extrinsic and time
// offset 'options' state.
absl::StatusOr<RecordingCalibration> CalibrateRecording(
    const proto::ThermalSlamOptions& options,
    const RecordingCalibrationOptions& calibration_options);

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATE_RECORDING_H_
