#include "thermal_slam/curing/forecast.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "thermal_slam/curing/pour_time.h"
#include "thermal_slam/curing/strength.h"
#include "thermal_slam/curing/temperature_history.h"

namespace thermal_slam {
namespace curing {
namespace {

constexpr int kHoursPerDay = 24;
constexpr double kAbsoluteZero = -273.15;

common::Time AddHours(common::Time time, double hours) {
  return time + std::chrono::duration_cast<common::Duration>(
                    std::chrono::duration<double>(hours * 3600.));
}

bool UsesEquivalentAge(const proto::StrengthCalibrationOptions& strength) {
  return strength.form() == proto::StrengthCalibrationOptions::HYPERBOLIC;
}

// The maturity index the strength relation reads.
double Index(const MaturitySample& maturity,
             const proto::CuringOptions& options) {
  return UsesEquivalentAge(options.strength())
             ? maturity.equivalent_age_hours
             : maturity.temperature_time_factor;
}

// Its growth per hour at 'temperature'.
double IndexRate(double temperature, const proto::CuringOptions& options) {
  return UsesEquivalentAge(options.strength())
             ? ArrheniusAgeFactor(temperature, options.maturity())
             : NurseSaulRate(temperature, options.maturity());
}

// The index at which the strength reaches the required strength (the
// calibration solved for it); nullopt when it never does (a hyperbolic limit
// at or below the requirement).
std::optional<double> RequiredIndex(
    const proto::StrengthCalibrationOptions& strength) {
  const double required = RequiredStrength(strength);
  if (UsesEquivalentAge(strength)) {
    const double limit = strength.hyperbolic_limiting_strength();
    if (required >= limit) return std::nullopt;
    return strength.hyperbolic_offset_hours() +
           required /
               (strength.hyperbolic_rate_constant() * (limit - required));
  }
  return std::exp((required - strength.log_a()) / strength.log_b());
}

// Hours to gain 'remaining' of the index at a constant 'rate' per hour.
std::optional<double> HoursAtRate(double remaining, double rate) {
  if (remaining <= 0.) return 0.;
  if (!(rate > 0.)) return std::nullopt;
  return remaining / rate;
}

// The running integral of an index rate over a time grid, for assumptions
// that change with time (the same for every point, so integrated once).
class CumulativeIndex {
 public:
  CumulativeIndex(common::Time start, common::Time end, double step_hours,
                  const std::function<double(common::Time)>& rate)
      : start_(start), step_hours_(step_hours) {
    values_.push_back(0.);
    for (common::Time a = start; a < end; a = AddHours(a, step_hours)) {
      values_.push_back(values_.back() +
                        rate(AddHours(a, 0.5 * step_hours)) * step_hours);
    }
  }

  // The first time at which the integral since 'from' reaches 'amount';
  // nullopt when that is after the grid's end.
  std::optional<common::Time> Reach(common::Time from, double amount) const {
    if (amount <= 0.) return from;
    const double target = At(from) + amount;
    const auto it = std::lower_bound(values_.begin(), values_.end(), target);
    if (it == values_.end()) return std::nullopt;
    const size_t k = static_cast<size_t>(it - values_.begin());
    if (k == 0) return start_;
    const double step = values_[k] - values_[k - 1];
    const double fraction = step > 0. ? (target - values_[k - 1]) / step : 0.;
    return std::max(
        from, AddHours(start_,
                       (static_cast<double>(k - 1) + fraction) * step_hours_));
  }

 private:
  double At(common::Time time) const {
    const double x = HoursBetween(start_, time) / step_hours_;
    if (x <= 0.) return values_.front();
    const size_t k = static_cast<size_t>(std::floor(x));
    if (k + 1 >= values_.size()) return values_.back();
    return values_[k] + (x - k) * (values_[k + 1] - values_[k]);
  }

