#include "thermal_slam/curing/wall_summary.h"

#include <algorithm>
#include <map>

namespace thermal_slam {
namespace curing {

std::vector<WallSummary> SummariseWalls(const SiteSeries& site,
                                        const SiteAnalysis& analysis) {
  std::vector<WallSummary> summaries;
  std::map<int64_t, size_t> index;
  for (const Wall& wall : site.walls) {
    index[wall.id] = summaries.size();
    summaries.push_back({});
    summaries.back().wall_id = wall.id;
    summaries.back().name = wall.name;
  }
  std::map<int64_t, size_t> session_order;
  for (size_t i = 0; i < site.sessions.size(); ++i) {
    session_order[site.sessions[i].id] = i;
  }
  for (size_t i = 0; i < site.points.size(); ++i) {
    WallSummary& s = summaries[index.at(site.points[i].wall_id)];
    const PointAnalysis& p = analysis.points[i];
    ++s.num_points;
    s.point_indices.push_back(i);
    for (const Sample& sample : site.points[i].samples) {
      const auto it = session_order.find(sample.session_id);
      if (it == session_order.end()) continue;
      if (s.latest_session_id < 0 ||
          it->second > session_order[s.latest_session_id]) {
        s.latest_session_id = sample.session_id;
      }
    }
    if (p.latest_temperature.has_value()) {
      const double t = *p.latest_temperature;
      s.latest_min = s.latest_count == 0 ? t : std::min(s.latest_min, t);
      s.latest_max = s.latest_count == 0 ? t : std::max(s.latest_max, t);
      s.latest_mean += t;
      ++s.latest_count;
    }
    if (p.latest_maturity.has_value()) {
      const double m = p.latest_maturity->temperature_time_factor;
      s.maturity_min = s.maturity_count == 0 ? m : std::min(s.maturity_min, m);
      s.maturity_max = s.maturity_count == 0 ? m : std::max(s.maturity_max, m);
      ++s.maturity_count;
    }
    if (p.required_strength_time.has_value()) ++s.num_at_strength;
    if (!p.long_gaps.empty()) ++s.num_long_gaps;
  }
  for (WallSummary& s : summaries) {
    if (s.latest_count > 0) s.latest_mean /= s.latest_count;
  }
  for (const Alert& alert : analysis.alerts) {
    const auto it = index.find(alert.wall_id);
    if (it == index.end()) continue;
    WallSummary& s = summaries[it->second];
    switch (alert.kind) {
      case AlertKind::kBelowMinimum:
        ++s.alerts_below_minimum;
        break;
      case AlertKind::kCoolingRate:
        ++s.alerts_cooling;
        break;
      case AlertKind::kDifferential:
        ++s.alerts_differential;
        break;
    }
  }
  return summaries;
}

}  // namespace curing
}  // namespace thermal_slam
