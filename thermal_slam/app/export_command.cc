#include "thermal_slam/app/export_command.h"

#include <filesystem>
#include <iostream>
#include <optional>

#include "gflags/gflags.h"
#include "thermal_slam/app/run_command.h"
#include "thermal_slam/state/state_file.h"
#include "thermal_slam/state/state_mcap.h"
#include "thermal_slam/state/state_outputs.h"

DECLARE_string(output_dir);
DECLARE_string(format);
DECLARE_string(reference_temperatures);
DEFINE_string(state, "",
              "export, info: the state file (OUT/state.pbstream); "
              "calibrate_camera: a state of `run` on the same --input to "
              "take the trajectory and the walls from instead of running "
              "SLAM.");

namespace thermal_slam {
namespace app {

int RunExportCommand(const std::vector<std::string>& arguments) {
  if (!arguments.empty()) {
    std::cerr << "export: unexpected argument '" << arguments.front() << "'\n";
    return 1;
  }
  if (FLAGS_state.empty() || FLAGS_output_dir.empty()) {
    std::cerr << "export: give --state=FILE and --output_dir=DIR\n";
    return 1;
  }
  // --format is shared with simulate (default ros1 there): unset, the usual
  // outputs; mcap, also DIR/outputs.mcap.
  const bool mcap = !gflags::GetCommandLineFlagInfoOrDie("format").is_default;
  if (mcap && FLAGS_format != "mcap") {
    std::cerr << "export: --format=" << FLAGS_format
              << ": expected mcap (or no --format)\n";
    return 1;
  }
  const absl::StatusOr<state::SavedState> saved =
      state::ReadStateFile(FLAGS_state);
  if (!saved.ok()) {
    std::cerr << "export: " << saved.status().message() << "\n";
    return 1;
  }
  // The probes are checked before anything is written.
  std::optional<thermal::TemperatureCorrection> correction;
  if (!FLAGS_reference_temperatures.empty()) {
    const absl::StatusOr<thermal::ReferenceReadings> readings =
        ReadReferenceTemperaturesFromFlags();
    if (!readings.ok()) {
      std::cerr << "export: " << readings.status().message() << "\n";
      return 1;
    }
    absl::StatusOr<thermal::TemperatureCorrection> fitted =
        state::AnchorThermalMap(*saved, *readings, ProbeFitOptionsFromFlags());
    if (!fitted.ok()) {
      std::cerr << "export: " << fitted.status().message() << "\n";
      return 1;
    }
    correction = std::move(*fitted);
  }
  std::error_code error;
  std::filesystem::create_directories(FLAGS_output_dir, error);
  if (error) {
    std::cerr << "export: cannot create output folder " << FLAGS_output_dir
              << ": " << error.message() << "\n";
    return 1;
  }
  const absl::Status status =
      state::WriteStateOutputs(*saved, FLAGS_output_dir, /*occupancy=*/nullptr,
                               correction.has_value() ? &*correction : nullptr);
  if (!status.ok()) {
    std::cerr << "export: " << FLAGS_state << ": " << status.message() << "\n";
    return 1;
  }
  if (mcap) {
    const std::string path =
        (std::filesystem::path(FLAGS_output_dir) / "outputs.mcap").string();
    const absl::Status written = state::WriteStateMcap(*saved, path);
    if (!written.ok()) {
      std::cerr << "export: " << path << ": " << written.message() << "\n";
      return 1;
    }
  }
  std::cout << "wrote the outputs of " << FLAGS_state << " to "
            << FLAGS_output_dir << (mcap ? " (and outputs.mcap)" : "") << "\n";
  if (correction.has_value()) {
    std::cout << thermal::TemperatureCorrectionSummary(*correction);
  }
  return 0;
}

}  // namespace app
}  // namespace thermal_slam
