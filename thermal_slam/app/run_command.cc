#include "thermal_slam/app/run_command.h"

#include <cmath>
#include <iostream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "gflags/gflags.h"
#include "thermal_slam/app/configuration_flags.h"
#include "thermal_slam/app/repeated_flags.h"
#include "thermal_slam/app/run_summary.h"
#include "thermal_slam/offline_run.h"

DECLARE_string(output_dir);
DECLARE_double(hours_since_pour);
DEFINE_bool(progress, true,
            "run: print progress (percent, real-time factor, ETA).");
DEFINE_string(load_state, "",
              "run: continue from this state file (its trajectories frozen, "
              "the inputs become a new trajectory).");
DEFINE_bool(localize_only, false,
            "run --load_state: only localise in the loaded map; the new "
            "trajectory's submaps are not kept in the new state.");
DEFINE_bool(allow_missing_thermal, false,
            "run: exit 0 even when thermal.enabled is true but the thermal "
            "camera gave no usable image (no thermal map); the warning that "
            "ends the summary is printed either way. Without it such a run "
            "exits 1 (its outputs are written).");
DEFINE_string(
    reference_temperatures, "",
    "run, export, monitor add: contact readings (CSV with the header "
    "time,x,y,z,temperature_c: time in s since the Unix epoch, position in m "
    "in the session's map frame, for monitor add in the site's frame, degC) "
    "that anchor the thermal map: a fit of the camera's offset, gain and "
    "drift against its priors (the gain and drift only where the probes "
    "determine them, see --reference_stddev); the corrected map "
    "goes into thermal_map.ply/.pcd and the pictures (the state keeps the map "
    "as measured), or into the site's samples. Any bad reading is an error "
    "naming its line, with nothing written.");
DEFINE_double(reference_max_distance, 0.10,
              "run, export, monitor add: a probe's map value is the mean of "
              "the thermal map points within this distance (m); a probe "
              "farther than this from every point is an error.");
DEFINE_double(reference_stddev, 0.5,
              "run, export, monitor add: a probe's reading against the map's "
              "value at its spot, one standard deviation (degC): the probes' "
              "accuracy. The smaller it is, the less the probes need to "
              "determine the camera's gain and drift.");
DEFINE_string(site_name, "",
              "run: site name for the state's session metadata (default: the "
              "loaded state's, else the first input's file name).");

