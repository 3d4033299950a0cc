#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_STATE_INPUTS_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_STATE_INPUTS_H_

#include "absl/status/statusor.h"
#include "thermal_slam/calibration/calibration_data.h"
#include "thermal_slam/state/state_file.h"

namespace thermal_slam {
namespace calibration {

// The walls the calibration holds fixed, from the state's nodes placed at
// their global poses: the wall columns of every node's returns
// (thermal::ComputeWallColumns with thermal.extrusion and projection) merged
// on a grid of 'spacing' metres per normal direction, kept where at least
// thermal.map.min_views nodes saw a wall (and, with
// thermal.map.drop_points_in_free_space, not where the map is free), each
// extruded every 'spacing' from the floor to the ceiling (ExtrusionHeights).
absl::StatusOr<WallModel> WallModelFromState(const state::SavedState& state,
                                             double spacing);

// The newest trajectory's scan poses (trajectory.tum's) and its nodes'
// gravity alignments.
absl::StatusOr<FixedTrajectory> TrajectoryFromState(
    const state::SavedState& state);

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_STATE_INPUTS_H_
