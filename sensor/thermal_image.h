#ifndef THERMAL_SLAM_SENSOR_THERMAL_IMAGE_H_
#define THERMAL_SLAM_SENSOR_THERMAL_IMAGE_H_

#include <string>

#include "common/time.h"
#include "opencv2/core/mat.hpp"

namespace thermal_slam {
namespace sensor {

// A raw thermal image as the camera sent it. `encoding` is the ROS image
// encoding
// ("16UC1", "mono16", "32FC1", "mono8", ...); turning pixels into degrees
// Celsius is done by sensor/thermal_decoding.h with the camera's
// ThermalEncodingOptions.
struct ThermalImage {
  common::Time time;
  std::string frame_id;
  std::string encoding;
  cv::Mat pixels;  // CV_8UC1, CV_16UC1 or CV_32FC1, height x width
};

}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_THERMAL_IMAGE_H_
