#include "thermal_slam/app/run_command.h"

#include <iostream>

#include "absl/strings/str_format.h"
#include "gflags/gflags.h"
#include "thermal_slam/app/configuration_flags.h"
#include "thermal_slam/app/repeated_flags.h"
#include "thermal_slam/offline_run.h"

DECLARE_string(output_dir);
DEFINE_bool(progress, true,
            "run: print progress (percent, real-time factor, ETA).");

namespace thermal_slam {
namespace app {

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
  const absl::StatusOr<OfflineRunResult> result =
      RunOffline(*options, run_options);
  if (!result.ok()) {
    std::cerr << "run: " << result.status().message() << "\n";
    return 1;
  }
  std::cout << sensor::ToString(result->report);
  std::cout << absl::StrFormat(
      "%d scans, %d nodes, %d constraints (%d loop closures); %.1f s of data "
      "in "
      "%.1f s wall time (real-time factor %.1fx)\n",
      result->num_scans, result->num_nodes, result->num_constraints,
      result->num_loop_closures, result->data_duration_s, result->wall_time_s,
      result->wall_time_s > 0. ? result->data_duration_s / result->wall_time_s
                               : 0.);
  std::cout << "wrote " << FLAGS_output_dir
            << "/{trajectory.tum,map.png,map.pgm,map.yaml}\n";
  if (!result->input_status.ok()) {
    std::cerr
        << "run: input ended with an error (outputs hold what was read before "
           "it): "
        << result->input_status.message() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace app
}  // namespace thermal_slam
