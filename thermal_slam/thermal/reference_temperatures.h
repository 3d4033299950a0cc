#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_REFERENCE_TEMPERATURES_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_REFERENCE_TEMPERATURES_H_

// Anchoring a session's thermal map to contact readings (embedded maturity
// loggers, contact thermometers): `run` and `export`
// --reference_temperatures=FILE.csv.

#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/time.h"
#include "thermal_slam/thermal/thermal_map.h"

namespace thermal_slam {
namespace thermal {

// The CSV's header (its first line that is not empty or a '#' comment).
inline constexpr char kReferenceTemperaturesHeader[] =
    "time,x,y,z,temperature_c";

// One contact reading: 'time' in seconds since the Unix epoch (ROS time), the
// position in the session's map frame (trajectory.tum's, thermal_map.ply's),
// the temperature in degC.
struct ReferenceReading {
  int line = 0;  // in the CSV, 1-based
  double time_s = 0.;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double temperature = 0.;
};

struct ReferenceReadings {
  std::string path;  // named in every error
  std::vector<ReferenceReading> readings;
};

// Parses the CSV text of 'path': the header kReferenceTemperaturesHeader, then
// one reading a row (five numbers; blank lines and lines starting with '#'
// are skipped). A malformed row is an error naming the file, the line and
// the column; a file without rows is an error.
absl::StatusOr<ReferenceReadings> ParseReferenceTemperatures(
    const std::string& path, const std::string& text);
// Reads and parses the file.
absl::StatusOr<ReferenceReadings> ReadReferenceTemperatures(
    const std::string& path);

// A probe against the map after the fit.
struct ProbeResidual {
  int line = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double reference = 0.;    // the probe's degC
  double map = 0.;          // the map's degC there, before the correction
  double corrected = 0.;    // after it
  int num_points = 0;       // map points within the radius
  double view_time_s = 0.;  // when the camera saw the spot (mean of the points)
  double residual() const { return corrected - reference; }
};

// The camera error the probes determine, as a model of what the map reads
// (M) for a true temperature T at a spot the camera saw at time t:
//   M = gain * T + offset + drift_per_s * (t - reference_time_s)
// One probe: the offset (gain 1, no drift). Two or more whose temperatures
// span at least kMinGainSpanCelsius: the gain too, by least squares. Three or
// more whose spots the camera saw at kMinDistinctViewTimes distinct times
// (kMinViewTimeSeparationS apart): the drift too. 't' is the view time of the
// spot, not the probe's time: the drift is the camera's, and acts when the
// camera looked; the probe's time only has to fall within the session (the
// wall's temperature changes over hours, the session lasts minutes).
struct TemperatureCorrection {
  double offset = 0.;
  double gain = 1.;
  double drift_per_s = 0.;
  double reference_time_s = 0.;  // the session's start
  bool fitted_gain = false;
  bool fitted_drift = false;
  std::string path;  // the CSV
  // Why the gain or the drift was not fitted (empty when they were, or when
  // there were too few probes to try).
  std::string note;
  std::vector<ProbeResidual> probes;

  // "offset", "offset and gain" or "offset, gain and drift".
  std::string ModelName() const;
  // The temperature (degC) of a map value seen at 'view_time_s'.
  double Correct(double map_celsius, double view_time_s) const;
  double RmsResidual() const;
};

inline constexpr double kMinGainSpanCelsius = 0.5;
inline constexpr int kMinDistinctViewTimes = 3;
inline constexpr double kMinViewTimeSeparationS = 10.;
// Fitted gains outside this range mean wrong probes (or positions).
inline constexpr double kMinPlausibleGain = 0.5;
inline constexpr double kMaxPlausibleGain = 2.;

// The map's value at a probe: the mean temperature of the map points within
// 'max_distance' (m) of it. Errors, naming the CSV line: a probe outside
// [session_start, session_end], a probe farther than 'max_distance' from
// every map point, an empty map, an implausible gain.
absl::StatusOr<TemperatureCorrection> FitReferenceTemperatures(
    const ReferenceReadings& readings,
    const std::vector<ThermalMapPoint>& points, common::Time session_start,
    common::Time session_end, double max_distance);

// Corrects every point's temperature (and divides its std by the gain).
void ApplyTemperatureCorrection(const TemperatureCorrection& correction,
                                std::vector<ThermalMapPoint>* points);

// Lines (no '#'/"comment" prefix, '\n'-separated, no final newline) for
// thermal_map.ply's header: the model, its parameters and every probe's
// residual.
std::string TemperatureCorrectionComment(
    const TemperatureCorrection& correction);

// The run summary's lines (ending in '\n').
std::string TemperatureCorrectionSummary(
    const TemperatureCorrection& correction);

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_REFERENCE_TEMPERATURES_H_
