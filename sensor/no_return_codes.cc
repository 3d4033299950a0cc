#include "sensor/no_return_codes.h"

#include <cmath>

namespace thermal_slam {
namespace sensor {

bool IsNoReturnCode(const proto::LaserOptions& laser, const float range) {
  for (const double code : laser.no_return_codes()) {
    if (std::abs(static_cast<double>(range) - code) <=
        laser.no_return_code_tolerance()) {
      return true;
    }
  }
  return false;
}

}  // namespace sensor
}  // namespace thermal_slam
