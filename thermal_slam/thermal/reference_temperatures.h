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

// How probes are matched to the map and weighed (`run`, `export` and `monitor
// add` --reference_max_distance, --reference_stddev).
struct ProbeFitOptions {
  // A probe's map value is the mean of the map points within this (m).
  double max_distance = 0.10;
  // A probe's reading against the map's value at its spot (degC, one
  // standard deviation): a typical embedded logger's +-0.5 degC.
  double reading_stddev = 0.5;
};

// The camera error the probes determine, as a model of what the map reads
// (M) for a true temperature T at a spot the camera saw at time t:
//   M = gain * T + offset + drift_per_s * (t - reference_time_s)
// fitted as a maximum a posteriori estimate: each probe is one reading of M
// with the error ProbeFitOptions::reading_stddev, gain and drift have priors
// around 1 and 0 (kGainPriorStddev, kDriftPriorStddevCelsiusPer10Min), and the
// offset is free (one probe fixes it). Any number of probes gives one answer:
// what they cannot tell apart (a gain from probes of one temperature, or a
// drift from spots the camera saw at one time, or the two when warm walls
// were seen at particular times) stays at its prior instead of trading
// against the others. 't' is the view time of the spot, not the probe's time:
// the drift is the camera's, and acts when the camera looked; the probe's time
// only has to fall within the session (the wall's temperature changes over
// hours, the session lasts minutes).
struct TemperatureCorrection {
  double offset = 0.;
  double gain = 1.;
  double drift_per_s = 0.;
  double reference_time_s = 0.;  // the session's start
  // Posterior standard deviations (degC, 1, degC/s); the offset's at the
  // probes' mean temperature and view time, where the probes fix it.
  double offset_stddev = 0.;
  double gain_stddev = 0.;
  double drift_stddev_per_s = 0.;
  // Whether the probes determine the gain (the drift): its posterior standard
  // deviation is at most kDeterminedFraction of its prior's.
  bool fitted_gain = false;
  bool fitted_drift = false;
  std::string path;  // the CSV
  // Which of gain and drift the probes left at their priors, and why (empty
  // when they determine both, or when there is one probe).
  std::string note;
  std::vector<ProbeResidual> probes;

  // "offset", "offset and gain", "offset and drift" or "offset, gain and
  // drift": what the probes determine.
  std::string ModelName() const;
  // The temperature (degC) of a map value seen at 'view_time_s'.
  double Correct(double map_celsius, double view_time_s) const;
  double RmsResidual() const;
};

// Priors of a Lepton-class radiometric camera (FLIR Lepton 3.5 datasheet:
// +-5 degC or 5 % absolute in high gain), its drift between flat-field
// corrections within 1 degC per 10 min.
inline constexpr double kGainPriorStddev = 0.05;
inline constexpr double kDriftPriorStddevCelsiusPer10Min = 1.;
// A parameter whose posterior deviation is at most this fraction of its
// prior's is reported as determined by the probes.
inline constexpr double kDeterminedFraction = 0.5;
// Probe residuals of more RMS than this many reading_stddev are noted in
// TemperatureCorrection::note (with three or more probes).
inline constexpr double kMaxResidualInStddevs = 2.;
// Fitted gains outside this range mean wrong probes (or positions).
inline constexpr double kMinPlausibleGain = 0.5;
inline constexpr double kMaxPlausibleGain = 2.;

// The map's value at a probe: the mean temperature of the map points within
// options.max_distance (m) of it. Errors, naming the CSV line: a probe
// outside [session_start, session_end], a probe farther than max_distance from
// every map point, an empty map, an implausible gain.
absl::StatusOr<TemperatureCorrection> FitReferenceTemperatures(
    const ReferenceReadings& readings,
    const std::vector<ThermalMapPoint>& points, common::Time session_start,
    common::Time session_end, const ProbeFitOptions& options);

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
