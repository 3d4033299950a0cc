#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_FORECAST_REPORT_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_FORECAST_REPORT_H_

#include <string>
#include <vector>

#include "proto/curing_options.pb.h"
#include "thermal_slam/curing/forecast.h"
#include "thermal_slam/curing/site_series.h"

namespace thermal_slam {
namespace curing {

// The readiness forecast in the report (curing_report.cc) and its CSV files.

// The colour of a wall status (CSS hex), shared by the table and the plan.
std::string StatusColour(WallStatus status);

// "2026-06-05T10:00:00Z (in 26 h)", "... (3.5 days ago)", or "not within
// 28 days" for nullopt.
std::string FormatForecastTime(const std::optional<common::Time>& time,
                               const SiteForecast& forecast);

// One short value for a wall's facts: "since 2026-...", "expected ...".
std::string ReadinessValue(const WallForecast& wall,
                           const SiteForecast& forecast);

// The section with every wall's status, expected time and band, and how the
// forecast was made.
std::string ReadinessSection(const SiteSeries& site,
                             const SiteForecast& forecast,
                             const proto::CuringOptions& options);

// Per point: hours from the latest session until the expected time (0 once
// reached, NaN without a sample or beyond the horizon), for a wall image.
std::vector<double> HoursToStrength(const std::vector<size_t>& point_indices,
                                    const SiteForecast& forecast);

// forecast.csv: one row per wall (status, points, reached, expected,
// earliest, latest, planned, reason).
extern const char kForecastCsvHeader[];
std::string FormatForecastCsv(const SiteSeries& site,
                              const SiteForecast& forecast);

// forecast_points.csv: one row per point (state, expected, earliest, latest).
extern const char kPointForecastCsvHeader[];
std::string FormatPointForecastCsv(const SiteSeries& site,
                                   const SiteForecast& forecast);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_FORECAST_REPORT_H_