  common::Time start_;
  double step_hours_;
  std::vector<double> values_;  // at start_ + k step_hours_
};

// nullopt is "never": the earlier and the later of two times.
std::optional<common::Time> Earlier(const std::optional<common::Time>& a,
                                    const std::optional<common::Time>& b) {
  if (!a.has_value()) return b;
  if (!b.has_value()) return a;
  return std::min(*a, *b);
}
std::optional<common::Time> Later(const std::optional<common::Time>& a,
                                  const std::optional<common::Time>& b) {
  if (!a.has_value() || !b.has_value()) return std::nullopt;
  return std::max(*a, *b);
}

// The index rate a point showed over its latest rate_samples samples; nullopt
// with fewer than two samples (the pour-to-first-sample span is assumed, not
// measured).
std::optional<double> MeasuredIndexRate(const MeasurementPoint& point,
                                        const PointAnalysis& analysis,
                                        const proto::CuringOptions& options) {
  const int n = static_cast<int>(point.samples.size());
  const int first = std::max(0, n - options.forecast().rate_samples());
  if (n < 2 || first >= n - 1) return std::nullopt;
  const common::Time from = point.samples[first].time;
  const common::Time to = point.samples[n - 1].time;
  const double hours = HoursBetween(from, to);
  if (!(hours > 0.)) return std::nullopt;
  return (Index(MaturityAt(analysis.maturity_curve, to), options) -
          Index(MaturityAt(analysis.maturity_curve, from), options)) /
         hours;
}

// The index gained between the pour and the point's first sample, where the
// temperature was not measured, under the two assumptions the options offer
// (a ramp from the placement temperature, the first sample held) minus what
// the analysis assumed: {least, most} (both 0 without a pour or an assumed
// span). The band takes both: the unmeasured start is often the largest
// uncertainty of the maturity so far.
std::pair<double, double> UnmeasuredStartRange(
    const PointAnalysis& analysis, const proto::CuringOptions& options) {
  const std::vector<TemperatureKnot>& knots = analysis.history.knots();
  if (!analysis.pour_time.has_value() || knots.empty()) return {0., 0.};
  const TemperatureKnot& first = knots.front().measured ? knots[0] : knots[1];
  if (!(*analysis.pour_time < first.time)) return {0., 0.};
  const auto gained = [&](double temperature_at_pour) {
    const TemperatureHistory span(
        {{*analysis.pour_time, temperature_at_pour, /*measured=*/false}, first},
        proto::CuringInterpolationOptions::LINEAR);
    const std::vector<MaturitySample> curve = IntegrateMaturity(
        span, first.time, options.interpolation(), options.maturity());
    return Index(curve.back(), options);
  };
  // What the analysis counted there (nothing when it assumed nothing).
  const double assumed =
      knots.front().measured ? 0. : gained(knots.front().temperature);
  const double ramp =
      gained(options.interpolation().placement_temperature()) - assumed;
  const double hold = gained(first.temperature) - assumed;
  return {std::min({0., ramp, hold}), std::max({0., ramp, hold})};
}

// The three assumption curves (colder, as assumed, warmer) for assumptions
// that change with time; empty for HOLD_LAST_TEMPERATURE.
struct AssumptionCurves {
  std::vector<CumulativeIndex> curves;  // uncertainty -1, 0, +1
};

PointForecast ForecastPoint(const MeasurementPoint& point,
                            const PointAnalysis& analysis,
                            const TemperatureAssumption& assumption,
                            const AssumptionCurves& curves,
                            const std::optional<double>& required_index,
                            common::Time horizon_end,
                            const proto::CuringOptions& options) {
  PointForecast forecast;
  if (point.samples.empty() || !analysis.latest_maturity.has_value()) {
    return forecast;
  }
  if (analysis.required_strength_time.has_value()) {
    forecast.state = ForecastState::kReached;
    forecast.expected = forecast.earliest = forecast.latest =
        analysis.required_strength_time;
    return forecast;
  }
  forecast.state = ForecastState::kForecast;
  if (!required_index.has_value()) return forecast;
  const double remaining =
      *required_index - Index(*analysis.latest_maturity, options);
  const common::Time last = *analysis.latest_sample_time;
  const double hours_left = HoursBetween(last, horizon_end);
  const auto within =
      [&](const std::optional<double>& hours) -> std::optional<common::Time> {
    if (!hours.has_value() || *hours > hours_left) return std::nullopt;
    return AddHours(last, *hours);
  };
  const auto [least, most] = UnmeasuredStartRange(analysis, options);
  const double uncertainty = options.forecast().temperature_uncertainty();
  // Colder, as assumed, warmer; the colder with the least maturity so far,
  // the warmer with the most.
  const double to_go[3] = {remaining - least, remaining, remaining - most};
  std::optional<common::Time> at[3];
  for (int k = 0; k < 3; ++k) {
    if (assumption.holds_latest()) {
      at[k] =
          within(HoursAtRate(to_go[k], IndexRate(*analysis.latest_temperature +
                                                     (k - 1) * uncertainty,
                                                 options)));
    } else {
      at[k] = curves.curves[k].Reach(last, to_go[k]);
    }
  }
  forecast.expected = at[1];
  forecast.earliest = at[2];
  forecast.latest = at[0];
  const std::optional<double> measured =
      MeasuredIndexRate(point, analysis, options);
  if (measured.has_value()) {
    forecast.earliest =
        Earlier(forecast.earliest, within(HoursAtRate(to_go[2], *measured)));
    forecast.latest =
        Later(forecast.latest, within(HoursAtRate(to_go[0], *measured)));
  }
  return forecast;
}

// The element at the 'fraction' quantile of 'times' (nullopt sorts last).
std::optional<common::Time> Quantile(
    std::vector<std::optional<common::Time>> times, double fraction) {
  if (times.empty()) return std::nullopt;
  std::sort(times.begin(), times.end(), [](const auto& a, const auto& b) {
    if (!a.has_value()) return false;
    if (!b.has_value()) return true;
    return *a < *b;
  });
  const size_t rank = static_cast<size_t>(
      std::ceil(fraction * static_cast<double>(times.size()) - 1e-9));
  return times[std::clamp<size_t>(rank, 1, times.size()) - 1];
}

std::string Alerts(int count) {
  return absl::StrCat(count, count == 1 ? " alert" : " alerts");
}

std::string When(const std::optional<common::Time>& time) {
  return time.has_value() ? FormatIsoTime(*time) : "not within the horizon";
}

void Classify(const proto::CuringOptions& options, int num_latest_alerts,
              int64_t latest_session, int num_earlier_alerts,
              const std::string& required, WallForecast* wall) {
  const double percent = 100. * options.forecast().wall_fraction();
  if (wall->num_measured == 0) {
    wall->status = WallStatus::kNoData;
    wall->reason = "no session measured this wall";
  } else if (num_latest_alerts > 0) {
    wall->status = WallStatus::kAlert;
    wall->reason =
        absl::StrCat(Alerts(num_latest_alerts),
                     " in its latest session (session ", latest_session, ")");
  } else if (wall->ready) {
    wall->status = WallStatus::kReady;
    wall->reason = absl::StrFormat("%g %% of its points reached %s by %s",
                                   percent, required, When(wall->expected));
  } else if (!wall->latest.has_value()) {
    wall->status = WallStatus::kAtRisk;
    wall->reason = absl::StrCat("its slowest points may not reach ", required,
                                " within the forecast horizon");
  } else if (wall->planned.has_value() && *wall->latest > *wall->planned) {
    wall->status = WallStatus::kAtRisk;
    wall->reason =
        absl::StrCat("it may be ready only by ", When(wall->latest),
                     ", after the planned ", FormatIsoTime(*wall->planned));
  } else if (num_earlier_alerts > 0) {
    wall->status = WallStatus::kAtRisk;
    wall->reason =
        absl::StrCat(Alerts(num_earlier_alerts), " before its latest session");
  } else {
    wall->status = WallStatus::kOnTrack;
    wall->reason =
        absl::StrCat("expected ", When(wall->expected), " (between ",
                     When(wall->earliest), " and ", When(wall->latest), ")");
  }
}

absl::Status RequireFinite(double value, const std::string& key) {
  if (!std::isfinite(value)) {
    return absl::InvalidArgumentError(
        absl::StrCat("forecast.", key, " = ", value, ": expected a number"));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<std::vector<std::pair<common::Time, double>>> ReadForecastCsv(
    const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    return absl::NotFoundError(
        absl::StrCat("forecast CSV '", path, "': cannot be read"));
  }
  std::vector<std::pair<common::Time, double>> rows;
  std::string line;
  bool header = false;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string where = absl::StrCat(path, ":", number, ": ");
    const absl::string_view text = absl::StripAsciiWhitespace(line);
    if (text.empty() || text[0] == '#') continue;
    if (!header) {
      if (text != "time,temperature") {
        return absl::InvalidArgumentError(absl::StrCat(
            where, "expected the header \"time,temperature\", got \"", text,
            "\""));
      }
      header = true;
      continue;
    }
    const std::vector<absl::string_view> fields = absl::StrSplit(text, ',');
    if (fields.size() != 2) {
      return absl::InvalidArgumentError(absl::StrCat(
          where, "expected 2 fields (time,temperature), got ", fields.size()));
    }
    const absl::StatusOr<std::optional<common::Time>> time = ParseIsoTime(
        std::string(absl::StripAsciiWhitespace(fields[0])), "time");
    if (!time.ok() || !time->has_value()) {
      return absl::InvalidArgumentError(absl::StrCat(
          where, time.ok() ? "empty time" : time.status().message()));
    }
    double temperature = 0.;
    if (!absl::SimpleAtod(absl::StripAsciiWhitespace(fields[1]),
                          &temperature) ||
        !std::isfinite(temperature) || temperature <= kAbsoluteZero) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, "temperature \"", fields[1],
                       "\" is not a temperature in degC"));
    }
    if (!rows.empty() && !(rows.back().first < **time)) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, "time ", FormatIsoTime(**time),
                       " is not after the previous row's"));
    }
    rows.emplace_back(**time, temperature);
  }
  if (rows.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("forecast CSV '", path, "': no rows"));
  }
  return rows;
}

