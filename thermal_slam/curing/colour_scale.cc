#include "thermal_slam/curing/colour_scale.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_format.h"

namespace thermal_slam {
namespace curing {
namespace {

struct Stop {
  double at;
  double r, g, b;
};

// Perceptually ordered stops (light in the middle reads well on a phone).
constexpr Stop kStops[] = {
    {0.00, 35, 23, 110},  {0.20, 33, 102, 172}, {0.40, 34, 168, 160},
    {0.60, 180, 214, 70}, {0.80, 245, 150, 40}, {1.00, 170, 20, 30},
};
constexpr int kNumStops = sizeof(kStops) / sizeof(kStops[0]);

}  // namespace

std::array<unsigned char, 3> ColourScale::Rgb(double value) const {
  double s = max > min ? (value - min) / (max - min) : 0.5;
  s = std::clamp(std::isfinite(s) ? s : 0., 0., 1.);
  int i = 1;
  while (i < kNumStops - 1 && kStops[i].at < s) ++i;
  const Stop& a = kStops[i - 1];
  const Stop& b = kStops[i];
  const double f = (s - a.at) / (b.at - a.at);
  const auto mix = [f](double x, double y) {
    return static_cast<unsigned char>(std::lround(x + f * (y - x)));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

std::string ColourScale::CssGradient() const {
  std::string css = "linear-gradient(to right";
  for (const Stop& stop : kStops) {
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
