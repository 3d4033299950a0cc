#include "thermal_slam/thermal/reference_temperatures.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "Eigen/Dense"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/strings/string_view.h"
#include "absl/strings/strip.h"

namespace thermal_slam {
namespace thermal {
namespace {

constexpr double kAbsoluteZeroCelsius = -273.15;
constexpr const char* kColumns[] = {"time", "x", "y", "z", "temperature_c"};
constexpr int kNumColumns = 5;

double Seconds(const common::Time time) {
  return static_cast<double>(common::ToNanoseconds(time)) * 1e-9;
}

// The view time of a map point: the middle of its first and last view.
double ViewTime(const ThermalMapPoint& point) {
  return 0.5 * (Seconds(point.first_time) + Seconds(point.last_time));
}

// The MAP estimate of (offset, gain, drift) from the probes' map values and
// the priors (reference_temperatures.h), by the normal equations of the
// whitened residuals: a probe's
//   (offset_c + gain (T - T_c) + drift (t - t_c) - M) / s_p
// and the priors' (gain - 1) / s_g and drift / s_d. The model is centred on
// the probes' mean temperature T_c and mean view time t_c, so that the priors
// hold the slopes there and the offset is free (at least one probe fixes it).
void SolveCorrection(const double reading_stddev,
                     TemperatureCorrection* correction) {
  const double drift_prior = kDriftPriorStddevCelsiusPer10Min / 600.;
  double mean_temperature = 0., mean_time = 0.;
  for (const ProbeResidual& probe : correction->probes) {
    mean_temperature += probe.reference / correction->probes.size();
    mean_time += (probe.view_time_s - correction->reference_time_s) /
                 correction->probes.size();
  }
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  information(1, 1) = 1. / (kGainPriorStddev * kGainPriorStddev);
  weighted[1] = information(1, 1);  // the prior's gain of 1
  information(2, 2) = 1. / (drift_prior * drift_prior);
  const double w = 1. / (reading_stddev * reading_stddev);
  for (const ProbeResidual& probe : correction->probes) {
    const Eigen::Vector3d row(
        1., probe.reference - mean_temperature,
        probe.view_time_s - correction->reference_time_s - mean_time);
    information += w * row * row.transpose();
    weighted += w * probe.map * row;
  }
  const Eigen::LDLT<Eigen::Matrix3d> solver(information);
  const Eigen::Vector3d x = solver.solve(weighted);
  const Eigen::Matrix3d covariance = solver.solve(Eigen::Matrix3d::Identity());
  correction->gain = x[1];
  correction->drift_per_s = x[2];
  // M = gain T + offset + drift (t - t0) with the offset at T = 0, t = t0.
  correction->offset = x[0] - x[1] * mean_temperature - x[2] * mean_time;
  correction->offset_stddev = std::sqrt(covariance(0, 0));
  correction->gain_stddev = std::sqrt(covariance(1, 1));
  correction->drift_stddev_per_s = std::sqrt(covariance(2, 2));
  correction->fitted_gain =
      correction->gain_stddev <= kDeterminedFraction * kGainPriorStddev;
  correction->fitted_drift =
      correction->drift_stddev_per_s <= kDeterminedFraction * drift_prior;
  if (correction->probes.size() < 2) return;
  std::vector<std::string> held;
  if (!correction->fitted_gain) {
    held.push_back(absl::StrFormat("gain (prior 1 +- %.3f)", kGainPriorStddev));
  }
  if (!correction->fitted_drift) {
    held.push_back(absl::StrFormat("drift (prior 0 +- %.1f degC per 10 min)",
                                   kDriftPriorStddevCelsiusPer10Min));
  }
  if (held.empty()) return;
  correction->note = absl::StrCat(
      "not determined by the probes, so leaning on the camera's prior: ",
      absl::StrJoin(held, " and "),
      " (the probes' temperatures or the times the camera saw their spots "
      "vary too little to tell it from the offset)");
}

// Residuals (in map degC) far beyond the stated reading error mean that the
// probes, or the map at their spots, are worse than stated, and the fit has
// followed them: say so. With fewer than three probes the residuals are
// nearly zero by construction and tell nothing.
void NoteProbesWorseThanStated(const double reading_stddev,
                               TemperatureCorrection* correction) {
  if (correction->probes.size() < 3) return;
  double sum = 0.;
  for (const ProbeResidual& probe : correction->probes) {
    const double in_map = probe.residual() * correction->gain;
    sum += in_map * in_map;
  }
  const double rms = std::sqrt(sum / correction->probes.size());
  if (rms <= kMaxResidualInStddevs * reading_stddev) return;
  if (!correction->note.empty()) correction->note += "; ";
  correction->note += absl::StrFormat(
      "the probes disagree with the corrected map by %.3f degC RMS, more "
      "than %.0f times --reference_stddev (%.3f degC): the probes or the map "
      "at their spots are worse than stated, and the gain and drift may "
      "follow them",
      rms, kMaxResidualInStddevs, reading_stddev);
}

}  // namespace

absl::StatusOr<ReferenceReadings> ParseReferenceTemperatures(
    const std::string& path, const std::string& text) {
  ReferenceReadings result;
  result.path = path;
  bool header = false;
  int number = 0;
  for (const absl::string_view raw : absl::StrSplit(text, '\n')) {
    ++number;
    const absl::string_view line = absl::StripAsciiWhitespace(raw);
    if (line.empty() || line[0] == '#') continue;
    const std::string where = absl::StrCat(path, ":", number, ": ");
    if (!header) {
      if (line != kReferenceTemperaturesHeader) {
        return absl::InvalidArgumentError(absl::StrCat(
            where, "expected the header \"", kReferenceTemperaturesHeader,
            "\", got \"", line, "\""));
      }
      header = true;
      continue;
    }
    const std::vector<absl::string_view> fields = absl::StrSplit(line, ',');
    if (fields.size() != kNumColumns) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, "expected ", kNumColumns, " columns (",
                       kReferenceTemperaturesHeader, "), got ", fields.size()));
    }
    double values[kNumColumns];
    for (int column = 0; column < kNumColumns; ++column) {
      const absl::string_view field =
          absl::StripAsciiWhitespace(fields[column]);
      if (!absl::SimpleAtod(field, &values[column]) ||
          !std::isfinite(values[column])) {
        return absl::InvalidArgumentError(
            absl::StrCat(where, "column ", column + 1, " (", kColumns[column],
                         "): expected a finite number, got \"", field, "\""));
      }
    }
    if (!(values[4] > kAbsoluteZeroCelsius)) {
      return absl::InvalidArgumentError(absl::StrCat(
          where, "column 5 (temperature_c): expected degC above -273.15, got ",
          values[4]));
    }
    ReferenceReading reading;
    reading.line = number;
    reading.time_s = values[0];
    reading.position = Eigen::Vector3d(values[1], values[2], values[3]);
    reading.temperature = values[4];
    result.readings.push_back(reading);
  }
  if (result.readings.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": no readings (expected the header \"",
                     kReferenceTemperaturesHeader, "\" and at least one row)"));
  }
  return result;
}

