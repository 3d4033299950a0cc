#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_WALL_SUMMARY_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_WALL_SUMMARY_H_

#include <cstdint>
#include <string>
#include <vector>

#include "thermal_slam/curing/site_analysis.h"
#include "thermal_slam/curing/site_series.h"

namespace thermal_slam {
namespace curing {

// Per wall numbers shared by the status table and the report.
struct WallSummary {
  int64_t wall_id = 0;
  std::string name;
  int num_points = 0;
  // Indices into SiteSeries::points / SiteAnalysis::points.
  std::vector<size_t> point_indices;
  // The latest session with a sample on this wall (-1: none).
  int64_t latest_session_id = -1;
  // Over the points' latest samples.
  int latest_count = 0;
  double latest_min = 0., latest_mean = 0., latest_max = 0.;
  // Over the points' maturity at their latest sample (degC h).
  int maturity_count = 0;
  double maturity_min = 0., maturity_max = 0.;
  int num_at_strength = 0;
  int num_long_gaps = 0;
  int alerts_below_minimum = 0;
  int alerts_cooling = 0;
  int alerts_differential = 0;
};

// One summary per wall of 'site', in wall order.
std::vector<WallSummary> SummariseWalls(const SiteSeries& site,
                                        const SiteAnalysis& analysis);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_WALL_SUMMARY_H_
