#ifndef THERMAL_SLAM_COMMON_COLOUR_MAP_H_
#define THERMAL_SLAM_COMMON_COLOUR_MAP_H_

#include <array>
#include <cstdint>

namespace thermal_slam {
namespace common {

// One stop of the colour map: the colour (0..255 RGB) at 'at' in [0, 1].
struct ColourStop {
  double at;
  double r, g, b;
};

// The project's one colour map, for every temperature, maturity and strength
// it draws (thermal_map.ply, the thermal pictures, the curing report): a
// sequential map from dark blue (0) through teal, yellow-green and orange to
// dark red (1), light in the middle so that it reads on a phone and in grey.
inline constexpr ColourStop kColourStops[] = {
    {0.00, 35, 23, 110},  {0.20, 33, 102, 172}, {0.40, 34, 168, 160},
    {0.60, 180, 214, 70}, {0.80, 245, 150, 40}, {1.00, 170, 20, 30},
};

// The colour of 'value' on a scale from 'min' to 'max' (clamped outside, NaN
// at 'min', every value in the middle of a scale that is not increasing):
// the stops, linearly interpolated in RGB. {red, green, blue}.
std::array<uint8_t, 3> ColourOf(double value, double min, double max);

}  // namespace common
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_COMMON_COLOUR_MAP_H_
