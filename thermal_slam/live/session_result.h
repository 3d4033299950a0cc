#ifndef THERMAL_SLAM_THERMAL_SLAM_LIVE_SESSION_RESULT_H_
#define THERMAL_SLAM_THERMAL_SLAM_LIVE_SESSION_RESULT_H_

#include <cstdint>
#include <optional>
#include <vector>

#include "absl/status/status.h"
#include "io/tum_trajectory.h"
#include "mapping/local_trajectory_builder_2d.h"
#include "mapping/pose_graph_2d.h"
#include "sensor/source_report.h"
#include "thermal_slam/thermal/reference_temperatures.h"
#include "thermal_slam/thermal/thermal_plugin.h"

namespace thermal_slam {

// What a finished session (LiveSlam::Finish, RunOffline) did and wrote.
struct SessionResult {
  int num_scans = 0;            // laser scans local SLAM matched
  int num_nodes = 0;            // scans that became nodes
  int num_constraints = 0;      // in the pose graph
  int num_loop_closures = 0;    // inter-submap constraints
  double data_duration_s = 0.;  // stamp of the last message minus the first
  // Processing time (seconds) from the start of the trajectory to the end of
  // the final optimisation, reading included.
  double wall_time_s = 0.;
  // Messages accepted (LiveSlam::Push returned OK) and rejected.
  int64_t num_messages = 0;
  int64_t num_rejected_messages = 0;
  // Per-topic counts of what the source read and rejected (RunOffline only).
  sensor::SourceReport report;
  // Local SLAM's counters of the new trajectory.
  mapping::LocalTrajectoryBuilder2D::Statistics local_slam;
  // The pose graph's counters and timings (all trajectories).
  mapping::PoseGraph2D::Statistics global_slam;
  // A pose for every matched scan of the new trajectory in time order, in the
  // map frame, after the final optimisation (what trajectory.tum holds).
  std::vector<io::TimedPose> trajectory;
  int trajectory_id = 0;  // of the new trajectory
  // Saving the state (state.pbstream), and its size.
  double state_save_seconds = 0.;
  uint64_t state_file_bytes = 0;
  // The thermal plugin's counters (with thermal.enabled).
  std::optional<thermal::ThermalPlugin::Statistics> thermal;
  // The probe anchoring applied to the thermal outputs (with
  // LiveSlamOptions::reference_temperatures).
  std::optional<thermal::TemperatureCorrection> temperature_correction;
  // Reading and loading the state to continue from.
  double state_load_seconds = 0.;
  // RunOffline: OK, or the error that ended reading (outputs were still
  // written from everything read; a damaged part of the input is skipped and
  // reported in report.damaged_parts, and the input then ends with an error).
  absl::Status input_status;
};

}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_LIVE_SESSION_RESULT_H_
