#ifndef THERMAL_SLAM_SENSOR_SENSOR_MESSAGE_H_
#define THERMAL_SLAM_SENSOR_SENSOR_MESSAGE_H_

#include <string>
#include <variant>

#include "common/time.h"
#include "sensor/camera_calibration.h"
#include "sensor/imu_data.h"
#include "sensor/laser_scan.h"
#include "sensor/odometry_data.h"
#include "sensor/thermal_image.h"

namespace thermal_slam {
namespace sensor {

using SensorData = std::variant<LaserScan, ImuData, ThermalImage,
                                CameraCalibration, OdometryData>;

// One message of one sensor: the sensor id is the topic it came on (or the name
// a source gives it, e.g. "FLASER" for CARMEN logs).
struct SensorMessage {
  std::string sensor_id;
  SensorData data;
};

// The stamp of any sensor data.
common::Time GetTime(const SensorData& data);
inline common::Time GetTime(const SensorMessage& message) {
  return GetTime(message.data);
}

}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_SENSOR_MESSAGE_H_
