#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_ALERTS_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_ALERTS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "common/time.h"
#include "proto/curing_options.pb.h"
#include "thermal_slam/curing/site_series.h"

namespace thermal_slam {
namespace curing {

// Curing alerts from the measured samples (interpolation adds no extremes).
// Thresholds (CuringAlertOptions) follow practice: ACI 306R-16 "Guide to Cold
// Weather Concreting" (minimum concrete temperature, 5 degC for massive
// sections; limits on the temperature drop when protection is removed),
// ACI 308R-16 "Guide to External Curing of Concrete" and ACI 207.1R-05 /
// CIRIA C660 (2007) for temperature differentials within an element (about
// 20 degC before cracking is likely).
enum class AlertKind {
  // A sample colder than minimum_temperature; value = the temperature (degC).
  kBelowMinimum,
  // Between consecutive samples of a point at least min_cooling_interval_hours
  // apart, a drop faster than max_cooling_rate; value = the rate (degC/h), at
  // the later sample.
  kCoolingRate,
  // In one session, the warmest minus the coldest point of a wall above
  // max_differential; value = the difference (degC). point = the coldest,
  // other_point = the warmest.
  kDifferential,
};

// "below minimum", "cooling rate", "differential".
std::string AlertKindName(AlertKind kind);

struct Alert {
  AlertKind kind = AlertKind::kBelowMinimum;
  int64_t point_id = 0;
  int64_t wall_id = 0;
  int64_t session_id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // site frame
  double u = 0.;                                       // along the wall (m)
  double v = 0.;                                       // above its bottom (m)
  common::Time time;
  double value = 0.;
  double threshold = 0.;
  // kDifferential only: the warmest point (else -1).
  int64_t other_point_id = -1;
  Eigen::Vector3d other_position = Eigen::Vector3d::Zero();
};

std::vector<Alert> FindBelowMinimumAlerts(
    const SiteSeries& site, const proto::CuringAlertOptions& options);
std::vector<Alert> FindCoolingRateAlerts(
    const SiteSeries& site, const proto::CuringAlertOptions& options);
std::vector<Alert> FindDifferentialAlerts(
    const SiteSeries& site, const proto::CuringAlertOptions& options);

// All three, ordered by time, then kind, then point id.
std::vector<Alert> FindAlerts(const SiteSeries& site,
                              const proto::CuringAlertOptions& options);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_ALERTS_H_
