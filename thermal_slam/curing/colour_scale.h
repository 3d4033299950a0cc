#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_COLOUR_SCALE_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_COLOUR_SCALE_H_

#include <array>
#include <string>
#include <vector>

namespace thermal_slam {
namespace curing {

// The project's colour map (common/colour_map.h) with the range it spans. The
// same stops colour the images (RGB) and the legends (CSS gradient), so both
// agree.
struct ColourScale {
  double min = 0.;
  double max = 1.;

  // 0..255 RGB of 'value' (clamped to [min, max]).
  std::array<unsigned char, 3> Rgb(double value) const;
  // "linear-gradient(to right, #..., ...)" from min to max.
  std::string CssGradient() const;
  // Nice tick values within [min, max] (about 'count' of them).
  std::vector<double> Ticks(int count) const;
};

// A scale over the finite 'values' (or [0, 1] when there are none), widened
// to at least 'min_span' so a uniform field does not get a zero range.
ColourScale ScaleOf(const std::vector<double>& values, double min_span);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_COLOUR_SCALE_H_
