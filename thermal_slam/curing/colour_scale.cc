#include "thermal_slam/curing/colour_scale.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_format.h"
#include "common/colour_map.h"

namespace thermal_slam {
namespace curing {
std::array<unsigned char, 3> ColourScale::Rgb(double value) const {
  return common::ColourOf(value, min, max);
}

std::string ColourScale::CssGradient() const {
  std::string css = "linear-gradient(to right";
  for (const common::ColourStop& stop : common::kColourStops) {
    absl::StrAppendFormat(&css, ", rgb(%d,%d,%d) %d%%",
                          static_cast<int>(stop.r), static_cast<int>(stop.g),
                          static_cast<int>(stop.b),
                          static_cast<int>(std::lround(stop.at * 100.)));
  }
  return css + ")";
}

std::vector<double> ColourScale::Ticks(int count) const {
  std::vector<double> ticks;
  if (!(max > min) || count < 2) return {min, max};
  const double raw = (max - min) / (count - 1);
  const double magnitude = std::pow(10., std::floor(std::log10(raw)));
  double step = magnitude;
  for (const double m : {1., 2., 2.5, 5., 10.}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  for (double t = std::ceil(min / step - 1e-9) * step; t <= max + 1e-9 * step;
       t += step) {
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0. : t);
  }
  return ticks;
}

ColourScale ScaleOf(const std::vector<double>& values, double min_span) {
  ColourScale scale{0., 1.};
  bool any = false;
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    if (!any) scale = {v, v};
    scale.min = std::min(scale.min, v);
    scale.max = std::max(scale.max, v);
    any = true;
  }
  if (scale.max - scale.min < min_span) {
    const double mid = 0.5 * (scale.min + scale.max);
    scale = {mid - 0.5 * min_span, mid + 0.5 * min_span};
  }
  return scale;
}

}  // namespace curing
}  // namespace thermal_slam