absl::StatusOr<ReferenceReadings> ReadReferenceTemperatures(
    const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return absl::NotFoundError(
        absl::StrCat("--reference_temperatures: cannot read '", path, "'"));
  }
  std::stringstream text;
  text << in.rdbuf();
  return ParseReferenceTemperatures(path, text.str());
}

std::string TemperatureCorrection::ModelName() const {
  if (fitted_gain && fitted_drift) return "offset, gain and drift";
  if (fitted_gain) return "offset and gain";
  if (fitted_drift) return "offset and drift";
  return "offset";
}

double TemperatureCorrection::Correct(const double map_celsius,
                                      const double view_time_s) const {
  return (map_celsius - offset -
          drift_per_s * (view_time_s - reference_time_s)) /
         gain;
}

double TemperatureCorrection::RmsResidual() const {
  if (probes.empty()) return 0.;
  double sum = 0.;
  for (const ProbeResidual& probe : probes) {
    sum += probe.residual() * probe.residual();
  }
  return std::sqrt(sum / probes.size());
}

absl::StatusOr<TemperatureCorrection> FitReferenceTemperatures(
    const ReferenceReadings& readings,
    const std::vector<ThermalMapPoint>& points,
    const common::Time session_start, const common::Time session_end,
    const ProbeFitOptions& options) {
  if (points.empty()) {
    return absl::FailedPreconditionError(absl::StrCat(
        readings.path, ": the session has no thermal map to anchor"));
  }
  TemperatureCorrection correction;
  correction.path = readings.path;
  correction.reference_time_s = Seconds(session_start);
  const double start = Seconds(session_start), end = Seconds(session_end);
  const double max_squared = options.max_distance * options.max_distance;
  for (const ReferenceReading& reading : readings.readings) {
    const std::string where = absl::StrCat(readings.path, ":", reading.line);
    if (!(reading.time_s >= start && reading.time_s <= end)) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: time %.3f s is outside the session (%.3f to %.3f s, the "
          "stamps of trajectory.tum)",
          where, reading.time_s, start, end));
    }
    ProbeResidual probe;
    probe.line = reading.line;
    probe.position = reading.position;
    probe.reference = reading.temperature;
    double nearest = std::numeric_limits<double>::infinity();
    double sum = 0., time_sum = 0.;
    for (const ThermalMapPoint& point : points) {
      const double d2 =
          (point.position.cast<double>() - reading.position).squaredNorm();
      nearest = std::min(nearest, d2);
      if (d2 > max_squared) continue;
      sum += point.temperature;
      time_sum += ViewTime(point);
      ++probe.num_points;
    }
    if (probe.num_points == 0) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s: the probe at (%.3f, %.3f, %.3f) is %.3f m from the nearest "
          "wall point of the thermal map; expected within %.3f m "
          "(--reference_max_distance)",
          where, reading.position.x(), reading.position.y(),
          reading.position.z(), std::sqrt(nearest), options.max_distance));
    }
    probe.map = sum / probe.num_points;
    probe.view_time_s = time_sum / probe.num_points;
    correction.probes.push_back(probe);
  }

  SolveCorrection(options.reading_stddev, &correction);
  if (!std::isfinite(correction.gain) || !std::isfinite(correction.offset) ||
      !std::isfinite(correction.drift_per_s) ||
      correction.gain < kMinPlausibleGain ||
      correction.gain > kMaxPlausibleGain) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s: the probes give a gain of %g (expected %g to %g): check their "
        "temperatures and positions",
        readings.path, correction.gain, kMinPlausibleGain, kMaxPlausibleGain));
  }
  for (ProbeResidual& probe : correction.probes) {
    probe.corrected = correction.Correct(probe.map, probe.view_time_s);
  }
  NoteProbesWorseThanStated(options.reading_stddev, &correction);
  return correction;
}