absl::StatusOr<TemperatureAssumption> TemperatureAssumption::FromOptions(
    const proto::CuringForecastOptions& options) {
  TemperatureAssumption assumption;
  assumption.mode_ = options.temperature();
  assumption.profile_.assign(options.daily_profile().begin(),
                             options.daily_profile().end());
  assumption.utc_offset_hours_ = options.profile_utc_offset_hours();
  if (assumption.mode_ == proto::CuringForecastOptions::FORECAST_CSV) {
    assumption.csv_path_ = options.forecast_csv();
    absl::StatusOr<std::vector<std::pair<common::Time, double>>> rows =
        ReadForecastCsv(options.forecast_csv());
    if (!rows.ok()) return rows.status();
    assumption.series_ = std::move(*rows);
  }
  return assumption;
}

double TemperatureAssumption::At(common::Time time, double latest) const {
  switch (mode_) {
    case proto::CuringForecastOptions::DAILY_PROFILE: {
      const double hours = common::ToSeconds(time) / 3600. + utc_offset_hours_;
      double hour_of_day = std::fmod(hours, kHoursPerDay);
      if (hour_of_day < 0.) hour_of_day += kHoursPerDay;
      const int k =
          std::min(kHoursPerDay - 1, static_cast<int>(std::floor(hour_of_day)));
      const double f = hour_of_day - k;
      return profile_[k] + f * (profile_[(k + 1) % kHoursPerDay] - profile_[k]);
    }
    case proto::CuringForecastOptions::FORECAST_CSV: {
      if (time <= series_.front().first) return series_.front().second;
      if (time >= series_.back().first) return series_.back().second;
      const auto b = std::lower_bound(
          series_.begin(), series_.end(), time,
          [](const auto& row, common::Time t) { return row.first < t; });
      const auto a = b - 1;
      const double f =
          HoursBetween(a->first, time) / HoursBetween(a->first, b->first);
      return a->second + f * (b->second - a->second);
    }
    default:
      return latest;
  }
}

