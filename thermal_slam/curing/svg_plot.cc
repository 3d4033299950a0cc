#include "thermal_slam/curing/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_format.h"
#include "thermal_slam/curing/colour_scale.h"

namespace thermal_slam {
namespace curing {
namespace {

// Layout of the drawing in SVG user units (the viewBox); the browser scales it.
constexpr double kWidth = 640.;
constexpr double kPlotTop = 16.;
constexpr double kPlotHeight = 230.;
constexpr double kLeft = 52.;
constexpr double kRight = 14.;
constexpr double kAxisLabelSpace = 44.;
constexpr double kLegendRowHeight = 22.;
constexpr int kTargetTicks = 6;

}  // namespace

std::string HtmlEscape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string SvgTimeSeriesPlot(const std::vector<PlotSeries>& series,
                              const std::string& x_label,
                              const std::string& y_label,
                              std::optional<double> threshold,
                              const std::string& threshold_label) {
  std::vector<double> xs, ys;
  for (const PlotSeries& s : series) {
    for (const auto& [x, y] : s.line) xs.push_back(x), ys.push_back(y);
    for (const auto& [x, y] : s.samples) xs.push_back(x), ys.push_back(y);
  }
  if (threshold.has_value()) ys.push_back(*threshold);
  // Ranges: at least one unit wide, with a little air above and below.
  const ColourScale x_range = ScaleOf(xs, 1.);
  ColourScale y_range = ScaleOf(ys, 1.);
  const double y_pad = 0.08 * (y_range.max - y_range.min);
  y_range = {y_range.min - y_pad, y_range.max + y_pad};
  const double plot_width = kWidth - kLeft - kRight;
  const auto px = [&](double x) {
    return kLeft + (x - x_range.min) / (x_range.max - x_range.min) * plot_width;
  };
  const auto py = [&](double y) {
    return kPlotTop +
           (y_range.max - y) / (y_range.max - y_range.min) * kPlotHeight;
  };
  const int legend_rows = static_cast<int>((series.size() + 1) / 2);
  const double height = kPlotTop + kPlotHeight + kAxisLabelSpace +
                        legend_rows * kLegendRowHeight + 4.;
  std::string svg = absl::StrFormat(
      "<svg class=\"plot\" viewBox=\"0 0 %.0f %.0f\" "
      "xmlns=\"http://www.w3.org/2000/svg\" role=\"img\" "
      "font-family=\"sans-serif\" font-size=\"13\">\n",
      kWidth, height);
  absl::StrAppendFormat(&svg,
                        "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" "
                        "height=\"%.1f\" fill=\"#fff\" stroke=\"#999\"/>\n",
                        kLeft, kPlotTop, plot_width, kPlotHeight);
  for (const double t : y_range.Ticks(kTargetTicks)) {
    absl::StrAppendFormat(
        &svg,
        "<line x1=\"%.1f\" x2=\"%.1f\" y1=\"%.1f\" y2=\"%.1f\" "
        "stroke=\"#e3e3e3\"/><text x=\"%.1f\" y=\"%.1f\" "
        "text-anchor=\"end\">%g</text>\n",
        kLeft, kLeft + plot_width, py(t), py(t), kLeft - 5., py(t) + 4., t);
  }
  for (const double t : x_range.Ticks(kTargetTicks)) {
    absl::StrAppendFormat(
        &svg,
        "<line x1=\"%.1f\" x2=\"%.1f\" y1=\"%.1f\" y2=\"%.1f\" "
        "stroke=\"#e3e3e3\"/><text x=\"%.1f\" y=\"%.1f\" "
        "text-anchor=\"middle\">%g</text>\n",
        px(t), px(t), kPlotTop, kPlotTop + kPlotHeight, px(t),
        kPlotTop + kPlotHeight + 16., t);
  }
  absl::StrAppendFormat(
      &svg,
      "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%s</text>\n"
      "<text x=\"12\" y=\"%.1f\" text-anchor=\"middle\" "
      "transform=\"rotate(-90 12 %.1f)\">%s</text>\n",
      kLeft + 0.5 * plot_width, kPlotTop + kPlotHeight + 34.,
      HtmlEscape(x_label), kPlotTop + 0.5 * kPlotHeight,
      kPlotTop + 0.5 * kPlotHeight, HtmlEscape(y_label));
  if (threshold.has_value()) {
    absl::StrAppendFormat(
        &svg,
        "<line x1=\"%.1f\" x2=\"%.1f\" y1=\"%.1f\" y2=\"%.1f\" "
        "stroke=\"#c00\" stroke-dasharray=\"6 4\"/><text x=\"%.1f\" "
        "y=\"%.1f\" text-anchor=\"end\" fill=\"#c00\">%s</text>\n",
        kLeft, kLeft + plot_width, py(*threshold), py(*threshold),
        kLeft + plot_width - 4., py(*threshold) - 4.,
        HtmlEscape(threshold_label));
  }
  for (const PlotSeries& s : series) {
    std::string measured, assumed;
    for (size_t i = 0; i < s.line.size(); ++i) {
      const auto& [x, y] = s.line[i];
      const bool is_assumed =
          s.assumed_until_x.has_value() && x < *s.assumed_until_x;
      std::string& path = is_assumed ? assumed : measured;
      absl::StrAppendFormat(&path, "%s%.1f,%.1f ", path.empty() ? "M" : "L",
                            px(x), py(y));
      // The assumed part ends where the measured part begins.
      if (is_assumed && i + 1 < s.line.size() &&
          !(s.line[i + 1].first < *s.assumed_until_x)) {
        absl::StrAppendFormat(&assumed, "L%.1f,%.1f ", px(s.line[i + 1].first),
                              py(s.line[i + 1].second));
      }
    }
    if (!assumed.empty()) {
      absl::StrAppendFormat(&svg,
                            "<path d=\"%s\" fill=\"none\" stroke=\"%s\" "
                            "stroke-width=\"2\" stroke-dasharray=\"3 4\"/>\n",
                            assumed, s.colour);
    }
    if (!measured.empty()) {
      absl::StrAppendFormat(
          &svg,
          "<path d=\"%s\" fill=\"none\" stroke=\"%s\" stroke-width=\"2.5\"/>\n",
          measured, s.colour);
    }
    for (const auto& [x, y] : s.samples) {
      absl::StrAppendFormat(&svg,
                            "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" "
                            "fill=\"%s\" stroke=\"#fff\"/>\n",
                            px(x), py(y), s.colour);
    }
  }
  const double legend_top = kPlotTop + kPlotHeight + kAxisLabelSpace;
  for (size_t i = 0; i < series.size(); ++i) {
    const double x = kLeft + (i % 2) * 0.5 * plot_width;
    const double y = legend_top + (i / 2) * kLegendRowHeight + 12.;
    absl::StrAppendFormat(&svg,
                          "<rect x=\"%.1f\" y=\"%.1f\" width=\"18\" "
                          "height=\"4\" fill=\"%s\"/><text x=\"%.1f\" "
                          "y=\"%.1f\">%s</text>\n",
                          x, y - 4., series[i].colour, x + 24., y + 1.,
                          HtmlEscape(series[i].label));
  }
  return svg + "</svg>\n";
}

}  // namespace curing
}  // namespace thermal_slam
