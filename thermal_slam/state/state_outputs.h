#ifndef THERMAL_SLAM_THERMAL_SLAM_STATE_STATE_OUTPUTS_H_
#define THERMAL_SLAM_THERMAL_SLAM_STATE_STATE_OUTPUTS_H_

// The outputs of `thermal_slam run`, made from a saved state only: `run`
// writes them from the state it saves and `export` from a state it reads, so
// the two give the same bytes.

#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/time.h"
#include "io/tum_trajectory.h"
#include "thermal_slam/map_rendering.h"
#include "thermal_slam/state/state_file.h"
#include "thermal_slam/thermal/reference_temperatures.h"

namespace thermal_slam {
namespace state {

// The map-frame pose of every matched scan of 'trajectory_id', in time order:
// a node's optimised pose, or for a scan the motion filter dropped, the pose
// of the node nearest in time moved by the local motion between them. Map
// frame as the state's node poses (mapping/map_frame.h): the floor at z = 0,
// the laser at z = the trajectory's sensors.laser_height_above_floor.
absl::StatusOr<std::vector<io::TimedPose>> ScanPosesInMap(
    const SavedState& state, int trajectory_id);

// ScanPosesInMap of the newest trajectory (trajectory.tum's poses); an error
// when the state has no trajectory or that trajectory no pose.
absl::StatusOr<std::vector<io::TimedPose>> NewestScanPosesInMap(
    const SavedState& state);

// The occupancy map of map.png: every node's returns placed with its global
// pose, as local SLAM inserted them into its submaps.
absl::StatusOr<OccupancyImage> RenderNodesOccupancy(
    const std::vector<proto::NodeState>& nodes,
    const proto::ThermalSlamOptions& options);

// The time span probes must fall in: the first and last stamps of the newest
// trajectory's scans (trajectory.tum's); an error naming the readings' CSV
// when there are none.
absl::StatusOr<std::pair<common::Time, common::Time>> ProbeTimeSpan(
    const SavedState& state, const thermal::ReferenceReadings& readings);

// Fits the contact readings to the state's thermal map
// (thermal::FitReferenceTemperatures): the session's time span is that of the
// newest trajectory's scans (trajectory.tum's stamps). Errors name the CSV
// and its line; a state without the thermal plugin or without a thermal map
// is an error too.
absl::StatusOr<thermal::TemperatureCorrection> AnchorThermalMap(
    const SavedState& state, const thermal::ReferenceReadings& readings,
    const thermal::ProbeFitOptions& fit_options);

// Writes into 'output_dir' (which must exist), everything in the one map
// frame (the floor at z = 0; no offset between the files):
//   trajectory.tum            the scan poses of the newest trajectory
//   trajectory_<ID>.tum       every trajectory's, when there are several
//   map.png, map.pgm, map.yaml  every node's scan placed with its global pose
//                             (ROS map_server format; map.yaml's comment
//                             names the frame and the laser plane's height),
//                             the newest trajectory drawn on map.png
//   thermal_map.ply/.pcd, thermal_top_view.png (over map.png's map),
//   thermal_walls/wall_NN.png
//                             from the state's thermal map, when the options
//                             have the thermal plugin enabled; with
//                             thermal.output.ground_truth_trajectory also
//                             thermal_map_ground_truth_poses.ply
// 'occupancy', if given, is RenderNodesOccupancy(state.nodes, state.options)
// made earlier (the run's thermal map uses it); otherwise it is rendered here.
// With 'correction' (AnchorThermalMap), the thermal outputs show the corrected
// temperatures and thermal_map.ply's header records the correction and every
// probe's residual (the state keeps the map as measured).
absl::Status WriteStateOutputs(
    const SavedState& state, const std::string& output_dir,
    const OccupancyImage* occupancy = nullptr,
    const thermal::TemperatureCorrection* correction = nullptr);

}  // namespace state
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_STATE_STATE_OUTPUTS_H_
