#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_ADVICE_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_ADVICE_H_

#include <cstdint>
#include <string>
#include <vector>

#include "proto/curing_options.pb.h"
#include "thermal_slam/curing/alerts.h"
#include "thermal_slam/curing/forecast.h"
#include "thermal_slam/curing/site_analysis.h"
#include "thermal_slam/curing/site_series.h"
#include "thermal_slam/curing/wall_summary.h"

namespace thermal_slam {
namespace curing {

// The report's plain words: what an alert or a long gap means for the
// concrete and what the site engineer can do about it.

// What an alert of 'kind' means and what to do (a sentence or two, with the
// thresholds of 'options').
std::string AlertAdvice(AlertKind kind,
                        const proto::CuringAlertOptions& options);

// A wall's points whose readings are far apart (longer than
// interpolation.max_gap_hours), sorted by what can be done about them.
struct WallGaps {
  int num_points = 0;
  int num_with_long_gaps = 0;
  // Not measured for longer than max_gap_hours before the latest session:
  // their temperature since then is unknown (add a session).
  std::vector<size_t> stale;  // indices into SiteSeries::points
  // Of those, the ones that two or more later sessions missed while seeing
  // the rest of the wall: the camera does not reach them (place a probe).
  std::vector<size_t> unreachable;
  // The others: a gap in the past only (nothing to do now); of those, the
  // ones whose first reading came long after the pour (their maturity
  // before it is assumed).
  int num_past_only = 0;
  double longest_past_gap_hours = 0.;
  int num_late_first = 0;
  double longest_first_hours = 0.;
  // The latest session that measured any of the stale points, and how long
  // before the evaluation time (h): none of them was measured since.
  int64_t stale_last_session = -1;
  double stale_hours = 0.;
  // The wall's mean latest temperature (degC), for the size of an error.
  double latest_mean = 0.;
};

WallGaps FindWallGaps(const SiteSeries& site, const SiteAnalysis& analysis,
                      const WallSummary& summary,
                      const proto::CuringOptions& options);

// The HTML paragraph(s) about a wall's gaps ("" when it has none).
std::string GapAdvice(const SiteSeries& site, const WallGaps& gaps,
                      const proto::CuringOptions& options);

// The "What to do" section near the top: per wall, alerts of its latest
// session, points to measure again, places for a probe; or that nothing is
// urgent. Each item links to its wall's section.
std::string ActionsSection(const SiteSeries& site, const SiteAnalysis& analysis,
                           const SiteForecast& forecast,
                           const std::vector<WallSummary>& summaries,
                           const proto::CuringOptions& options);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_ADVICE_H_
