#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_RECORDED_IMAGES_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_RECORDED_IMAGES_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "proto/thermal_slam_options.pb.h"
#include "sensor/camera_calibration.h"
#include "thermal_slam/calibration/calibration_data.h"

namespace thermal_slam {
namespace calibration {

// The thermal images of a recording and the camera's intrinsics.
struct RecordedImages {
  std::vector<CalibrationImage> images;  // in stamp order
  sensor::CameraCalibration calibration;
  int64_t num_read = 0;  // images on the topic, before thinning
};

// Reads every message of 'inputs' with the robot's source and keeps the
// images on sensors.thermal_camera.image_topic, at most 'max_images' of them
// spread evenly over the recording, decoded to degC with the camera's
// encoding; the intrinsics come from the first message on camera_info_topic,
// else from sensors.thermal_camera.intrinsics. Errors name the key or the
// file: an empty image topic, an input that does not exist or cannot be read,
// no image on the topic, no image that decodes, no intrinsics.
absl::StatusOr<RecordedImages> ReadThermalImages(
    const proto::ThermalSlamOptions& options,
    const std::vector<std::string>& inputs, int max_images);

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_RECORDED_IMAGES_H_
