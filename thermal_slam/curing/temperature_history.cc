#include "thermal_slam/curing/temperature_history.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "glog/logging.h"
#include "thermal_slam/curing/pour_time.h"

namespace thermal_slam {
namespace curing {
namespace {

constexpr double kAbsoluteZeroCelsius = -273.15;
constexpr double kSecondsPerHour = 3600.;

// Index i of the span [knots[i], knots[i + 1]] holding 'time' (the last span
// for time == end()). 'time' must lie in [start(), end()] and there must be at
// least two knots.
size_t SpanIndex(const std::vector<TemperatureKnot>& knots, common::Time time) {
  const auto it =
      std::upper_bound(knots.begin(), knots.end(), time,
                       [](common::Time t, const TemperatureKnot& knot) {
                         return t < knot.time;
                       });
  const size_t upper = static_cast<size_t>(it - knots.begin());
  return std::min(upper, knots.size() - 1) - 1;
}

}  // namespace

double HoursBetween(common::Time from, common::Time to) {
  return common::ToSeconds(to - from) / kSecondsPerHour;
}

TemperatureHistory::TemperatureHistory(
    std::vector<TemperatureKnot> knots,
    proto::CuringInterpolationOptions::Method method)
    : knots_(std::move(knots)), method_(method) {
  for (size_t i = 1; i < knots_.size(); ++i) {
    CHECK(knots_[i - 1].time < knots_[i].time);
  }
}

std::optional<double> TemperatureHistory::TemperatureAt(
    common::Time time) const {
  if (knots_.empty() || time < start() || time > end()) return std::nullopt;
  if (knots_.size() == 1) return knots_.front().temperature;
  const size_t i = SpanIndex(knots_, time);
  const TemperatureKnot& a = knots_[i];
  const TemperatureKnot& b = knots_[i + 1];
  if (time == b.time) return b.temperature;
  if (method_ == proto::CuringInterpolationOptions::PREVIOUS) {
    return a.temperature;
  }
  const double s =
      common::ToSeconds(time - a.time) / common::ToSeconds(b.time - a.time);
  return a.temperature + s * (b.temperature - a.temperature);
}

std::optional<double> TemperatureHistory::GapHoursAt(common::Time time) const {
  if (knots_.empty() || time < start() || time > end()) return std::nullopt;
  if (knots_.size() == 1) return 0.;
  const size_t i = SpanIndex(knots_, time);
  if (time == knots_[i].time || time == knots_[i + 1].time) return 0.;
  return HoursBetween(knots_[i].time, knots_[i + 1].time);
}

absl::StatusOr<TemperatureHistory> BuildTemperatureHistory(
    const std::vector<Sample>& samples,
    const std::optional<common::Time>& pour_time,
    const proto::CuringInterpolationOptions& options, const std::string& what) {
  std::vector<TemperatureKnot> knots;
  for (size_t i = 0; i < samples.size(); ++i) {
    const Sample& sample = samples[i];
    const std::string where =
        absl::StrCat(what, ", sample ", i, " (session ", sample.session_id,
                     ", ", FormatIsoTime(sample.time), ")");
    if (!std::isfinite(sample.temperature) ||
        sample.temperature < kAbsoluteZeroCelsius) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, ": temperature ", sample.temperature,
                       " is not a temperature in degC (expected a finite "
                       "value above -273.15)"));
    }
    if (!std::isfinite(sample.standard_deviation) ||
        sample.standard_deviation < 0.f) {
      return absl::InvalidArgumentError(absl::StrCat(
          where, ": standard deviation ", sample.standard_deviation,
          " (expected a finite value >= 0 degC)"));
    }
    if (i > 0 && !(samples[i - 1].time < sample.time)) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, ": not after the previous sample (",
                       FormatIsoTime(samples[i - 1].time),
                       "); samples must be in time order, one per time"));
    }
    if (pour_time.has_value() && sample.time < *pour_time) {
      return absl::InvalidArgumentError(absl::StrCat(
          where, ": measured before the pour time ", FormatIsoTime(*pour_time),
          " (check pour.default_pour_time / pour.pour_time_by_wall)"));
    }
    knots.push_back({sample.time, sample.temperature, /*measured=*/true});
  }
  if (!knots.empty() && pour_time.has_value() &&
      *pour_time < knots.front().time) {
    switch (options.before_first_sample()) {
      case proto::CuringInterpolationOptions::NO_VALUE:
        break;
      case proto::CuringInterpolationOptions::HOLD_FIRST_SAMPLE:
        knots.insert(knots.begin(), {*pour_time, knots.front().temperature,
                                     /*measured=*/false});
        break;
      case proto::CuringInterpolationOptions::RAMP_FROM_PLACEMENT_TEMPERATURE:
        knots.insert(knots.begin(),
                     {*pour_time, options.placement_temperature(),
                      /*measured=*/false});
        break;
      default:
        return absl::InvalidArgumentError(
            absl::StrCat("interpolation.before_first_sample: unknown value ",
                         options.before_first_sample()));
    }
  }
  return TemperatureHistory(std::move(knots), options.method());
}

std::vector<TemperatureGap> FindLongGaps(
    const TemperatureHistory& history, common::Time evaluation_time,
    const proto::CuringInterpolationOptions& options) {
  std::vector<TemperatureGap> gaps;
  const auto consider = [&](common::Time start, common::Time end) {
    const double hours = HoursBetween(start, end);
    if (hours > options.max_gap_hours()) gaps.push_back({start, end, hours});
  };
  const std::vector<TemperatureKnot>& knots = history.knots();
  for (size_t i = 1; i < knots.size(); ++i) {
    consider(knots[i - 1].time, knots[i].time);
  }
  if (!knots.empty() && history.end() < evaluation_time) {
    consider(history.end(), evaluation_time);
  }
  return gaps;
}

double LongestGapHours(const TemperatureHistory& history,
                       common::Time evaluation_time) {
  double longest = 0.;
  const std::vector<TemperatureKnot>& knots = history.knots();
  for (size_t i = 1; i < knots.size(); ++i) {
    longest = std::max(longest, HoursBetween(knots[i - 1].time, knots[i].time));
  }
  if (!knots.empty() && history.end() < evaluation_time) {
    longest = std::max(longest, HoursBetween(history.end(), evaluation_time));
  }
  return longest;
}

}  // namespace curing
}  // namespace thermal_slam
