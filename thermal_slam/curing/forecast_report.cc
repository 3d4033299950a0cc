#include "thermal_slam/curing/forecast_report.h"

#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_replace.h"
#include "thermal_slam/curing/pour_time.h"
#include "thermal_slam/curing/svg_plot.h"
#include "thermal_slam/curing/temperature_history.h"

namespace thermal_slam {
namespace curing {
namespace {

// "26 h" or "3.5 days".
std::string Duration(double hours) {
  hours = std::abs(hours);
  if (hours < 48.) return absl::StrFormat("%.0f h", hours);
  return absl::StrFormat("%.1f days", hours / 24.);
}

std::string Csv(const std::optional<common::Time>& time) {
  return time.has_value() ? FormatIsoTime(*time) : "";
}

std::string Quoted(const std::string& text) {
  return absl::StrCat("\"", absl::StrReplaceAll(text, {{"\"", "\"\""}}), "\"");
}

std::string StateName(ForecastState state) {
  switch (state) {
    case ForecastState::kNoData:
      return "no data";
    case ForecastState::kReached:
      return "reached";
    case ForecastState::kForecast:
      return "forecast";
  }
  return "";
}

}  // namespace

const char kForecastCsvHeader[] =
    "wall_id,wall,status,points,measured,reached,ready,expected,earliest,"
    "latest,planned,reason";
const char kPointForecastCsvHeader[] =
    "point_id,wall_id,state,expected,earliest,latest";

std::string StatusColour(WallStatus status) {
  switch (status) {
    case WallStatus::kReady:
      return "#1a9850";
    case WallStatus::kOnTrack:
      return "#4575b4";
    case WallStatus::kAtRisk:
      return "#f08c00";
    case WallStatus::kAlert:
      return "#d73027";
    case WallStatus::kNoData:
      return "#9e9e9e";
  }
  return "#9e9e9e";
}

std::string FormatForecastTime(const std::optional<common::Time>& time,
                               const SiteForecast& forecast) {
  if (!time.has_value()) {
    return absl::StrCat(
        "not within ",
        Duration(HoursBetween(forecast.evaluation_time, forecast.horizon_end)));
  }
  const double hours = HoursBetween(forecast.evaluation_time, *time);
  return absl::StrCat(FormatIsoTime(*time), " (",
                      hours >= 0. ? absl::StrCat("in ", Duration(hours))
                                  : absl::StrCat(Duration(hours), " ago"),
                      ")");
}

std::string ReadinessValue(const WallForecast& wall,
                           const SiteForecast& forecast) {
  if (wall.num_measured == 0) return "no data";
  if (wall.ready) {
    return absl::StrCat("ready since ", FormatIsoTime(*wall.expected));
  }
  if (!wall.expected.has_value()) {
    return FormatForecastTime(std::nullopt, forecast);
  }
  return absl::StrCat("expected ", FormatForecastTime(wall.expected, forecast));
}

std::string ReadinessSection(const SiteSeries& site,
                             const SiteForecast& forecast,
                             const proto::CuringOptions& options) {
  const auto& f = options.forecast();
  std::string html = absl::StrCat(
      "<section id=\"readiness\"><h2>Readiness: ",
      HtmlEscape(forecast.required_strength),
      "</h2>\n<div class=\"scroll\"><table><tr><th>wall</th><th>status</th>"
      "<th>ready / expected (UTC)</th><th>band</th><th>points reached</th>"
      "<th>why</th></tr>\n");
  for (size_t w = 0; w < site.walls.size(); ++w) {
    const Wall& wall = site.walls[w];
    const WallForecast& r = forecast.walls[w];
    const std::string band =
        r.ready || r.num_measured == 0
            ? "-"
            : absl::StrCat(r.earliest.has_value() ? FormatIsoTime(*r.earliest)
                                                  : std::string("-"),
                           " – ",
                           r.latest.has_value() ? FormatIsoTime(*r.latest)
                                                : std::string("beyond"));
    absl::StrAppendFormat(
        &html,
        "<tr><td><a href=\"#wall-%d\">%s</a></td><td><span class=\"status\" "
        "style=\"background:%s\">%s</span></td><td>%s</td><td>%s</td>"
        "<td>%d / %d</td><td>%s</td></tr>\n",
        wall.id, HtmlEscape(wall.name), StatusColour(r.status),
        WallStatusName(r.status), HtmlEscape(ReadinessValue(r, forecast)), band,
        r.num_reached, r.num_measured, HtmlEscape(r.reason));
  }
  absl::StrAppendFormat(
      &html,
      "</table></div>\n<p class=\"note\">A wall is ready when %g %% of its "
      "measured points reached %s (its slowest %g %% decide). Points not yet "
      "there: from their latest sample, %s; the band is the earliest and "
      "latest of that %g °C warmer and colder and of the maturity rate each "
      "point showed over its latest %d samples, each with the most and the "
      "least maturity the unmeasured time between the pour and the point's "
      "first sample allows (a ramp from the placement temperature, or the "
      "first sample held). Forecasts reach %s after the latest session.%s"
      "</p>\n</section>\n",
      100. * f.wall_fraction(), HtmlEscape(forecast.required_strength),
      100. * (1. - f.wall_fraction()), HtmlEscape(forecast.assumption),
      f.temperature_uncertainty(), f.rate_samples(),
      Duration(f.horizon_hours()),
      f.planned_hours_after_pour() > 0.
          ? absl::StrFormat(" The plan needs each wall ready %g h after its "
                            "pour.",
                            f.planned_hours_after_pour())
          : "");
  return html;
}

std::vector<double> HoursToStrength(const std::vector<size_t>& point_indices,
                                    const SiteForecast& forecast) {
  std::vector<double> hours;
  for (const size_t i : point_indices) {
    const PointForecast& p = forecast.points[i];
    if (p.state == ForecastState::kReached) {
      hours.push_back(0.);
    } else if (p.state == ForecastState::kForecast && p.expected.has_value()) {
      hours.push_back(
          std::max(0., HoursBetween(forecast.evaluation_time, *p.expected)));
    } else {
      hours.push_back(std::numeric_limits<double>::quiet_NaN());
    }
  }
  return hours;
}

std::string FormatForecastCsv(const SiteSeries& site,
                              const SiteForecast& forecast) {
  std::string csv = absl::StrCat(kForecastCsvHeader, "\n");
  for (size_t w = 0; w < site.walls.size(); ++w) {
    const WallForecast& r = forecast.walls[w];
    absl::StrAppend(&csv, site.walls[w].id, ",", Quoted(site.walls[w].name),
                    ",", WallStatusName(r.status), ",", r.num_points, ",",
                    r.num_measured, ",", r.num_reached, ",", r.ready ? 1 : 0,
                    ",", Csv(r.expected), ",", Csv(r.earliest), ",",
                    Csv(r.latest), ",", Csv(r.planned), ",", Quoted(r.reason),
                    "\n");
  }
  return csv;
}

std::string FormatPointForecastCsv(const SiteSeries& site,
                                   const SiteForecast& forecast) {
  std::string csv = absl::StrCat(kPointForecastCsvHeader, "\n");
  for (size_t i = 0; i < site.points.size(); ++i) {
    const PointForecast& p = forecast.points[i];
    absl::StrAppend(&csv, site.points[i].id, ",", site.points[i].wall_id, ",",
                    StateName(p.state), ",", Csv(p.expected), ",",
                    Csv(p.earliest), ",", Csv(p.latest), "\n");
  }
  return csv;
}

}  // namespace curing
}  // namespace thermal_slam