void ApplyTemperatureCorrection(const TemperatureCorrection& correction,
                                std::vector<ThermalMapPoint>* points) {
  for (ThermalMapPoint& point : *points) {
    point.temperature = static_cast<float>(
        correction.Correct(point.temperature, ViewTime(point)));
    point.standard_deviation =
        static_cast<float>(point.standard_deviation / correction.gain);
  }
}

std::string TemperatureCorrectionComment(
    const TemperatureCorrection& correction) {
  std::string text = absl::StrFormat(
      "temperatures anchored to %d contact probe(s) of %s: fitted %s; map "
      "read = gain * true + offset + drift * (view time - t0), a MAP fit "
      "with the camera's priors, with offset %.4f degC, gain %.5f, drift "
      "%.5f degC per 10 min, t0 %.3f s; rms residual %.3f degC",
      correction.probes.size(), correction.path, correction.ModelName(),
      correction.offset, correction.gain, 600. * correction.drift_per_s,
      correction.reference_time_s, correction.RmsResidual());
  if (!correction.note.empty()) absl::StrAppend(&text, "; ", correction.note);
  for (const ProbeResidual& probe : correction.probes) {
    absl::StrAppendFormat(
        &text,
        "\nprobe line %d at (%.3f, %.3f, %.3f): probe %.3f degC, map %.3f "
        "degC before and %.3f after the correction, residual %+.3f degC",
        probe.line, probe.position.x(), probe.position.y(), probe.position.z(),
        probe.reference, probe.map, probe.corrected, probe.residual());
  }
  return text;
}

std::string TemperatureCorrectionSummary(
    const TemperatureCorrection& correction) {
  std::string text = absl::StrFormat(
      "reference temperatures (%s, %d probes): fitted %s: offset %+.3f +- "
      "%.3f degC, gain %.4f +- %.4f, drift %+.3f +- %.3f degC per 10 min; "
      "applied to the thermal map\n",
      correction.path, correction.probes.size(), correction.ModelName(),
      correction.offset, correction.offset_stddev, correction.gain,
      correction.gain_stddev, 600. * correction.drift_per_s,
      600. * correction.drift_stddev_per_s);
  if (!correction.note.empty()) {
    absl::StrAppend(&text, "  ", correction.note, "\n");
  }
  for (const ProbeResidual& probe : correction.probes) {
    absl::StrAppendFormat(
        &text,
        "  line %d (%.2f, %.2f, %.2f): probe %.2f degC, map %.2f -> %.2f "
        "degC (%d points), residual %+.3f degC\n",
        probe.line, probe.position.x(), probe.position.y(), probe.position.z(),
        probe.reference, probe.map, probe.corrected, probe.num_points,
        probe.residual());
  }
  return text;
}

}  // namespace thermal
}  // namespace thermal_slam
