#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_SVG_PLOT_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_SVG_PLOT_H_

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace thermal_slam {
namespace curing {

struct PlotSeries {
  std::string label;
  std::string colour;  // CSS colour
  // The interpolated history (x, y), drawn as a line; 'assumed_until_x': the
  // part with x below it is drawn dashed (not measured).
  std::vector<std::pair<double, double>> line;
  std::optional<double> assumed_until_x;
  // Measured samples, drawn as dots.
  std::vector<std::pair<double, double>> samples;
};

// An inline SVG line plot (scales to its container's width through viewBox)
// with axes, ticks, a legend, and an optional dashed horizontal threshold.
std::string SvgTimeSeriesPlot(const std::vector<PlotSeries>& series,
                              const std::string& x_label,
                              const std::string& y_label,
                              std::optional<double> threshold,
                              const std::string& threshold_label);

// HTML-escapes &, <, >, " and '.
std::string HtmlEscape(const std::string& text);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_SVG_PLOT_H_