std::string TemperatureAssumption::Describe() const {
  switch (mode_) {
    case proto::CuringForecastOptions::DAILY_PROFILE: {
      const auto [low, high] =
          std::minmax_element(profile_.begin(), profile_.end());
      return absl::StrFormat(
          "every point follows the daily profile in curing.lua (%.1f to "
          "%.1f °C, local time UTC%+g)",
          *low, *high, utc_offset_hours_);
    }
    case proto::CuringForecastOptions::FORECAST_CSV:
      return absl::StrFormat(
          "every point follows the forecast %s (%d rows, %s to %s; the "
          "nearest row's temperature outside them)",
          csv_path_, series_.size(), FormatIsoTime(series_.front().first),
          FormatIsoTime(series_.back().first));
    default:
      return "each point keeps its latest measured temperature";
  }
}

absl::Status CheckForecastOptions(const proto::CuringForecastOptions& options) {
  if (!proto::CuringForecastOptions::Temperature_IsValid(
          options.temperature())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "forecast.temperature: unknown value ", options.temperature()));
  }
  if (options.temperature() == proto::CuringForecastOptions::DAILY_PROFILE) {
    if (options.daily_profile_size() != kHoursPerDay) {
      return absl::InvalidArgumentError(absl::StrCat(
          "forecast.daily_profile: DAILY_PROFILE needs 24 temperatures "
          "(degC at 00:00, 01:00, ... 23:00), got ",
          options.daily_profile_size()));
    }
    for (int k = 0; k < kHoursPerDay; ++k) {
      const double t = options.daily_profile(k);
      if (!std::isfinite(t) || t <= kAbsoluteZero) {
        return absl::InvalidArgumentError(
            absl::StrCat("forecast.daily_profile[", k + 1, "] = ", t,
                         ": expected a temperature in degC"));
      }
    }
  }
  if (options.temperature() == proto::CuringForecastOptions::FORECAST_CSV &&
      options.forecast_csv().empty()) {
    return absl::InvalidArgumentError(
        "forecast.forecast_csv: FORECAST_CSV needs the file (or give "
        "--forecast_csv)");
  }
  for (const absl::Status& status :
       {RequireFinite(options.profile_utc_offset_hours(),
                      "profile_utc_offset_hours"),
        RequireFinite(options.temperature_uncertainty(),
                      "temperature_uncertainty"),
        RequireFinite(options.horizon_hours(), "horizon_hours"),
        RequireFinite(options.planned_hours_after_pour(),
                      "planned_hours_after_pour")}) {
    if (!status.ok()) return status;
  }
  if (std::abs(options.profile_utc_offset_hours()) > 14.) {
    return absl::InvalidArgumentError(
        "forecast.profile_utc_offset_hours: expected -14 to 14");
  }
  if (options.temperature_uncertainty() < 0.) {
    return absl::InvalidArgumentError(
        "forecast.temperature_uncertainty: expected >= 0 degC");
  }
  if (options.rate_samples() < 2) {
    return absl::InvalidArgumentError(
        absl::StrCat("forecast.rate_samples = ", options.rate_samples(),
                     ": expected >= 2 (a rate needs two samples)"));
  }
  if (!(options.horizon_hours() > 0.)) {
    return absl::InvalidArgumentError("forecast.horizon_hours: expected > 0");
  }
  if (!(options.wall_fraction() > 0.) || options.wall_fraction() > 1.) {
    return absl::InvalidArgumentError(
        "forecast.wall_fraction: expected a fraction in (0, 1], e.g. 0.95");
  }
  if (options.planned_hours_after_pour() < 0.) {
    return absl::InvalidArgumentError(
        "forecast.planned_hours_after_pour: expected >= 0 (0: no plan)");
  }
  return absl::OkStatus();
}

