#include "common/colour_map.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace thermal_slam {
namespace common {

std::array<uint8_t, 3> ColourOf(const double value, const double min,
                                const double max) {
  constexpr int kNumStops = static_cast<int>(std::size(kColourStops));
  double s = max > min ? (value - min) / (max - min) : 0.5;
  s = std::clamp(std::isfinite(s) ? s : 0., 0., 1.);
  int i = 1;
  while (i < kNumStops - 1 && kColourStops[i].at < s) ++i;
  const ColourStop& a = kColourStops[i - 1];
  const ColourStop& b = kColourStops[i];
  const double f = (s - a.at) / (b.at - a.at);
  const auto mix = [f](double x, double y) {
    return static_cast<uint8_t>(std::lround(x + f * (y - x)));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

}  // namespace common
}  // namespace thermal_slam
