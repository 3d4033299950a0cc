#include "sensor/laser_scan.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace thermal_slam {
namespace sensor {

float BeamAngleStep(const LaserScan& scan) {
  float step = std::numeric_limits<float>::infinity();
  for (size_t i = 1; i < scan.beams.size(); ++i) {
    const float difference =
        std::abs(scan.beams[i].angle - scan.beams[i - 1].angle);
    if (difference > 0.f) step = std::min(step, difference);
  }
  return std::isfinite(step) ? step : 0.f;
}

}  // namespace sensor
}  // namespace thermal_slam
