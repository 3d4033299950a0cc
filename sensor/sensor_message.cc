#include "sensor/sensor_message.h"

namespace thermal_slam {
namespace sensor {

common::Time GetTime(const SensorData& data) {
  return std::visit([](const auto& value) { return value.time; }, data);
}

}  // namespace sensor
}  // namespace thermal_slam