std::string WallStatusName(WallStatus status) {
  switch (status) {
    case WallStatus::kReady:
      return "ready";
    case WallStatus::kOnTrack:
      return "on track";
    case WallStatus::kAtRisk:
      return "at risk";
    case WallStatus::kAlert:
      return "alert";
    case WallStatus::kNoData:
      return "no data";
  }
  return "";
}

absl::StatusOr<SiteForecast> ForecastSite(const SiteSeries& site,
                                          const SiteAnalysis& analysis,
                                          const proto::CuringOptions& options) {
  absl::Status status = CheckForecastOptions(options.forecast());
  if (!status.ok()) return status;
  absl::StatusOr<TemperatureAssumption> assumption =
      TemperatureAssumption::FromOptions(options.forecast());
  if (!assumption.ok()) return assumption.status();
  SiteForecast forecast;
  forecast.evaluation_time = analysis.evaluation_time;
  forecast.horizon_end =
      AddHours(analysis.evaluation_time, options.forecast().horizon_hours());
  forecast.assumption = assumption->Describe();
  forecast.required_strength = DescribeRequiredStrength(options.strength());
  const std::optional<double> required_index =
      RequiredIndex(options.strength());

  AssumptionCurves curves;
  if (!assumption->holds_latest()) {
    std::optional<common::Time> start;
    for (const PointAnalysis& point : analysis.points) {
      if (point.latest_sample_time.has_value()) {
        start = start.has_value() ? std::min(*start, *point.latest_sample_time)
                                  : *point.latest_sample_time;
      }
    }
    const double uncertainty = options.forecast().temperature_uncertainty();
    for (int k = 0; k < 3; ++k) {
      curves.curves.emplace_back(
          start.value_or(analysis.evaluation_time), forecast.horizon_end,
          options.interpolation().integration_step_hours(),
          [&](common::Time t) {
            return IndexRate(assumption->At(t, 0.) + (k - 1) * uncertainty,
                             options);
          });
    }
  }
  for (size_t i = 0; i < site.points.size(); ++i) {
    forecast.points.push_back(ForecastPoint(site.points[i], analysis.points[i],
                                            *assumption, curves, required_index,
                                            forecast.horizon_end, options));
  }

  // Walls: the quantile of their measured points, then the status.
  std::map<int64_t, size_t> index_of_wall;
  for (const Wall& wall : site.walls) {
    index_of_wall[wall.id] = forecast.walls.size();
    WallForecast w;
    w.wall_id = wall.id;
    const WallPourTime* pour = analysis.pour_times.Find(wall.id);
    if (options.forecast().planned_hours_after_pour() > 0. && pour != nullptr &&
        pour->time.has_value()) {
      w.planned =
          AddHours(*pour->time, options.forecast().planned_hours_after_pour());
    }
    forecast.walls.push_back(w);
  }
  std::vector<std::vector<std::optional<common::Time>>> expected(
      site.walls.size()),
      earliest(site.walls.size()), latest(site.walls.size()),
      reached(site.walls.size());
  std::map<int64_t, int64_t> latest_session_of_wall;
  std::map<int64_t, size_t> session_order;
  for (size_t k = 0; k < site.sessions.size(); ++k) {
    session_order[site.sessions[k].id] = k;
  }
  for (size_t i = 0; i < site.points.size(); ++i) {
    const size_t w = index_of_wall.at(site.points[i].wall_id);
    WallForecast& wall = forecast.walls[w];
    ++wall.num_points;
    for (const Sample& sample : site.points[i].samples) {
      auto& latest_session = latest_session_of_wall[wall.wall_id];
      if (latest_session == 0 ||
          session_order[sample.session_id] > session_order[latest_session]) {
        latest_session = sample.session_id;
      }
    }
    const PointForecast& p = forecast.points[i];
    if (p.state == ForecastState::kNoData) continue;
    ++wall.num_measured;
    if (p.state == ForecastState::kReached) {
      ++wall.num_reached;
      reached[w].push_back(p.expected);
    }
    expected[w].push_back(p.expected);
    earliest[w].push_back(p.earliest);
    latest[w].push_back(p.latest);
  }
  const double fraction = options.forecast().wall_fraction();
  for (size_t w = 0; w < forecast.walls.size(); ++w) {
    WallForecast& wall = forecast.walls[w];
    const int needed = static_cast<int>(
        std::ceil(fraction * static_cast<double>(wall.num_measured) - 1e-9));
    wall.ready = wall.num_measured > 0 && wall.num_reached >= needed;
    wall.expected = Quantile(expected[w], fraction);
    wall.earliest = Quantile(earliest[w], fraction);
    wall.latest = Quantile(latest[w], fraction);
    int latest_alerts = 0, earlier_alerts = 0;
    const int64_t latest_session = latest_session_of_wall[wall.wall_id];
    for (const Alert& alert : analysis.alerts) {
      if (alert.wall_id != wall.wall_id) continue;
      ++(alert.session_id == latest_session ? latest_alerts : earlier_alerts);
    }
    Classify(options, latest_alerts, latest_session, earlier_alerts,
             forecast.required_strength, &wall);
  }
  return forecast;
}

}  // namespace curing
}  // namespace thermal_slam
