#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_CURING_REPORT_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_CURING_REPORT_H_

#include <string>

#include "absl/status/status.h"
#include "proto/curing_options.pb.h"
#include "thermal_slam/curing/site_series.h"

namespace thermal_slam {
namespace curing {

// Writes DIR/report.html (self-contained: images embedded as data: URIs, no
// network, readable on a phone), DIR/points.csv, DIR/forecast.csv (walls)
// and DIR/forecast_points.csv. Creates DIR when missing.
// Errors (bad options, a pour time that does not parse, a NaN temperature, a
// directory that cannot be written) name what was wrong.
absl::Status WriteCuringReport(const SiteSeries& site,
                               const proto::CuringOptions& options,
                               const std::string& output_dir);

// A short terminal table: per wall points, latest session, min/mean/max latest
// temperature, maturity range, points at required strength, alert counts.
// When the analysis fails the text says why (one "error: ..." line).
std::string FormatStatusTable(const SiteSeries& site,
                              const proto::CuringOptions& options);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_CURING_REPORT_H_
