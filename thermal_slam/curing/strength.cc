#include "thermal_slam/curing/strength.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace thermal_slam {
namespace curing {
namespace {

absl::Status RequireFinite(double value, const char* key, bool positive) {
  if (!std::isfinite(value) || (positive && !(value > 0.))) {
    return absl::InvalidArgumentError(
        absl::StrCat("strength.", key, " = ", value, ": expected a finite",
                     positive ? " positive" : "", " number"));
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status CheckStrengthCalibration(
    const proto::StrengthCalibrationOptions& options) {
  absl::Status status = RequireFinite(options.required_strength(),
                                      "required_strength", /*positive=*/true);
  if (!status.ok()) return status;
  if (options.has_required_fraction_of_specified_strength()) {
    const double fraction = options.required_fraction_of_specified_strength();
    if (!std::isfinite(fraction) || !(fraction > 0.) || fraction > 1.) {
      return absl::InvalidArgumentError(absl::StrCat(
          "strength.required_fraction_of_specified_strength = ", fraction,
          ": expected a fraction in (0, 1], e.g. 0.7"));
    }
    if (!options.has_specified_strength()) {
      return absl::InvalidArgumentError(
          "strength.required_fraction_of_specified_strength needs "
          "strength.specified_strength (f'c, MPa)");
    }
  }
  if (options.has_specified_strength()) {
    status = RequireFinite(options.specified_strength(), "specified_strength",
                           /*positive=*/true);
    if (!status.ok()) return status;
  }
  switch (options.form()) {
    case proto::StrengthCalibrationOptions::LOGARITHMIC:
      status = RequireFinite(options.log_a(), "log_a", /*positive=*/false);
      if (status.ok()) {
        status = RequireFinite(options.log_b(), "log_b", /*positive=*/true);
      }
      return status;
    case proto::StrengthCalibrationOptions::HYPERBOLIC:
      status = RequireFinite(options.hyperbolic_limiting_strength(),
                             "hyperbolic_limiting_strength", true);
      if (status.ok()) {
        status = RequireFinite(options.hyperbolic_rate_constant(),
                               "hyperbolic_rate_constant", true);
      }
      if (status.ok()) {
        status = RequireFinite(options.hyperbolic_offset_hours(),
                               "hyperbolic_offset_hours", false);
      }
      return status;
    default:
      return absl::InvalidArgumentError(
          absl::StrCat("strength.form: unknown value ", options.form()));
  }
}

double RequiredStrength(const proto::StrengthCalibrationOptions& options) {
  if (options.has_required_fraction_of_specified_strength()) {
    return options.required_fraction_of_specified_strength() *
           options.specified_strength();
  }
  return options.required_strength();
}

std::string DescribeRequiredStrength(
    const proto::StrengthCalibrationOptions& options) {
  if (options.has_required_fraction_of_specified_strength()) {
    return absl::StrFormat(
        "%.1f MPa (%g %% of f'c = %g MPa)", RequiredStrength(options),
        100. * options.required_fraction_of_specified_strength(),
        options.specified_strength());
  }
  return absl::StrFormat("%.1f MPa", options.required_strength());
}

double EstimateStrength(const MaturitySample& maturity,
                        const proto::StrengthCalibrationOptions& options) {
  if (options.form() == proto::StrengthCalibrationOptions::HYPERBOLIC) {
    const double age =
        maturity.equivalent_age_hours - options.hyperbolic_offset_hours();
    if (age <= 0.) return 0.;
    const double kt = options.hyperbolic_rate_constant() * age;
    return options.hyperbolic_limiting_strength() * kt / (1. + kt);
  }
  if (maturity.temperature_time_factor <= 0.) return 0.;
  return std::max(
      0., options.log_a() +
              options.log_b() * std::log(maturity.temperature_time_factor));
}

std::optional<common::Time> TimeAtRequiredStrength(
    const std::vector<MaturitySample>& curve,
    const proto::StrengthCalibrationOptions& options) {
  const double required = RequiredStrength(options);
  for (size_t i = 0; i < curve.size(); ++i) {
    const double s_b = EstimateStrength(curve[i], options);
    if (s_b < required) continue;
    if (i == 0) return curve[0].time;
    const double s_a = EstimateStrength(curve[i - 1], options);
    const double fraction = (required - s_a) / (s_b - s_a);
    return curve[i - 1].time +
           std::chrono::duration_cast<common::Duration>(
               (curve[i].time - curve[i - 1].time) * fraction);
  }
  return std::nullopt;
}

}  // namespace curing
}  // namespace thermal_slam
