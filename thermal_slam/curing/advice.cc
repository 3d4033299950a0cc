#include "thermal_slam/curing/advice.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "thermal_slam/curing/pour_time.h"
#include "thermal_slam/curing/svg_plot.h"
#include "thermal_slam/curing/temperature_history.h"

namespace thermal_slam {
namespace curing {
namespace {

// An interpolation error of this size (degC) over a gap gives the example
// maturity error the report quotes: about what a thermal camera's accuracy
// and a day's weather leave unknown.
constexpr double kExampleError = 2.;
// Sessions that must miss a point while seeing its wall before the report
// says the camera does not reach it.
constexpr int kMissesForAProbe = 2;

// "u 1.2-3.4 m along it, 0.1-2.4 m high" over the points.
std::string Where(const SiteSeries& site, const std::vector<size_t>& points) {
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (const size_t i : points) {
    u0 = std::min(u0, site.points[i].u);
    u1 = std::max(u1, site.points[i].u);
    v0 = std::min(v0, site.points[i].v);
    v1 = std::max(v1, site.points[i].v);
  }
  return absl::StrFormat("%.1f–%.1f m along it, %.1f–%.1f m up", u0, u1, v0,
                         v1);
}

std::string Points(size_t count) {
  return absl::StrCat(count, count == 1 ? " point" : " points");
}

}  // namespace

std::string AlertAdvice(AlertKind kind,
                        const proto::CuringAlertOptions& options) {
  switch (kind) {
    case AlertKind::kBelowMinimum:
      return absl::StrFormat(
          "Below %g °C concrete gains strength slowly and young concrete can "
          "be damaged by frost (ACI 306R). Cover or heat that area, keep the "
          "formwork on, and check the night's forecast.",
          options.minimum_temperature());
    case AlertKind::kCoolingRate:
      return absl::StrFormat(
          "Cooling faster than %g °C/h, typically after stripping formwork or "
          "insulation in cold wind, cracks the surface while the core is still "
          "warm (ACI 306R, 308R). Put insulation back, strip in the warmer "
          "part "
          "of the day, or strip in stages.",
          options.max_cooling_rate());
    case AlertKind::kDifferential:
      return absl::StrFormat(
          "More than %g °C between the warmest and the coldest part of one "
          "wall can crack it from the restraint of the cold part (ACI 207.1R, "
          "CIRIA C660). Insulate the cold parts (edges, corners, thin "
          "sections) rather than cooling the warm ones.",
          options.max_differential());
  }
  return "";
}

WallGaps FindWallGaps(const SiteSeries& site, const SiteAnalysis& analysis,
                      const WallSummary& summary,
                      const proto::CuringOptions& options) {
  WallGaps gaps;
  gaps.num_points = summary.num_points;
  gaps.latest_mean = summary.latest_mean;
  const double max_gap = options.interpolation().max_gap_hours();
  // The sessions that saw this wall, in time order.
  std::map<int64_t, size_t> order;
  for (size_t k = 0; k < site.sessions.size(); ++k) {
    order[site.sessions[k].id] = k;
  }
  std::set<size_t> wall_sessions;
  for (const size_t i : summary.point_indices) {
    for (const Sample& sample : site.points[i].samples) {
      wall_sessions.insert(order[sample.session_id]);
    }
  }
  common::Time stale_since = analysis.evaluation_time;
  for (const size_t i : summary.point_indices) {
    const PointAnalysis& point = analysis.points[i];
    if (point.long_gaps.empty()) continue;
    ++gaps.num_with_long_gaps;
    const bool stale = point.latest_sample_time.has_value() &&
                       HoursBetween(*point.latest_sample_time,
                                    analysis.evaluation_time) > max_gap;
    if (!stale) {
      bool between_readings = false;
      for (const TemperatureGap& gap : point.long_gaps) {
        if (point.pour_time.has_value() && gap.start == *point.pour_time) {
          ++gaps.num_late_first;
          gaps.longest_first_hours =
              std::max(gaps.longest_first_hours, gap.hours);
          continue;
        }
        between_readings = true;
        gaps.longest_past_gap_hours =
            std::max(gaps.longest_past_gap_hours, gap.hours);
      }
      gaps.num_past_only += between_readings;
      continue;
    }
    gaps.stale.push_back(i);
    const Sample& last = site.points[i].samples.back();
    if (gaps.stale_last_session < 0 ||
        order[last.session_id] > order[gaps.stale_last_session]) {
      gaps.stale_last_session = last.session_id;
      stale_since = last.time;
    }
    const int misses = static_cast<int>(
        std::count_if(wall_sessions.begin(), wall_sessions.end(),
                      [&](size_t k) { return k > order[last.session_id]; }));
    if (misses >= kMissesForAProbe) gaps.unreachable.push_back(i);
  }
  if (!gaps.stale.empty()) {
    gaps.stale_hours = HoursBetween(stale_since, analysis.evaluation_time);
  }
  return gaps;
}

std::string GapAdvice(const SiteSeries& site, const WallGaps& gaps,
                      const proto::CuringOptions& options) {
  if (gaps.num_with_long_gaps == 0) return "";
  const double max_gap = options.interpolation().max_gap_hours();
  std::string html = absl::StrFormat(
      "<h3>Long gaps</h3>\n<p class=\"note\">%s of %d went more than %g h "
      "without a reading. Between readings the temperature is interpolated, "
      "so the maturity, the strength and the forecast there are less "
      "certain.</p>\n<ul class=\"advice\">",
      Points(gaps.num_with_long_gaps), gaps.num_points, max_gap);
  if (!gaps.stale.empty()) {
    absl::StrAppendFormat(
        &html,
        "<li><b>%s not measured for %.0f h</b> (since session %d), %s: "
        "their temperature since is unknown and their forecast runs from "
        "that old reading. <b>Add a session</b> that drives past this "
        "part of the wall.</li>",
        Points(gaps.stale.size()), gaps.stale_hours, gaps.stale_last_session,
        Where(site, gaps.stale));
  }
  if (!gaps.unreachable.empty()) {
    absl::StrAppendFormat(
        &html,
        "<li><b>%s missed by %d or more later sessions</b> that saw the rest "
        "of the wall, %s: the camera does not reach them (props, formwork, "
        "stored material?). Clear the view, or <b>place a contact probe</b> "
        "(a thermocouple or logger) there.</li>",
        Points(gaps.unreachable.size()), kMissesForAProbe,
        Where(site, gaps.unreachable));
  }
  if (gaps.num_late_first > 0) {
    absl::StrAppendFormat(
        &html,
        "<li>%s had %s first reading long after the pour (up to %.0f h): "
        "the maturity before it is assumed (%s), which the forecast's band "
        "spans. Next time, start the sessions within %g h of the pour.</li>",
        Points(gaps.num_late_first), gaps.num_late_first == 1 ? "its" : "their",
        gaps.longest_first_hours,
        proto::CuringInterpolationOptions::BeforeFirstSample_Name(
            options.interpolation().before_first_sample()),
        max_gap);
  }
  if (gaps.num_past_only > 0) {
    const double rate =
        std::max(1., gaps.latest_mean - options.maturity().datum_temperature());
    const double error = kExampleError * gaps.longest_past_gap_hours;
    absl::StrAppendFormat(
        &html,
        "<li>%s had a gap between readings in the past only (the longest "
        "%.0f h). An error of "
        "%g °C over it is about %.0f °C·h of maturity, some %.0f h of curing "
        "at this wall's latest temperature. Nothing to do now; keep sessions "
        "at most %g h apart.</li>",
        Points(gaps.num_past_only), gaps.longest_past_gap_hours, kExampleError,
        error, error / rate, max_gap);
  }
  absl::StrAppend(&html, "</ul>\n");
  return html;
}

std::string ActionsSection(const SiteSeries& site, const SiteAnalysis& analysis,
                           const SiteForecast& forecast,
                           const std::vector<WallSummary>& summaries,
                           const proto::CuringOptions& options) {
  std::vector<std::string> items;
  for (size_t w = 0; w < summaries.size(); ++w) {
    const Wall& wall = site.walls[w];
    const std::string link =
        absl::StrFormat("<a href=\"#wall-%d\">%d %s</a>", wall.id, w + 1,
                        HtmlEscape(wall.name));
    if (forecast.walls[w].status == WallStatus::kAlert) {
      std::set<AlertKind> kinds;
      for (const Alert& alert : analysis.alerts) {
        if (alert.wall_id == wall.id &&
            alert.session_id == summaries[w].latest_session_id) {
          kinds.insert(alert.kind);
        }
      }
      std::string names;
      for (const AlertKind kind : kinds) {
        absl::StrAppend(&names, names.empty() ? "" : ", ", AlertKindName(kind));
      }
      items.push_back(absl::StrCat(
          link, ": ", HtmlEscape(forecast.walls[w].reason), " (", names, "). ",
          AlertAdvice(*kinds.begin(), options.alerts())));
    }
    const WallGaps gaps = FindWallGaps(site, analysis, summaries[w], options);
    if (!gaps.unreachable.empty()) {
      items.push_back(absl::StrFormat(
          "%s: %s the camera has not reached for %d sessions (%s): place a "
          "contact probe or clear the view.",
          link, Points(gaps.unreachable.size()), kMissesForAProbe,
          Where(site, gaps.unreachable)));
    } else if (!gaps.stale.empty()) {
      items.push_back(absl::StrFormat(
          "%s: %s not measured for %.0f h: add a session that covers them.",
          link, Points(gaps.stale.size()), gaps.stale_hours));
    }
  }
  std::string html = "<section id=\"actions\"><h2>What to do</h2>\n";
  if (items.empty()) {
    absl::StrAppendFormat(
        &html,
        "<p>Nothing urgent: no alert in the latest sessions and every point "
        "was measured within %g h.</p>\n",
        options.interpolation().max_gap_hours());
  } else {
    absl::StrAppend(&html, "<ul class=\"advice\">");
    for (const std::string& item : items) {
      absl::StrAppend(&html, "<li>", item, "</li>");
    }
    absl::StrAppend(&html, "</ul>\n");
  }
  absl::StrAppend(&html, "</section>\n");
  return html;
}

}  // namespace curing
}  // namespace thermal_slam
