#include "thermal_slam/curing/maturity.h"

#include <algorithm>
#include <cmath>

#include "glog/logging.h"

namespace thermal_slam {
namespace curing {

double ActivationEnergy(double temperature,
                        const proto::MaturityOptions& options) {
  if (options.use_freiesleben_hansen_pedersen() &&
      temperature < options.fhp_threshold_temperature()) {
    return options.activation_energy() +
           options.fhp_slope() *
               (options.fhp_threshold_temperature() - temperature);
  }
  return options.activation_energy();
}

double NurseSaulRate(double temperature,
                     const proto::MaturityOptions& options) {
  return std::max(0., temperature - options.datum_temperature());
}

double ArrheniusAgeFactor(double temperature,
                          const proto::MaturityOptions& options) {
  const double t_kelvin = temperature + kZeroCelsiusInKelvin;
  const double reference_kelvin =
      options.reference_temperature() + kZeroCelsiusInKelvin;
  return std::exp(-ActivationEnergy(temperature, options) / kGasConstant *
                  (1. / t_kelvin - 1. / reference_kelvin));
}

std::vector<MaturitySample> IntegrateMaturity(
    const TemperatureHistory& history, common::Time until,
    const proto::CuringInterpolationOptions& interpolation,
    const proto::MaturityOptions& maturity) {
  std::vector<MaturitySample> curve;
  if (history.empty() || until < history.start()) return curve;
  CHECK_GT(interpolation.integration_step_hours(), 0.);
  const common::Time end = std::min(until, history.end());
  curve.push_back({history.start(), 0., 0.});
  MaturitySample running = curve.back();
  const std::vector<TemperatureKnot>& knots = history.knots();
  for (size_t i = 1; i < knots.size() && knots[i - 1].time < end; ++i) {
    const common::Time span_start = knots[i - 1].time;
    const common::Time span_end = std::min(knots[i].time, end);
    const double span_hours = HoursBetween(span_start, span_end);
    const int n = std::max(
        1, static_cast<int>(std::ceil(
               span_hours / interpolation.integration_step_hours() - 1e-9)));
    const common::Duration span = span_end - span_start;
    for (int k = 0; k < n; ++k) {
      const common::Time a = span_start + span * k / n;
      const common::Time b =
          k + 1 == n ? span_end : span_start + span * (k + 1) / n;
      const double dt_hours = HoursBetween(a, b);
      const std::optional<double> average =
          history.TemperatureAt(a + (b - a) / 2);
      CHECK(average.has_value());
      running.temperature_time_factor +=
          NurseSaulRate(*average, maturity) * dt_hours;
      running.equivalent_age_hours +=
          ArrheniusAgeFactor(*average, maturity) * dt_hours;
      running.time = b;
      curve.push_back(running);
    }
  }
  return curve;
}

MaturitySample MaturityAt(const std::vector<MaturitySample>& curve,
                          common::Time time) {
  if (curve.empty() || time <= curve.front().time) {
    return {time, 0., 0.};
  }
  if (time >= curve.back().time) {
    MaturitySample last = curve.back();
    last.time = time;
    return last;
  }
  const auto it = std::lower_bound(
      curve.begin(), curve.end(), time,
      [](const MaturitySample& s, common::Time t) { return s.time < t; });
  const MaturitySample& b = *it;
  const MaturitySample& a = *(it - 1);
  const double s =
      common::ToSeconds(time - a.time) / common::ToSeconds(b.time - a.time);
  return {time,
          a.temperature_time_factor +
              s * (b.temperature_time_factor - a.temperature_time_factor),
          a.equivalent_age_hours +
              s * (b.equivalent_age_hours - a.equivalent_age_hours)};
}

}  // namespace curing
}  // namespace thermal_slam
