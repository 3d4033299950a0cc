#include "thermal_slam/curing/points_csv.h"

#include <map>

#include "absl/strings/str_format.h"
#include "absl/strings/str_replace.h"
#include "thermal_slam/curing/pour_time.h"

namespace thermal_slam {
namespace curing {

const char kPointsCsvHeader[] =
    "point_id,wall_id,wall,x,y,z,u,v,session_id,time,hours_since_pour,"
    "temperature_c,std_c,views,gap_before_h,maturity_c_h,equivalent_age_h,"
    "strength_mpa,required_strength_time,long_gap";

std::string FormatPointsCsv(const SiteSeries& site,
                            const SiteAnalysis& analysis) {
  std::map<int64_t, std::string> wall_names;
  for (const Wall& wall : site.walls) {
    wall_names[wall.id] =
        "\"" + absl::StrReplaceAll(wall.name, {{"\"", "\"\""}}) + "\"";
  }
  std::string csv = std::string(kPointsCsvHeader) + "\n";
  for (size_t i = 0; i < site.points.size(); ++i) {
    const MeasurementPoint& point = site.points[i];
    const PointAnalysis& result = analysis.points[i];
    const std::string prefix = absl::StrFormat(
        "%d,%d,%s,%.3f,%.3f,%.3f,%.3f,%.3f", point.id, point.wall_id,
        wall_names[point.wall_id], point.position.x(), point.position.y(),
        point.position.z(), point.u, point.v);
    const std::string suffix =
        absl::StrFormat("%s,%d",
                        result.required_strength_time.has_value()
                            ? FormatIsoTime(*result.required_strength_time)
                            : "",
                        result.long_gaps.empty() ? 0 : 1);
    if (point.samples.empty()) {
      absl::StrAppend(&csv, prefix, ",,,,,,,,,,,", suffix, "\n");
      continue;
    }
    for (size_t k = 0; k < point.samples.size(); ++k) {
      const Sample& sample = point.samples[k];
      const std::string since_pour =
          result.pour_time.has_value()
              ? absl::StrFormat("%.3f",
                                HoursBetween(*result.pour_time, sample.time))
              : "";
      const double gap_before =
          k == 0 ? (result.history.knots().front().measured
                        ? 0.
                        : HoursBetween(result.history.start(), sample.time))
                 : HoursBetween(point.samples[k - 1].time, sample.time);
      const MaturitySample& m = result.maturity_at_samples[k];
      absl::StrAppendFormat(
          &csv, "%s,%d,%s,%s,%.3f,%.3f,%d,%.3f,%.2f,%.3f,%.3f,%s\n", prefix,
          sample.session_id, FormatIsoTime(sample.time), since_pour,
          sample.temperature, sample.standard_deviation, sample.num_views,
          gap_before, m.temperature_time_factor, m.equivalent_age_hours,
          result.strength_at_samples[k], suffix);
    }
  }
  return csv;
}

}  // namespace curing
}  // namespace thermal_slam
