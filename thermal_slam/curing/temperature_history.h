#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_TEMPERATURE_HISTORY_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_TEMPERATURE_HISTORY_H_

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/time.h"
#include "proto/curing_options.pb.h"
#include "thermal_slam/curing/site_series.h"

namespace thermal_slam {
namespace curing {

// A knot of a point's temperature history: a measured sample, or the assumed
// value at the pour (CuringInterpolationOptions.before_first_sample).
struct TemperatureKnot {
  common::Time time;
  double temperature = 0.;  // degC
  bool measured = true;
};

// An interval between consecutive knots longer than max_gap_hours, or from
// the last sample to the evaluation time.
struct TemperatureGap {
  common::Time start;
  common::Time end;
  double hours = 0.;
};

// The temperature of one measurement point over time, interpolated between the
// sessions that saw it (linear or previous-value), from its first knot (the
// pour, or its first sample when nothing is assumed before it) to its last
// sample. Nothing is extrapolated after the last sample.
class TemperatureHistory {
 public:
  TemperatureHistory(std::vector<TemperatureKnot> knots,
                     proto::CuringInterpolationOptions::Method method);

  const std::vector<TemperatureKnot>& knots() const { return knots_; }
  proto::CuringInterpolationOptions::Method method() const { return method_; }
  bool empty() const { return knots_.empty(); }
  common::Time start() const { return knots_.front().time; }
  common::Time end() const { return knots_.back().time; }

  // The interpolated temperature; nullopt outside [start(), end()].
  std::optional<double> TemperatureAt(common::Time time) const;
  // Uncertainty of TemperatureAt(): the length (h) of the interval between
  // the knots around 'time' (0 at a knot); nullopt outside [start(), end()].
  std::optional<double> GapHoursAt(common::Time time) const;

 private:
  std::vector<TemperatureKnot> knots_;
  proto::CuringInterpolationOptions::Method method_;
};

// Builds the history of 'samples' (time order). 'pour_time' is the wall's pour
// time (nullopt when unknown: the history starts at the first sample). Errors
// (naming 'what', e.g. "point 17") for a non-finite temperature or standard
// deviation, one below absolute zero, samples out of time order or at the
// same time, and samples before the pour.
absl::StatusOr<TemperatureHistory> BuildTemperatureHistory(
    const std::vector<Sample>& samples,
    const std::optional<common::Time>& pour_time,
    const proto::CuringInterpolationOptions& options, const std::string& what);

// The intervals longer than options.max_gap_hours between consecutive knots
// of 'history' and from its end to 'evaluation_time' (when later).
std::vector<TemperatureGap> FindLongGaps(
    const TemperatureHistory& history, common::Time evaluation_time,
    const proto::CuringInterpolationOptions& options);

// The longest interval (h) without a knot, including from the end of
// 'history' to 'evaluation_time'.
double LongestGapHours(const TemperatureHistory& history,
                       common::Time evaluation_time);

// Hours from 'from' to 'to' (negative when 'to' is earlier).
double HoursBetween(common::Time from, common::Time to);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_TEMPERATURE_HISTORY_H_
