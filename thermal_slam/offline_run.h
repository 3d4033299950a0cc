#ifndef THERMAL_SLAM_THERMAL_SLAM_OFFLINE_RUN_H_
#define THERMAL_SLAM_THERMAL_SLAM_OFFLINE_RUN_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "common/rigid_transform.h"
#include "common/time.h"
#include "io/tum_trajectory.h"
#include "mapping/local_trajectory_builder_2d.h"
#include "mapping/pose_graph_2d.h"
#include "proto/thermal_slam_options.pb.h"
#include "sensor/source_report.h"
#include "thermal_slam/thermal/thermal_plugin.h"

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
};

struct OfflineRunResult {
  int num_scans = 0;            // laser scans local SLAM matched
  int num_nodes = 0;            // scans that became nodes
  int num_constraints = 0;      // in the pose graph
  int num_loop_closures = 0;    // inter-submap constraints
  double data_duration_s = 0.;  // stamp of the last message minus the first
  double wall_time_s = 0.;      // processing time, reading included
  sensor::SourceReport report;
  // Local SLAM's counters of the new trajectory.
  mapping::LocalTrajectoryBuilder2D::Statistics local_slam;
  // The pose graph's counters and timings (all trajectories).
  mapping::PoseGraph2D::Statistics global_slam;
  // A pose for every matched scan of the new trajectory in time order, in the
  // map frame.
  std::vector<io::TimedPose> trajectory;
  int trajectory_id = 0;  // of the new trajectory
  // Saving the state (state.pbstream), and its size.
  double state_save_seconds = 0.;
  uint64_t state_file_bytes = 0;
  // The thermal plugin's counters (with thermal.enabled).
  std::optional<thermal::ThermalPlugin::Statistics> thermal;
  // Reading and loading --load_state.
  double state_load_seconds = 0.;
  // OK, or the error that ended reading (outputs were still written from
  // everything read; a damaged part of the input is skipped and reported in
  // report.damaged_parts, and the input then ends with an error).
  absl::Status input_status;
};

// Reads the inputs with the source configured in 'options', runs local and
// global SLAM, the final optimisation, saves OUT/state.pbstream and writes the
// outputs from that state (state::WriteStateOutputs, as `export` does). Errors
// that prevent writing outputs (no such source, cannot write the output folder)
// are returned; a damaged input is reported in the result's input_status.
absl::StatusOr<OfflineRunResult> RunOffline(
    const proto::ThermalSlamOptions& options,
    const OfflineRunOptions& run_options);

}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_OFFLINE_RUN_H_
