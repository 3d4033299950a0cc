#include "thermal_slam/calibration/calibration_output.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "common/math.h"
#include "common/version.h"

namespace thermal_slam {
namespace calibration {
namespace {

// Each parameter in the unit it is printed in.
struct Printed {
  double scale;  // from the parameter's own unit
  const char* unit;
  int digits;
};

Printed PrintedOf(const int parameter) {
  if (parameter < kTranslationX) return {180. / common::kPi, "deg", 3};
  if (parameter < kTimeOffset) return {100., "cm", 2};
  return {1000., "ms", 1};
}

// The correction of one parameter: rotations as roll, pitch, yaw.
double CorrectionOf(const CameraCalibrationResult& result,
                    const int parameter) {
  if (parameter < kTranslationX) {
    return CorrectionRollPitchYaw(result.correction)[parameter];
  }
  return ParameterValue(parameter, result.correction);
}

std::string ParameterLine(const CameraCalibrationResult& result, const int i) {
  const Printed printed = PrintedOf(i);
  const double stddev = result.uncertainty.stddev[i] * printed.scale;
  const double limit =
      result.max_stddev_pixels * result.pixel_units[i] * printed.scale;
  if (!result.uncertainty.constrained[i]) {
    return absl::StrFormat(
        "  %-11s not constrained by the data (std %s %s, more than %.3g %s, "
        "%.3g pixel of image motion): kept as stated\n",
        ParameterName(i),
        std::isfinite(stddev) ? absl::StrFormat("%.3g", stddev)
                              : std::string("infinite"),
        printed.unit, limit, printed.unit, result.max_stddev_pixels);
  }
  return absl::StrFormat("  %-11s %+.*f %s +- %.2g %s\n", ParameterName(i),
                         printed.digits,
                         CorrectionOf(result, i) * printed.scale, printed.unit,
                         stddev, printed.unit);
}

std::vector<std::string> KeptAsStated(const CameraCalibrationResult& result) {
  std::vector<std::string> kept;
  for (int i = 0; i < kNumParameters; ++i) {
    if (!result.uncertainty.constrained[i]) kept.push_back(ParameterName(i));
  }
  return kept;
}

}  // namespace

std::string CalibrationSummary(const CameraCalibrationResult& result) {
  std::string text = absl::StrFormat(
      "calibration data: %d images, %d wall points in %d views, %d edges at "
      "the walls' feet and heads; median viewing distance %.2f m, image "
      "motion %.1f px/s rms, pixel noise %.3f degC\n",
      result.num_views, result.num_points, result.num_point_views,
      result.num_edges, result.median_depth, result.image_motion_rate,
      result.image_noise);
  absl::StrAppendFormat(
      &text,
      "a wall point's views disagree by %.3f degC with the stated values, "
      "%.3f degC calibrated; edges are %.2f px off stated, %.2f px "
      "calibrated (robust sigma)\n",
      result.consistency_sigma_stated, result.consistency_sigma_calibrated,
      result.edge_sigma_stated, result.edge_sigma_calibrated);
  text +=
      "correction of the stated values (+- one standard deviation; "
      "rotation as roll, pitch, yaw about the laser's axes):\n"
      "  (the deviations are those of noise; a bias the whole recording "
      "shares, such as floor relief or the IMU's tilt error, is not in them: "
      "roll, pitch and z are the least sure)\n";
  for (int i = 0; i < kNumParameters; ++i) text += ParameterLine(result, i);
  const common::Rigid3d& t = result.laser_from_camera;
  absl::StrAppendFormat(
      &text,
      "calibrated sensors.thermal_camera.laser_from_camera: translation "
      "(%.4f, %.4f, %.4f) m, rotation (x y z w) (%.6f, %.6f, %.6f, %.6f); "
      "time_offset %.4f s\n",
      t.translation().x(), t.translation().y(), t.translation().z(),
      t.rotation().x(), t.rotation().y(), t.rotation().z(), t.rotation().w(),
      result.time_offset);
  const std::vector<std::string> kept = KeptAsStated(result);
  if (!kept.empty()) {
    absl::StrAppend(&text, "kept as stated (the data do not constrain them): ",
                    absl::StrJoin(kept, ", "), "\n");
  }
  return text;
}

std::string CalibrationLua(const CameraCalibrationResult& result,
                           const CalibrationProvenance& provenance) {
  std::string lua = absl::StrCat(
      "-- Thermal camera calibration by `thermal_slam calibrate_camera` "
      "(ThermalSLAM ",
      common::kThermalSlamVersion, ")\n-- of ", provenance.robot, " from ",
      absl::StrJoin(provenance.inputs, ", "),
      ".\n-- Include it at the end of the robot file, after the robot's own\n"
      "-- sensors.thermal_camera settings and before `return options`.\n"
      "-- Correction of the stated values (+- one standard deviation of\n"
      "-- noise; floor relief and the IMU's tilt error are not in it):\n");
  for (int i = 0; i < kNumParameters; ++i) {
    lua += "--" + ParameterLine(result, i);
  }
  const std::vector<std::string> kept = KeptAsStated(result);
  if (!kept.empty()) {
    absl::StrAppend(&lua,
                    "-- Kept as stated (the data do not constrain them): ",
                    absl::StrJoin(kept, ", "), ".\n");
  }
  const common::Rigid3d& t = result.laser_from_camera;
  absl::StrAppendFormat(
      &lua,
      "\nassert(options and options.sensors and options.sensors.thermal_camera,"
      "\n       \"include this file after the robot file's options table\")\n"
      "options.sensors.thermal_camera.laser_from_camera = {\n"
      "  translation = { x = %.6f, y = %.6f, z = %.6f },\n"
      "  rotation = { x = %.9f, y = %.9f, z = %.9f, w = %.9f },\n"
      "}\n"
      "options.sensors.thermal_camera.time_offset = %.6f\n",
      t.translation().x(), t.translation().y(), t.translation().z(),
      t.rotation().x(), t.rotation().y(), t.rotation().z(), t.rotation().w(),
      result.time_offset);
  return lua;
}

}  // namespace calibration
}  // namespace thermal_slam
