#ifndef THERMAL_SLAM_THERMAL_SLAM_OFFLINE_RUN_H_
#define THERMAL_SLAM_THERMAL_SLAM_OFFLINE_RUN_H_

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "proto/thermal_slam_options.pb.h"
#include "thermal_slam/live/session_result.h"
#include "thermal_slam/thermal/reference_temperatures.h"

namespace thermal_slam {

struct OfflineRunOptions {
  std::vector<std::string> inputs;
  // Where state.pbstream, trajectory.tum, map.png, map.pgm and map.yaml (and
  // the thermal outputs) are written.
  std::string output_dir;
  // Print progress (percent of the input, real-time factor, ETA) to stderr.
  bool show_progress = false;
  // Continue from this state file: its trajectories are loaded frozen, the
  // inputs become a new trajectory, and the new state holds both.
  std::string load_state;
  // The state's thermal map is fused from this session's thermal clouds only
  // (the loaded clouds are kept in the state as they were).
  // With load_state: the new trajectory only localises in the loaded map; its
  // submaps are not kept in the new state (its nodes, poses and thermal
  // clouds are).
  bool localize_only = false;
  // Session metadata. An empty site name is taken from the loaded state, else
  // from the first input's file name without its extension.
  std::string site_name;
  std::optional<double> hours_since_pour;
  // LiveSlamOptions::reference_temperatures and reference_fit.
  std::optional<thermal::ReferenceReadings> reference_temperatures;
  thermal::ProbeFitOptions reference_fit;
};

// What the run did and wrote (the report and input_status are the source's).
using OfflineRunResult = SessionResult;

// Reads the inputs with the source configured in 'options', pushes every
// message to a LiveSlam (thermal_slam/live/live_slam.h: the collator, local and
// global SLAM, the thermal plugin; messages it rejects are counted in
// num_rejected_messages and the first ones logged), runs the final
// optimisation, saves OUT/state.pbstream and writes the
// outputs from that state (state::WriteStateOutputs, as `export` does). Errors
// that prevent writing outputs (no such source, cannot write the output folder)
// are returned; a damaged input is reported in the result's input_status.
absl::StatusOr<OfflineRunResult> RunOffline(
    const proto::ThermalSlamOptions& options,
    const OfflineRunOptions& run_options);

}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_OFFLINE_RUN_H_
