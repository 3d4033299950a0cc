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
  if (fitted_drift) return "offset, gain and drift";
  if (fitted_gain) return "offset and gain";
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
    const double max_distance) {
  if (points.empty()) {
    return absl::FailedPreconditionError(absl::StrCat(
        readings.path, ": the session has no thermal map to anchor"));
  }
  TemperatureCorrection correction;
  correction.path = readings.path;
  correction.reference_time_s = Seconds(session_start);
  const double start = Seconds(session_start), end = Seconds(session_end);
  const double max_squared = max_distance * max_distance;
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
          reading.position.z(), std::sqrt(nearest), max_distance));
    }
    probe.map = sum / probe.num_points;
    probe.view_time_s = time_sum / probe.num_points;
    correction.probes.push_back(probe);
  }

  // What the probes can tell apart.
  const int n = static_cast<int>(correction.probes.size());
  double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
  std::vector<double> view_times;
  for (const ProbeResidual& probe : correction.probes) {
    t_min = std::min(t_min, probe.reference);
    t_max = std::max(t_max, probe.reference);
    view_times.push_back(probe.view_time_s);
  }
  std::sort(view_times.begin(), view_times.end());
  int distinct_times = 1;
  for (size_t i = 1; i < view_times.size(); ++i) {
    if (view_times[i] - view_times[i - 1] >= kMinViewTimeSeparationS) {
      ++distinct_times;
    }
  }
  correction.fitted_gain = n >= 2 && t_max - t_min >= kMinGainSpanCelsius;
  correction.fitted_drift = correction.fitted_gain && n >= 3 &&
                            distinct_times >= kMinDistinctViewTimes;
  if (n >= 2 && !correction.fitted_gain) {
    correction.note = absl::StrFormat(
        "gain not fitted: the probes' temperatures span %.2f degC (< %.2f)",
        t_max - t_min, kMinGainSpanCelsius);
  } else if (n >= 3 && !correction.fitted_drift) {
    correction.note = absl::StrFormat(
        "drift not fitted: the camera saw the probes' spots at %d distinct "
        "times (%d s apart; needs %d)",
        distinct_times, static_cast<int>(kMinViewTimeSeparationS),
        kMinDistinctViewTimes);
  }

  // Least squares M = gain * T + offset + drift * (t - t0), in the columns
  // the probes determine.
  const int columns =
      1 + (correction.fitted_gain ? 1 : 0) + (correction.fitted_drift ? 1 : 0);
  Eigen::MatrixXd a(n, columns);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    const ProbeResidual& probe = correction.probes[i];
    int c = 0;
    a(i, c++) = 1.;
    if (correction.fitted_gain) a(i, c++) = probe.reference;
    if (correction.fitted_drift) {
      a(i, c++) = probe.view_time_s - correction.reference_time_s;
    }
    // Without a gain column, M - T = offset (+ drift).
    b(i) = correction.fitted_gain ? probe.map : probe.map - probe.reference;
  }
  const Eigen::VectorXd x = a.colPivHouseholderQr().solve(b);
  correction.offset = x(0);
  if (correction.fitted_gain) correction.gain = x(1);
  if (correction.fitted_drift) correction.drift_per_s = x(2);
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
      "read = gain * true + offset + drift * (view time - t0) with offset "
      "%.4f degC, gain %.5f, drift %.5f degC per 10 min, t0 %.3f s; rms "
      "residual %.3f degC",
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
      "reference temperatures (%s, %d probes): fitted %s: offset %+.3f degC, "
      "gain %.4f, drift %+.3f degC per 10 min; applied to the thermal map\n",
      correction.path, correction.probes.size(), correction.ModelName(),
      correction.offset, correction.gain, 600. * correction.drift_per_s);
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
