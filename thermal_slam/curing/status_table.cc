// FormatStatusTable (declared in curing_report.h): the terminal summary.

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "thermal_slam/curing/curing_report.h"
#include "thermal_slam/curing/forecast.h"
#include "thermal_slam/curing/forecast_report.h"
#include "thermal_slam/curing/pour_time.h"
#include "thermal_slam/curing/site_analysis.h"
#include "thermal_slam/curing/strength.h"
#include "thermal_slam/curing/wall_summary.h"

namespace thermal_slam {
namespace curing {

std::string FormatStatusTable(const SiteSeries& site,
                              const proto::CuringOptions& options) {
  const absl::StatusOr<SiteAnalysis> analysis = AnalyseSite(site, options);
  if (!analysis.ok()) {
    return absl::StrCat("error: ", analysis.status().message(), "\n");
  }
  const absl::StatusOr<SiteForecast> forecast =
      ForecastSite(site, *analysis, options);
  if (!forecast.ok()) {
    return absl::StrCat("error: ", forecast.status().message(), "\n");
  }
  std::string out = absl::StrFormat("site %s: %d walls, %d points, %d sessions",
                                    site.site_name, site.walls.size(),
                                    site.points.size(), site.sessions.size());
  if (!site.sessions.empty()) {
    absl::StrAppend(&out, ", latest ", FormatIsoTime(site.sessions.back().time),
                    " (session ", site.sessions.back().id, ")");
  }
  absl::StrAppend(&out, "\n", DescribePourTimes(analysis->pour_times), "\n");
  for (const std::string& warning : analysis->pour_times.warnings) {
    absl::StrAppend(&out, "warning: ", warning, "\n");
  }
  absl::StrAppend(&out, "required strength ",
                  DescribeRequiredStrength(options.strength()), "\n");
  absl::StrAppendFormat(
      &out, "%-16s %6s %7s %21s %17s %11s %5s %5s %5s %5s  %s\n", "wall",
      "points", "latest", "T min/mean/max degC", "maturity degC h",
      "at strength", "cold", "cool", "diff", "gaps", "readiness");
  const std::vector<WallSummary> summaries = SummariseWalls(site, *analysis);
  for (size_t w = 0; w < summaries.size(); ++w) {
    const WallSummary& wall = summaries[w];
    const WallForecast& readiness = forecast->walls[w];
    const std::string temperatures =
        wall.latest_count == 0
            ? "-"
            : absl::StrFormat("%.1f/%.1f/%.1f", wall.latest_min,
                              wall.latest_mean, wall.latest_max);
    const std::string maturity =
        wall.maturity_count == 0
            ? "-"
            : absl::StrFormat("%.0f-%.0f", wall.maturity_min,
                              wall.maturity_max);
    const std::string latest = wall.latest_session_id < 0
                                   ? "-"
                                   : absl::StrCat("#", wall.latest_session_id);
    absl::StrAppendFormat(
        &out, "%-16s %6d %7s %21s %17s %11s %5d %5d %5d %5d  %s: %s\n",
        wall.name.substr(0, 16), wall.num_points, latest, temperatures,
        maturity, absl::StrCat(wall.num_at_strength, "/", wall.num_points),
        wall.alerts_below_minimum, wall.alerts_cooling,
        wall.alerts_differential, wall.num_long_gaps,
        WallStatusName(readiness.status), ReadinessValue(readiness, *forecast));
  }
  return out;
}

}  // namespace curing
}  // namespace thermal_slam
