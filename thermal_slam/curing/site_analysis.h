#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_SITE_ANALYSIS_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_SITE_ANALYSIS_H_

#include <cstdint>
#include <optional>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/time.h"
#include "proto/curing_options.pb.h"
#include "thermal_slam/curing/alerts.h"
#include "thermal_slam/curing/maturity.h"
#include "thermal_slam/curing/pour_time.h"
#include "thermal_slam/curing/site_series.h"
#include "thermal_slam/curing/temperature_history.h"

namespace thermal_slam {
namespace curing {

// Everything the report says about one measurement point.
struct PointAnalysis {
  int64_t point_id = 0;
  int64_t wall_id = 0;
  std::optional<common::Time> pour_time;
  TemperatureHistory history{{}, proto::CuringInterpolationOptions::LINEAR};
  // Running maturity over the history (empty without samples).
  std::vector<MaturitySample> maturity_curve;
  // At each sample (same order as MeasurementPoint::samples).
  std::vector<MaturitySample> maturity_at_samples;
  std::vector<double> strength_at_samples;  // MPa
  // At the point's last sample (nullopt without samples).
  std::optional<double> latest_temperature;
  std::optional<common::Time> latest_sample_time;
  std::optional<MaturitySample> latest_maturity;
  std::optional<double> latest_strength;  // MPa
  bool seen_in_latest_session = false;
  std::optional<common::Time> required_strength_time;
  // Interpolation uncertainty: the longest interval without a knot (h, also
  // counting last sample to the site's evaluation time) and the long ones.
  double longest_gap_hours = 0.;
  std::vector<TemperatureGap> long_gaps;
};

struct SiteAnalysis {
  // The latest session's time (the epoch when there is none).
  common::Time evaluation_time;
  // Every wall's pour time and where it comes from (ResolvePourTimes).
  SitePourTimes pour_times;
  // Same order as SiteSeries::points.
  std::vector<PointAnalysis> points;
  std::vector<Alert> alerts;
};

// Rejects options the analysis cannot use, naming the key: a non-positive
// integration step or gap, a non-finite temperature, an activation energy <=
// 0, a bad strength calibration, report sizes <= 0.
absl::Status CheckCuringOptions(const proto::CuringOptions& options);

// Checks the site (walls named once, points on known walls, sessions in time
// order) and the options, resolves the pour times (curing.lua, else the
// sessions' hours_since_pour), then analyses every point.
absl::StatusOr<SiteAnalysis> AnalyseSite(const SiteSeries& site,
                                         const proto::CuringOptions& options);

// The maturity of 'point' (on the wall named 'wall_name') at 'time', from its
// samples up to then: for comparing against a maturity from another series.
absl::StatusOr<MaturitySample> PointMaturityAt(
    const MeasurementPoint& point, const std::string& wall_name,
    const proto::CuringOptions& options, common::Time time);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_SITE_ANALYSIS_H_
