#include "thermal_slam/calibration/calibrate_recording.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/transform_proto.h"
#include "thermal_slam/calibration/recorded_images.h"
#include "thermal_slam/calibration/state_inputs.h"
#include "thermal_slam/offline_run.h"
#include "thermal_slam/state/state_file.h"

namespace thermal_slam {
namespace calibration {
namespace {

// The wall points are this many extrusion spacings apart (along the walls
// and up them): a Lepton-class pixel spans 2 cm at 3 m, so a 10 cm grid
// still gives every view hundreds of points and keeps the occlusion test of
// each view at tens of thousands.
constexpr double kWallSpacingInExtrusionSpacings = 2.;

double SecondsSince(const std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
      .count();
}

// A new empty folder under the system's temporary folder.
absl::StatusOr<std::string> MakeTemporaryFolder() {
  std::string pattern =
      (std::filesystem::temp_directory_path() / "thermal_slam_calib.XXXXXX")
          .string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    return absl::UnavailableError(
        absl::StrCat("cannot create a temporary folder ", pattern));
  }
  return pattern;
}

// SLAM on the inputs (the thermal plugin off), then its state.
absl::StatusOr<state::SavedState> RunSlam(
    const proto::ThermalSlamOptions& options,
    const RecordingCalibrationOptions& calibration_options) {
  if (!calibration_options.state.empty()) {
    return state::ReadStateFile(calibration_options.state);
  }
  std::string folder = calibration_options.slam_output_dir;
  const bool temporary = folder.empty();
  if (temporary) {
    absl::StatusOr<std::string> made = MakeTemporaryFolder();
    if (!made.ok()) return made.status();
    folder = *made;
  }
  proto::ThermalSlamOptions slam_options = options;
  slam_options.mutable_thermal()->set_enabled(false);
  OfflineRunOptions run_options;
  run_options.inputs = calibration_options.inputs;
  run_options.output_dir = folder;
  run_options.show_progress = calibration_options.show_progress;
  absl::StatusOr<OfflineRunResult> run = RunOffline(slam_options, run_options);
  absl::StatusOr<state::SavedState> state =
      run.ok() ? state::ReadStateFile(folder + "/state.pbstream")
               : absl::StatusOr<state::SavedState>(run.status());
  if (temporary) {
    std::error_code ignored;
    std::filesystem::remove_all(folder, ignored);
  }
  if (run.ok() && !run->input_status.ok()) return run->input_status;
  return state;
}

}  // namespace

absl::StatusOr<RecordingCalibration> CalibrateRecording(
    const proto::ThermalSlamOptions& options,
    const RecordingCalibrationOptions& calibration_options) {
  RecordingCalibration calibration;
  auto start = std::chrono::steady_clock::now();
  absl::StatusOr<RecordedImages> recorded = ReadThermalImages(
      options, calibration_options.inputs, calibration_options.max_images);
  if (!recorded.ok()) return recorded.status();
  absl::StatusOr<thermal::CameraProjector> camera =
      thermal::CameraProjector::Create(recorded->calibration);
  if (!camera.ok()) return camera.status();
  calibration.num_images_read = recorded->num_read;
  calibration.read_seconds = SecondsSince(start);

  start = std::chrono::steady_clock::now();
  absl::StatusOr<state::SavedState> state =
      RunSlam(options, calibration_options);
  if (!state.ok()) return state.status();
  CalibrationData data;
  data.camera = *camera;
  const proto::ThermalCameraOptions& stated =
      options.sensors().thermal_camera();
  data.stated_laser_from_camera = common::ToRigid3(stated.laser_from_camera());
  data.stated_time_offset = stated.time_offset();
  absl::StatusOr<FixedTrajectory> trajectory = TrajectoryFromState(*state);
  if (!trajectory.ok()) return trajectory.status();
  data.trajectory = std::move(*trajectory);
  absl::StatusOr<WallModel> walls = WallModelFromState(
      *state, kWallSpacingInExtrusionSpacings *
                  options.thermal().extrusion().vertical_spacing());
  if (!walls.ok()) return walls.status();
  data.walls = std::move(*walls);
  data.images = std::move(recorded->images);
  data.projection = options.thermal().projection();
  calibration.slam_seconds = SecondsSince(start);

  start = std::chrono::steady_clock::now();
  absl::StatusOr<CameraCalibrationResult> result =
      CalibrateCamera(data, calibration_options.calibrator);
  if (!result.ok()) return result.status();
  calibration.result = std::move(*result);
  calibration.calibration_seconds = SecondsSince(start);
  return calibration;
}

}  // namespace calibration
}  // namespace thermal_slam
