#include "thermal_slam/curing/curing_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "thermal_slam/curing/advice.h"
#include "thermal_slam/curing/colour_scale.h"
#include "thermal_slam/curing/forecast.h"
#include "thermal_slam/curing/forecast_report.h"
#include "thermal_slam/curing/points_csv.h"
#include "thermal_slam/curing/pour_time.h"
#include "thermal_slam/curing/site_analysis.h"
#include "thermal_slam/curing/site_plan.h"
#include "thermal_slam/curing/strength.h"
#include "thermal_slam/curing/svg_plot.h"
#include "thermal_slam/curing/view3d.h"
#include "thermal_slam/curing/wall_image.h"
#include "thermal_slam/curing/wall_summary.h"

namespace thermal_slam {
namespace curing {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Colour scales are at least this wide, so a uniform field still has a scale
// (degC, degC h, MPa).
constexpr double kMinTemperatureSpan = 1.;
constexpr double kMinMaturitySpan = 10.;
constexpr double kMinStrengthSpan = 1.;
constexpr double kMinForecastSpan = 1.;
constexpr int kLegendTicks = 5;
// Plot colours: hottest, coldest, then the alert points.
const char* const kPlotColours[] = {"#c0392b", "#2166ac", "#7b3294", "#1b7837",
                                    "#e08214", "#542788", "#8c510a", "#01665e"};

constexpr char kStyle[] = R"css(
:root { font-family: system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; }
body { margin: 0; background: #f4f4f2; color: #222; line-height: 1.4; }
main { max-width: 900px; margin: 0 auto; padding: 12px; }
h1 { font-size: 1.4em; margin: 0.3em 0; }
h2 { font-size: 1.2em; margin: 0 0 0.4em 0; }
h3 { font-size: 1em; margin: 1em 0 0.3em 0; }
section { background: #fff; border-radius: 10px; padding: 12px;
          margin: 12px 0; box-shadow: 0 1px 3px rgba(0,0,0,0.12); }
.facts { display: flex; flex-wrap: wrap; gap: 8px; margin: 0.5em 0; }
.fact { background: #eef2f5; border-radius: 8px; padding: 6px 10px;
        min-width: 8em; flex: 1 1 8em; }
.fact b { display: block; font-size: 1.15em; }
.fact.warn { background: #fde8e4; }
.fact.ok { background: #e6f4ea; }
svg.plan { width: 100%; height: auto; display: block; border-radius: 6px;
           max-height: 80vh; }
svg.plan a:hover line, svg.plan a:focus line { stroke-opacity: 0.7; }
.plan-legend { display: flex; flex-wrap: wrap; gap: 4px 12px; margin: 6px 0;
               font-size: 0.85em; }
.plan-legend i { display: inline-block; width: 1.6em; height: 0.5em;
                 border-radius: 2px; margin-right: 4px; vertical-align: middle; }
.num { display: inline-block; min-width: 1.5em; text-align: center;
       color: #fff; border-radius: 1em; padding: 0 4px; font-size: 0.9em; }
.status { color: #fff; border-radius: 4px; padding: 1px 6px;
          font-size: 0.8em; font-weight: 600; white-space: nowrap; }
.view3d-box { position: relative; }
#view3d-canvas { display: block; width: 100%; border-radius: 6px;
                 touch-action: none; background: #1f2328; }
#view3d-tip { position: absolute; background: rgba(0,0,0,0.78); color: #fff;
              font-size: 0.8em; padding: 2px 6px; border-radius: 4px;
              pointer-events: none; white-space: nowrap; }
.view3d-range { display: flex; justify-content: space-between;
                font-size: 0.8em; }
.view3d-controls { margin: 0 0 6px 0; font-size: 0.9em; }
body.only-3d main > *:not(#view3d) { display: none; }
ul.advice { padding-left: 1.2em; margin: 0.4em 0; font-size: 0.9em; }
ul.advice li { margin: 0.25em 0; }
@page { size: A4; margin: 12mm; }
@media print {
  body { background: #fff; }
  main { max-width: none; padding: 0; }
  section { box-shadow: none; border: 1px solid #ccc; break-inside: avoid-page; }
  section[id^="wall-"] { break-inside: auto; }
  img.wall, svg.plot, svg.plan { break-inside: avoid; }
  .scroll { overflow: visible; }
  th, td { white-space: normal; }
}
.warning { background: #fde8e4; border-left: 4px solid #c0392b;
           padding: 6px 10px; border-radius: 4px; }
img.wall { width: 100%; height: auto; image-rendering: pixelated;
           border: 1px solid #bbb; display: block; }
.legend { margin: 4px 0 2px 0; }
.bar { height: 12px; border-radius: 3px; border: 1px solid #999; }
.ticks { position: relative; height: 1.3em; font-size: 0.8em; }
.ticks span { position: absolute; transform: translateX(-50%); }
.note { font-size: 0.85em; color: #555; }
.scroll { overflow-x: auto; -webkit-overflow-scrolling: touch; }
table { border-collapse: collapse; font-size: 0.85em; width: 100%; }
th, td { padding: 4px 6px; border-bottom: 1px solid #ddd; text-align: left;
         white-space: nowrap; }
th { background: #f0f0f0; }
svg.plot { width: 100%; height: auto; display: block; }
.swatch { display: inline-block; width: 1em; height: 1em;
          vertical-align: middle; border: 1px solid #999; }
)css";

// Images are checked after loading (tests read the counts back with
// chromium --dump-dom).
constexpr char kImageCheckScript[] = R"js(
<script>
window.addEventListener('load', function () {
  var images = document.images, decoded = 0;
  for (var i = 0; i < images.length; i++) {
    if (images[i].complete && images[i].naturalWidth > 0) decoded++;
  }
  document.body.setAttribute('data-images-total', images.length);
  document.body.setAttribute('data-images-decoded', decoded);
  // Every wall of the site plan links to a section that exists.
  var links = document.querySelectorAll('svg.plan a'), targets = 0;
  for (var k = 0; k < links.length; k++) {
    var id = links[k].getAttribute('href').slice(1);
    if (document.getElementById(id)) targets++;
  }
  document.body.setAttribute('data-plan-links', links.length);
  document.body.setAttribute('data-plan-targets', targets);
  // Nothing wider than the screen (a phone scrolls tables, not the page).
  document.body.setAttribute('data-page-overflow',
      document.documentElement.scrollWidth > window.innerWidth ? 1 : 0);
});
</script>
)js";

std::string Legend(const ColourScale& scale, const std::string& unit) {
  std::string html = absl::StrFormat(
      "<div class=\"legend\"><div class=\"bar\" style=\"background:%s\"></div>"
      "<div class=\"ticks\">",
      scale.CssGradient());
  for (const double t : scale.Ticks(kLegendTicks)) {
    const double at = 100. * (t - scale.min) / (scale.max - scale.min);
    absl::StrAppendFormat(&html, "<span style=\"left:%.1f%%\">%g</span>", at,
                          t);
  }
  absl::StrAppend(&html, "</div><div class=\"note\">", HtmlEscape(unit),
                  " &middot; <span class=\"swatch\" "
                  "style=\"background:#bebebe\"></span> no value &middot; "
                  "<span class=\"swatch\" style=\"background:#eeeeee\"></span> "
                  "no measurement point</div></div>\n");
  return html;
}

// 'pinned' overrides the data range when the options give one.
ColourScale PickScale(const std::vector<double>& values, double min_span,
                      bool pinned, double pinned_min, double pinned_max) {
  if (pinned) return {pinned_min, pinned_max};
  return ScaleOf(values, min_span);
}

absl::StatusOr<std::string> Figure(
    const Wall& wall, const std::vector<const MeasurementPoint*>& points,
    const std::vector<double>& values, const ColourScale& scale,
    const std::vector<WallMarker>& markers,
    const proto::CuringReportOptions& options, const std::string& title,
    const std::string& unit, const std::string& note) {
  const cv::Mat image =
      RenderWallImage(wall, points, values, scale, markers, options);
  absl::StatusOr<std::string> uri = PngDataUri(image);
  if (!uri.ok()) return uri.status();
  return absl::StrCat(
      "<h3>", HtmlEscape(title), "</h3>\n<img class=\"wall\" alt=\"",
      HtmlEscape(title), " of ", HtmlEscape(wall.name), "\" src=\"", *uri,
      "\">\n", Legend(scale, unit), note.empty() ? "" : "<p class=\"note\">",
      note, note.empty() ? "" : "</p>\n");
}

std::string Fact(const std::string& label, const std::string& value,
                 const std::string& css_class) {
  return absl::StrCat("<div class=\"fact ", css_class, "\">", HtmlEscape(label),
                      "<b>", HtmlEscape(value), "</b></div>");
}

// Hours from the wall's pour (or the site's first session) for plots.
struct TimeAxis {
  common::Time origin;
  std::string label;
  double operator()(common::Time t) const { return HoursBetween(origin, t); }
};

PlotSeries SeriesOf(const MeasurementPoint& point, const PointAnalysis& result,
                    const TimeAxis& axis, const std::string& label,
                    const std::string& colour) {
  PlotSeries series;
  series.label = label;
  series.colour = colour;
  for (const TemperatureKnot& knot : result.history.knots()) {
    series.line.emplace_back(axis(knot.time), knot.temperature);
  }
  if (!result.history.empty() && !result.history.knots().front().measured &&
      result.history.knots().size() > 1) {
    series.assumed_until_x = axis(result.history.knots()[1].time);
  }
  for (const Sample& sample : point.samples) {
    series.samples.emplace_back(axis(sample.time), sample.temperature);
  }
  return series;
}

std::string AlertValue(const Alert& alert) {
  switch (alert.kind) {
    case AlertKind::kBelowMinimum:
      return absl::StrFormat("%.1f &deg;C &lt; %.1f", alert.value,
                             alert.threshold);
    case AlertKind::kCoolingRate:
      return absl::StrFormat("%.2f &deg;C/h &gt; %.2f", alert.value,
                             alert.threshold);
    case AlertKind::kDifferential:
      return absl::StrFormat("%.1f &deg;C &gt; %.1f (warmest: point %d)",
                             alert.value, alert.threshold,
                             alert.other_point_id);
  }
  return "";
}

absl::StatusOr<std::string> WallSection(
    const SiteSeries& site, const SiteAnalysis& analysis,
    const SiteForecast& forecast, const WallSummary& summary, const Wall& wall,
    const WallForecast& readiness, size_t number,
    const proto::CuringOptions& options) {
  const proto::CuringReportOptions& report = options.report();
  std::vector<const MeasurementPoint*> points;
  std::vector<double> latest, maturity, strength;
  for (const size_t i : summary.point_indices) {
    const MeasurementPoint& point = site.points[i];
    const PointAnalysis& result = analysis.points[i];
    points.push_back(&point);
    const bool in_latest =
        !point.samples.empty() &&
        point.samples.back().session_id == summary.latest_session_id;
    latest.push_back(in_latest ? point.samples.back().temperature : kNaN);
    maturity.push_back(result.latest_maturity.has_value()
                           ? result.latest_maturity->temperature_time_factor
                           : kNaN);
    strength.push_back(result.latest_strength.value_or(kNaN));
  }

  // Alerts of this wall: the first max_alerts_listed_per_wall get a number
  // and a marker on the temperature image.
  std::vector<const Alert*> alerts;
  for (const Alert& alert : analysis.alerts) {
    if (alert.wall_id == wall.id) alerts.push_back(&alert);
  }
  const size_t listed =
      std::min<size_t>(alerts.size(), report.max_alerts_listed_per_wall());
  // One ring per point, labelled with its first alert's number.
  std::vector<WallMarker> markers;
  std::set<int64_t> marked;
  for (size_t k = 0; k < listed; ++k) {
    if (!marked.insert(alerts[k]->point_id).second) continue;
    markers.push_back({alerts[k]->u, alerts[k]->v, absl::StrCat(k + 1)});
  }

  std::string html = absl::StrCat(
      "<section id=\"wall-", wall.id,
      "\"><h2><span class=\"num\" "
      "style=\"background:",
      StatusColour(readiness.status), "\">", number + 1, "</span> ",
      HtmlEscape(wall.name), " <span class=\"status\" style=\"background:",
      StatusColour(readiness.status), "\">", WallStatusName(readiness.status),
      "</span></h2>\n");
  const int num_alerts = static_cast<int>(alerts.size());
  absl::StrAppend(
      &html, "<div class=\"facts\">",
      Fact("points", absl::StrCat(summary.num_points), ""),
      Fact("latest T min/mean/max",
           summary.latest_count == 0
               ? "-"
               : absl::StrFormat("%.1f / %.1f / %.1f °C", summary.latest_min,
                                 summary.latest_mean, summary.latest_max),
           ""),
      Fact("maturity",
           summary.maturity_count == 0
               ? "-"
               : absl::StrFormat("%.0f – %.0f °C·h", summary.maturity_min,
                                 summary.maturity_max),
           ""),
      Fact(absl::StrFormat("at %.1f MPa", RequiredStrength(options.strength())),
           absl::StrCat(summary.num_at_strength, " / ", summary.num_points),
           summary.num_at_strength == summary.num_points ? "ok" : ""),
      Fact(absl::StrFormat("ready (%.1f MPa)",
                           RequiredStrength(options.strength())),
           ReadinessValue(readiness, forecast),
           readiness.status == WallStatus::kReady ? "ok" : ""),
      Fact("alerts", absl::StrCat(num_alerts), num_alerts > 0 ? "warn" : "ok"),
      Fact("points with long gaps", absl::StrCat(summary.num_long_gaps),
           summary.num_long_gaps > 0 ? "warn" : ""),
      "</div>\n");

  const ColourScale t_scale =
      PickScale(latest, kMinTemperatureSpan, report.has_temperature_scale_min(),
                report.temperature_scale_min(), report.temperature_scale_max());
  const std::string session_note =
      summary.latest_session_id < 0
          ? "No session saw this wall."
          : absl::StrCat("Session ", summary.latest_session_id,
                         "; grey points were not seen in it. Rings: alerts "
                         "(numbers as in the table below).");
  absl::StatusOr<std::string> figure =
      Figure(wall, points, latest, t_scale, markers, report,
             "Latest temperature", "°C", session_note);
  if (!figure.ok()) return figure.status();
  html += *figure;

  const ColourScale m_scale =
      PickScale(maturity, kMinMaturitySpan, report.has_maturity_scale_min(),
                report.maturity_scale_min(), report.maturity_scale_max());
  figure = Figure(wall, points, maturity, m_scale, {}, report,
                  "Maturity (Nurse–Saul)",
                  absl::StrFormat("°C·h above T0 = %g °C, at each point's "
                                  "latest sample",
                                  options.maturity().datum_temperature()),
                  "");
  if (!figure.ok()) return figure.status();
  html += *figure;

  const ColourScale s_scale = ScaleOf(strength, kMinStrengthSpan);
  std::optional<common::Time> first_reached, last_reached;
  for (const size_t i : summary.point_indices) {
    const auto& reached = analysis.points[i].required_strength_time;
    if (!reached.has_value()) continue;
    if (!first_reached.has_value() || *reached < *first_reached) {
      first_reached = reached;
    }
    if (!last_reached.has_value() || *reached > *last_reached) {
      last_reached = reached;
    }
  }
  std::string strength_note = absl::StrFormat(
      "%d of %d points reached the required %s", summary.num_at_strength,
      summary.num_points, DescribeRequiredStrength(options.strength()));
  if (first_reached.has_value()) {
    absl::StrAppend(&strength_note, " (first ", FormatIsoTime(*first_reached),
                    ", last ", FormatIsoTime(*last_reached), ")");
  }
  absl::StrAppend(&strength_note, ".");
  figure = Figure(wall, points, strength, s_scale, {}, report,
                  "Estimated strength", "MPa", HtmlEscape(strength_note));
  if (!figure.ok()) return figure.status();
  html += *figure;

  // Where the wall is still short of the strength: hours to go per point.
  if (readiness.num_reached < readiness.num_measured) {
    const std::vector<double> hours =
        HoursToStrength(summary.point_indices, forecast);
    figure = Figure(
        wall, points, hours, ScaleOf(hours, kMinForecastSpan), {}, report,
        absl::StrFormat("Expected hours until %.1f MPa",
                        RequiredStrength(options.strength())),
        "h after the latest session (0: reached)",
        HtmlEscape(absl::StrCat("Why the status: ", readiness.reason,
                                ". Grey: not measured, or not within the "
                                "forecast horizon.")));
    if (!figure.ok()) return figure.status();
    html += *figure;
  }

  // Alerts.
  absl::StrAppend(&html, "<h3>Alerts</h3>\n");
  if (alerts.empty()) {
    absl::StrAppend(&html, "<p class=\"note\">None.</p>\n");
  } else {
    absl::StrAppend(&html,
                    "<div class=\"scroll\"><table><tr><th>#</th><th>kind</th>"
                    "<th>point</th><th>u, v (m)</th><th>x, y, z (m)</th>"
                    "<th>time (UTC)</th><th>value</th></tr>\n");
    for (size_t k = 0; k < listed; ++k) {
      const Alert& a = *alerts[k];
      absl::StrAppendFormat(
          &html,
          "<tr><td>%d</td><td>%s</td><td>%d</td><td>%.2f, %.2f</td>"
          "<td>%.2f, %.2f, %.2f</td><td>%s</td><td>%s</td></tr>\n",
          k + 1, AlertKindName(a.kind), a.point_id, a.u, a.v, a.position.x(),
          a.position.y(), a.position.z(), FormatIsoTime(a.time), AlertValue(a));
    }
    absl::StrAppend(&html, "</table></div>\n");
    if (listed < alerts.size()) {
      absl::StrAppendFormat(&html,
                            "<p class=\"note\">%d more alerts in "
                            "points.csv's series.</p>\n",
                            alerts.size() - listed);
    }
    std::set<AlertKind> kinds;
    for (const Alert* alert : alerts) kinds.insert(alert->kind);
    absl::StrAppend(&html, "<ul class=\"advice\">");
    for (const AlertKind kind : kinds) {
      absl::StrAppend(&html, "<li><b>", AlertKindName(kind),
                      "</b>: ", AlertAdvice(kind, options.alerts()), "</li>");
    }
    absl::StrAppend(&html, "</ul>\n");
  }
  absl::StrAppend(
      &html,
      GapAdvice(site, FindWallGaps(site, analysis, summary, options), options));

  // Plots: the hottest and the coldest point at the latest session, then the
  // points of the first alerts.
  std::vector<std::pair<size_t, std::string>> selected;
  int hottest = -1, coldest = -1;
  for (size_t k = 0; k < summary.point_indices.size(); ++k) {
    if (!std::isfinite(latest[k])) continue;
    if (hottest < 0 || latest[k] > latest[hottest]) hottest = k;
    if (coldest < 0 || latest[k] < latest[coldest]) coldest = k;
  }
  std::set<int64_t> plotted;
  if (hottest >= 0) {
    selected.emplace_back(summary.point_indices[hottest], "hottest");
    plotted.insert(points[hottest]->id);
  }
  if (coldest >= 0 && coldest != hottest) {
    selected.emplace_back(summary.point_indices[coldest], "coldest");
    plotted.insert(points[coldest]->id);
  }
  std::map<int64_t, size_t> index_of_point;
  for (const size_t i : summary.point_indices) {
    index_of_point[site.points[i].id] = i;
  }
  int alert_plots = 0;
  for (size_t k = 0;
       k < alerts.size() && alert_plots < report.max_alert_plots_per_wall();
       ++k) {
    if (!plotted.insert(alerts[k]->point_id).second) continue;
    selected.emplace_back(index_of_point.at(alerts[k]->point_id),
                          absl::StrCat("alert ", k + 1));
    ++alert_plots;
  }
  if (!selected.empty()) {
    const std::optional<common::Time> pour =
        analysis.points[selected.front().first].pour_time;
    const TimeAxis axis =
        pour.has_value()
            ? TimeAxis{*pour, "hours since the pour"}
            : TimeAxis{site.sessions.empty() ? common::Time()
                                             : site.sessions.front().time,
                       "hours since the first session"};
    std::vector<PlotSeries> series;
    for (size_t k = 0; k < selected.size(); ++k) {
      const auto& [i, why] = selected[k];
      series.push_back(SeriesOf(
          site.points[i], analysis.points[i], axis,
          absl::StrCat("point ", site.points[i].id, " (", why, ")"),
          kPlotColours[k % (sizeof(kPlotColours) / sizeof(kPlotColours[0]))]));
    }
    absl::StrAppend(
        &html, "<h3>Temperature of selected points</h3>\n",
        SvgTimeSeriesPlot(
            series, axis.label, "°C", options.alerts().minimum_temperature(),
            absl::StrFormat("minimum %g °C",
                            options.alerts().minimum_temperature())),
        "<p class=\"note\">Dots: sessions; lines: interpolated (",
        proto::CuringInterpolationOptions::Method_Name(
            options.interpolation().method()),
        "); dashed: assumed before the first sample.</p>\n");
  }
  absl::StrAppend(&html, "</section>\n");
  return html;
}

// The pour time every wall shares, if they share one.
std::optional<common::Time> CommonPourTime(const SitePourTimes& pours) {
  std::optional<common::Time> common;
  for (const WallPourTime& wall : pours.walls) {
    if (!wall.time.has_value()) return std::nullopt;
    if (common.has_value() && *common != *wall.time) return std::nullopt;
    common = wall.time;
  }
  return common;
}

std::string PourSection(const SitePourTimes& pours) {
  std::string html =
      absl::StrCat("<section id=\"pour\"><h2>Pour time</h2><p>",
                   HtmlEscape(DescribePourTimes(pours)), "</p>\n");
  for (const std::string& warning : pours.warnings) {
    absl::StrAppend(
        &html, "<p class=\"warning\">Warning: ", HtmlEscape(warning), "</p>\n");
  }
  absl::StrAppend(&html, "</section>\n");
  return html;
}

// The contact probes that anchored sessions' temperatures, with the residual
// each left; empty when no session had probes.
std::string ProbesTable(const SiteSeries& site) {
  std::string rows;
  for (const Session& session : site.sessions) {
    for (const Session::Probe& probe : session.probes) {
      absl::StrAppendFormat(
          &rows,
          "<tr><td>%d</td><td>%d</td><td>(%.2f, %.2f, %.2f)</td><td>%.2f</td>"
          "<td>%.2f</td><td>%.2f</td><td>%+.2f</td></tr>\n",
          session.id, probe.csv_line, probe.position.x(), probe.position.y(),
          probe.position.z(), probe.reference, probe.measured, probe.corrected,
          probe.corrected - probe.reference);
    }
  }
  if (rows.empty()) return "";
  return absl::StrCat(
      "<h3>Contact probes</h3><p class=\"note\">Readings that anchored a "
      "session's temperatures (monitor add --reference_temperatures): the "
      "map as measured there, after the fitted correction, and the residual "
      "left (degC).</p><div class=\"scroll\"><table id=\"probes\"><tr>"
      "<th>session</th><th>CSV line</th><th>site position (m)</th>"
      "<th>probe</th><th>map measured</th><th>map corrected</th>"
      "<th>residual</th></tr>\n",
      rows, "</table></div>");
}

std::string SessionsSection(const SiteSeries& site,
                            const SiteAnalysis& analysis) {
  std::map<int64_t, int> seen;
  for (const MeasurementPoint& point : site.points) {
    for (const Sample& sample : point.samples) ++seen[sample.session_id];
  }
  const std::optional<common::Time> pour = CommonPourTime(analysis.pour_times);
  const bool stated = std::any_of(
      site.sessions.begin(), site.sessions.end(),
      [](const Session& s) { return s.hours_since_pour.has_value(); });
  std::string html = absl::StrCat(
      "<section id=\"sessions\"><h2>Sessions</h2><div class=\"scroll\">"
      "<table><tr><th>#</th><th>time (UTC)</th>",
      pour.has_value() ? "<th>h since pour</th>" : "",
      stated ? "<th>h since pour (state file)</th>" : "",
      "<th>points seen</th><th>registration RMS (m)</th><th>fitness</th>"
      "<th>state file</th></tr>\n");
  for (const Session& session : site.sessions) {
    absl::StrAppendFormat(
        &html,
        "<tr><td>%d</td><td>%s</td>%s%s<td>%d</td><td>%.3f</td>"
        "<td>%.2f</td><td>%s</td></tr>\n",
        session.id, FormatIsoTime(session.time),
        pour.has_value() ? absl::StrFormat("<td>%.1f</td>",
                                           HoursBetween(*pour, session.time))
                         : "",
        !stated ? ""
        : session.hours_since_pour.has_value()
            ? absl::StrFormat("<td>%.1f</td>", *session.hours_since_pour)
            : "<td>-</td>",
        seen[session.id], session.registration_rms_m,
        session.registration_fitness,
        HtmlEscape(std::filesystem::path(session.state_path).filename()));
  }
  absl::StrAppend(&html, "</table></div>", ProbesTable(site), "</section>\n");
  return html;
}

std::string MethodSection(const proto::CuringOptions& options) {
  const auto& m = options.maturity();
  const auto& s = options.strength();
  const auto& a = options.alerts();
  const std::string calibration =
      s.form() == proto::StrengthCalibrationOptions::HYPERBOLIC
          ? absl::StrFormat(
                "hyperbolic S = S<sub>u</sub>·k(t<sub>e</sub>−t<sub>0</sub>)"
                "/(1+k(t<sub>e</sub>−t<sub>0</sub>)), S<sub>u</sub> = %g MPa, "
                "k = %g 1/h, t<sub>0</sub> = %g h (Carino 1984)",
                s.hyperbolic_limiting_strength(), s.hyperbolic_rate_constant(),
                s.hyperbolic_offset_hours())
          : absl::StrFormat("logarithmic S = %g + %g·ln(M) MPa", s.log_a(),
                            s.log_b());
  return absl::StrFormat(
      "<section id=\"method\"><h2>Method</h2><p class=\"note\">"
      "Temperatures between sessions are interpolated in time (%s); before a "
      "point's first sample: %s. Maturity (ASTM C1074): Nurse–Saul M = "
      "Σ(T − T<sub>0</sub>)Δt with T<sub>0</sub> = %g °C; equivalent age "
      "t<sub>e</sub> = Σ exp(−E/R (1/T − 1/T<sub>r</sub>))Δt at "
      "T<sub>r</sub> = %g °C, E = %g kJ/mol%s. Strength: %s; required "
      "%s. Alerts: below %g °C; cooling faster than %g °C/h; more than "
      "%g °C between points of one wall (ACI 306R, ACI 308R, ACI 207.1R). "
      "Gaps longer than %g h are flagged.</p></section>\n",
      proto::CuringInterpolationOptions::Method_Name(
          options.interpolation().method()),
      proto::CuringInterpolationOptions::BeforeFirstSample_Name(
          options.interpolation().before_first_sample()),
      m.datum_temperature(), m.reference_temperature(),
      m.activation_energy() / 1000.,
      m.use_freiesleben_hansen_pedersen()
          ? absl::StrFormat(" (+%g kJ/mol/K below %g °C, Freiesleben Hansen "
                            "&amp; Pedersen 1977)",
                            m.fhp_slope() / 1000.,
                            m.fhp_threshold_temperature())
          : "",
      calibration, HtmlEscape(DescribeRequiredStrength(s)),
      a.minimum_temperature(), a.max_cooling_rate(), a.max_differential(),
      options.interpolation().max_gap_hours());
}

absl::Status WriteFile(const std::filesystem::path& path,
                       const std::string& contents) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << contents;
  out.close();
  if (!out) {
    return absl::UnavailableError(
        absl::StrCat("could not write ", path.string()));
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status WriteCuringReport(const SiteSeries& site,
                               const proto::CuringOptions& options,
                               const std::string& output_dir) {
  const absl::StatusOr<SiteAnalysis> analysis = AnalyseSite(site, options);
  if (!analysis.ok()) return analysis.status();
  const absl::StatusOr<SiteForecast> forecast =
      ForecastSite(site, *analysis, options);
  if (!forecast.ok()) return forecast.status();
  const absl::StatusOr<std::string> plan =
      SitePlanHtml(site, *forecast, options.report().max_image_size());
  if (!plan.ok()) return plan.status();
  std::error_code error;
  std::filesystem::create_directories(output_dir, error);
  if (error) {
    return absl::UnavailableError(
        absl::StrCat("could not create the report directory ", output_dir, ": ",
                     error.message()));
  }
  std::string html = absl::StrCat(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, "
      "initial-scale=1\">\n<title>Curing report: ",
      HtmlEscape(site.site_name), "</title>\n<style>", kStyle,
      "</style></head>\n<body><main>\n<h1>Curing report: ",
      HtmlEscape(site.site_name), "</h1>\n<p class=\"note\">",
      site.walls.size(), " walls, ", site.points.size(),
      " measurement points, ", site.sessions.size(), " sessions",
      site.sessions.empty()
          ? ""
          : absl::StrCat("; latest ", FormatIsoTime(site.sessions.back().time),
                         " UTC"),
      ". ", analysis->alerts.size(), " alerts.</p>\n", *plan,
      PourSection(analysis->pour_times),
      ReadinessSection(site, *forecast, options));
  const std::vector<WallSummary> summaries = SummariseWalls(site, *analysis);
  absl::StrAppend(
      &html, ActionsSection(site, *analysis, *forecast, summaries, options),
      View3dSection(site, *analysis, options, ReadThreeModule()));
  for (size_t w = 0; w < summaries.size(); ++w) {
    absl::StatusOr<std::string> section =
        WallSection(site, *analysis, *forecast, summaries[w], site.walls[w],
                    forecast->walls[w], w, options);
    if (!section.ok()) return section.status();
    html += *section;
  }
  absl::StrAppend(&html, SessionsSection(site, *analysis),
                  MethodSection(options), "</main>", kImageCheckScript,
                  "</body></html>\n");
  const std::filesystem::path dir(output_dir);
  absl::Status status = WriteFile(dir / "report.html", html);
  if (!status.ok()) return status;
  status = WriteFile(dir / "points.csv", FormatPointsCsv(site, *analysis));
  if (!status.ok()) return status;
  status = WriteFile(dir / "forecast.csv", FormatForecastCsv(site, *forecast));
  if (!status.ok()) return status;
  return WriteFile(dir / "forecast_points.csv",
                   FormatPointForecastCsv(site, *forecast));
}

}  // namespace curing
}  // namespace thermal_slam