namespace thermal_slam {
namespace app {

absl::StatusOr<thermal::ReferenceReadings>
ReadReferenceTemperaturesFromFlags() {
  if (!(FLAGS_reference_max_distance > 0.) ||
      !std::isfinite(FLAGS_reference_max_distance)) {
    return absl::InvalidArgumentError(
        absl::StrCat("--reference_max_distance must be > 0 m (got ",
                     FLAGS_reference_max_distance, ")"));
  }
  if (!(FLAGS_reference_stddev > 0.) ||
      !std::isfinite(FLAGS_reference_stddev)) {
    return absl::InvalidArgumentError(
        absl::StrCat("--reference_stddev must be > 0 degC (got ",
                     FLAGS_reference_stddev, ")"));
  }
  return thermal::ReadReferenceTemperatures(FLAGS_reference_temperatures);
}

thermal::ProbeFitOptions ProbeFitOptionsFromFlags() {
  thermal::ProbeFitOptions options;
  options.max_distance = FLAGS_reference_max_distance;
  options.reading_stddev = FLAGS_reference_stddev;
  return options;
}

int RunRunCommand(const std::vector<std::string>& arguments) {
  if (!arguments.empty()) {
    std::cerr << "run: unexpected argument '" << arguments.front()
              << "' (inputs are given with --input=FILE)\n";
    return 1;
  }
  if (InputFlagValues().empty()) {
    std::cerr << "run: give at least one --input=FILE\n";
    return 1;
  }
  if (FLAGS_output_dir.empty()) {
    std::cerr << "run: --output_dir is required\n";
    return 1;
  }
  const absl::StatusOr<proto::ThermalSlamOptions> options =
      LoadOptionsFromFlags();
  if (!options.ok()) {
    std::cerr << options.status().message() << "\n";
    return 1;
  }
  OfflineRunOptions run_options;
  run_options.inputs = InputFlagValues();
  run_options.output_dir = FLAGS_output_dir;
  run_options.show_progress = FLAGS_progress;
  run_options.load_state = FLAGS_load_state;
  run_options.localize_only = FLAGS_localize_only;
  run_options.site_name = FLAGS_site_name;
  if (!gflags::GetCommandLineFlagInfoOrDie("hours_since_pour").is_default) {
    if (!std::isfinite(FLAGS_hours_since_pour)) {
      std::cerr << "run: --hours_since_pour must be a finite number\n";
      return 1;
    }
    run_options.hours_since_pour = FLAGS_hours_since_pour;
  }
  if (!FLAGS_reference_temperatures.empty()) {
    // Read before the run: a malformed file fails at once.
    absl::StatusOr<thermal::ReferenceReadings> readings =
        ReadReferenceTemperaturesFromFlags();
    if (!readings.ok()) {
      std::cerr << "run: " << readings.status().message() << "\n";
      return 1;
    }
    run_options.reference_temperatures = std::move(*readings);
    run_options.reference_fit = ProbeFitOptionsFromFlags();
  }
  const absl::StatusOr<OfflineRunResult> result =
      RunOffline(*options, run_options);
  if (!result.ok()) {
    std::cerr << "run: " << result.status().message() << "\n";
    return 1;
  }
  std::cout << sensor::ToString(result->report);
  std::cout << LocalSlamSummary(result->local_slam);
  if (result->thermal.has_value()) {
    std::cout << ThermalOdometrySummary(*result->thermal);
  }
  std::cout << GlobalSlamSummary(result->global_slam);
  std::cout << absl::StrFormat(
      "%d scans, %d nodes, %d constraints (%d loop closures); %.1f s of data "
      "in "
      "%.1f s wall time (real-time factor %.1fx)\n",
      result->num_scans, result->num_nodes, result->num_constraints,
      result->num_loop_closures, result->data_duration_s, result->wall_time_s,
      result->wall_time_s > 0. ? result->data_duration_s / result->wall_time_s
                               : 0.);
  if (result->num_rejected_messages > 0) {
    std::cout << absl::StrFormat(
        "%d messages rejected (invalid, or older than what was already "
        "processed: the first ones are logged)\n",
        result->num_rejected_messages);
  }
  if (!FLAGS_load_state.empty()) {
    std::cout << absl::StrFormat(
        "loaded %s in %.3f s; the new trajectory is %d%s\n", FLAGS_load_state,
        result->state_load_seconds, result->trajectory_id,
        FLAGS_localize_only ? " (localisation only)" : "");
  }
  std::cout << absl::StrFormat(
      "state: %s/state.pbstream, %d bytes, saved in "
      "%.3f s\n",
      FLAGS_output_dir, result->state_file_bytes, result->state_save_seconds);
  std::cout << "wrote " << FLAGS_output_dir
            << "/{state.pbstream,trajectory.tum,map.png,map.pgm,map.yaml}\n";
  if (result->temperature_correction.has_value()) {
    std::cout << thermal::TemperatureCorrectionSummary(
        *result->temperature_correction);
  }
  std::cout << DamagedInputSummary(result->report);
  // Last, where it is seen: a thermal run without a thermal map.
  const std::string thermal_warning =
      result->thermal.has_value()
          ? MissingThermalCameraWarning(*options, result->report,
                                        *result->thermal)
          : "";
  std::cout << thermal_warning;
  if (!result->input_status.ok()) {
    std::cerr << "run: input ended with an error (the outputs hold everything "
                 "read): "
              << result->input_status.message() << "\n";
    return 1;
  }
  if (!thermal_warning.empty() && !FLAGS_allow_missing_thermal) return 1;
  return 0;
}

}  // namespace app
}  // namespace thermal_slam
