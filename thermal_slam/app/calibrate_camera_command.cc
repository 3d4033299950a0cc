#include "thermal_slam/app/calibrate_camera_command.h"

#include <cmath>
#include <iostream>

#include "absl/strings/str_format.h"
#include "common/math.h"
#include "gflags/gflags.h"
#include "io/atomic_file.h"
#include "thermal_slam/app/configuration_flags.h"
#include "thermal_slam/app/repeated_flags.h"
#include "thermal_slam/calibration/calibrate_recording.h"
#include "thermal_slam/calibration/calibration_output.h"

DECLARE_bool(progress);
DECLARE_string(state);
DEFINE_string(output, "",
              "calibrate_camera: the Lua file to write (a robot file "
              "includes it at its end).");
DEFINE_double(max_rotation_error_degrees, 5.,
              "calibrate_camera: how far (degrees, about each laser axis) "
              "the stated camera rotation may be off: the search window.");
DEFINE_double(max_translation_error, 0.2,
              "calibrate_camera: how far (m, each laser axis) the stated "
              "camera translation may be off.");
DEFINE_double(max_time_offset_error, 0.2,
              "calibrate_camera: how far (s) the stated "
              "sensors.thermal_camera.time_offset may be off.");
DEFINE_int32(calibration_images, 1000,
             "calibrate_camera: thermal images used, spread evenly over the "
             "recording.");
DEFINE_int32(calibration_threads, 2,
             "calibrate_camera: threads of the visibility tests and the "
             "solver.");
DEFINE_string(slam_output_dir, "",
              "calibrate_camera: keep the outputs of its SLAM run (the "
              "thermal plugin off) here (default: a temporary folder).");

namespace thermal_slam {
namespace app {
namespace {

// The flags' values, checked.
absl::StatusOr<calibration::RecordingCalibrationOptions> OptionsFromFlags() {
  const auto positive_finite = [](double value) {
    return value > 0. && std::isfinite(value);
  };
  if (!positive_finite(FLAGS_max_rotation_error_degrees) ||
      !positive_finite(FLAGS_max_translation_error) ||
      !positive_finite(FLAGS_max_time_offset_error)) {
    return absl::InvalidArgumentError(
        "--max_rotation_error_degrees, --max_translation_error and "
        "--max_time_offset_error must be finite and > 0");
  }
  if (FLAGS_calibration_images < 2 || FLAGS_calibration_threads < 1) {
    return absl::InvalidArgumentError(
        "--calibration_images must be >= 2 and --calibration_threads >= 1");
  }
  calibration::RecordingCalibrationOptions options;
  options.inputs = InputFlagValues();
  options.state = FLAGS_state;
  options.slam_output_dir = FLAGS_slam_output_dir;
  options.show_progress = FLAGS_progress;
  options.max_images = FLAGS_calibration_images;
  options.calibrator.max_rotation_error =
      common::DegToRad(FLAGS_max_rotation_error_degrees);
  options.calibrator.max_translation_error = FLAGS_max_translation_error;
  options.calibrator.max_time_offset_error = FLAGS_max_time_offset_error;
  options.calibrator.num_threads = FLAGS_calibration_threads;
  return options;
}

}  // namespace

int RunCalibrateCameraCommand(const std::vector<std::string>& arguments) {
  if (!arguments.empty()) {
    std::cerr << "calibrate_camera: unexpected argument '" << arguments.front()
              << "' (the recording is given with --input=FILE)\n";
    return 1;
  }
  if (InputFlagValues().empty() || FLAGS_output.empty()) {
    std::cerr << "calibrate_camera: give --input=BAG and --output=FILE.lua\n";
    return 1;
  }
  const absl::StatusOr<proto::ThermalSlamOptions> options =
      LoadOptionsFromFlags();
  if (!options.ok()) {
    std::cerr << options.status().message() << "\n";
    return 1;
  }
  const absl::StatusOr<calibration::RecordingCalibrationOptions>
      calibration_options = OptionsFromFlags();
  if (!calibration_options.ok()) {
    std::cerr << "calibrate_camera: " << calibration_options.status().message()
              << "\n";
    return 1;
  }
  const absl::StatusOr<calibration::RecordingCalibration> calibration =
      calibration::CalibrateRecording(*options, *calibration_options);
  if (!calibration.ok()) {
    std::cerr << "calibrate_camera: " << FLAGS_configuration_basename << ": "
              << calibration.status().message() << "\n";
    return 1;
  }
  std::cout << calibration::CalibrationSummary(calibration->result);
  std::cout << absl::StrFormat(
      "%d of %d images used; reading %.1f s, SLAM %.1f s, calibration %.1f "
      "s\n",
      calibration->result.num_views, calibration->num_images_read,
      calibration->read_seconds, calibration->slam_seconds,
      calibration->calibration_seconds);
  const absl::Status written = io::WriteFileAtomically(
      FLAGS_output, calibration::CalibrationLua(
                        calibration->result,
                        {FLAGS_configuration_basename, InputFlagValues()}));
  if (!written.ok()) {
    std::cerr << "calibrate_camera: " << written.message() << "\n";
    return 1;
  }
  std::cout << "wrote " << FLAGS_output << "\n";
  return 0;
}

}  // namespace app
}  // namespace thermal_slam
