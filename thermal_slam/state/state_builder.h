#ifndef THERMAL_SLAM_THERMAL_SLAM_STATE_STATE_BUILDER_H_
#define THERMAL_SLAM_THERMAL_SLAM_STATE_STATE_BUILDER_H_

// Between a running session (map builder, thermal clouds) and a SavedState.

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/rigid_transform.h"
#include "mapping/id.h"
#include "mapping/map_builder.h"
#include "proto/state.pb.h"
#include "thermal_slam/map_rendering.h"
#include "thermal_slam/state/state_file.h"
#include "thermal_slam/thermal/thermal_cloud.h"
#include "thermal_slam/thermal/thermal_map.h"

namespace thermal_slam {
namespace state {

// The pose graph part of a saved state.
mapping::PoseGraphState PoseGraphPart(const SavedState& state);

// Loads the state's pose graph into 'map_builder' (see MapBuilder::LoadState).
absl::Status LoadIntoMapBuilder(const SavedState& state, bool freeze,
                                mapping::MapBuilder* map_builder);

// The state's thermal clouds, keyed by node.
absl::StatusOr<
    std::map<mapping::NodeId, std::shared_ptr<const thermal::ThermalCloud>>>
ThermalCloudsOf(const SavedState& state);

// The global pose of every node whose pose decodes (the thermal map's
// placement; map frame, as the state stores them).
std::map<mapping::NodeId, common::Rigid3d> NodeGlobalPoses(
    const std::vector<proto::NodeState>& nodes);

// The occupancy map of 'nodes' (map.png's) if the thermal map drops points in
// free space (thermal.map.drop_points_in_free_space), nothing otherwise.
absl::StatusOr<std::optional<OccupancyImage>> FreeSpaceForThermalMap(
    const std::vector<proto::NodeState>& nodes,
    const proto::ThermalSlamOptions& options);

// Fuses 'clouds' placed at the nodes' global poses in 'pose_graph' (map frame,
// as MapBuilder::SaveState gives them: heights above the floor, each
// trajectory's laser at its own sensors.laser_height_above_floor) into the
// thermal map `run` writes (voxel fusion, the free-space test and the non-wall
// filter of options.thermal).
absl::StatusOr<std::vector<thermal::ThermalMapPoint>> FuseThermalMap(
    const std::map<mapping::NodeId,
                   std::shared_ptr<const thermal::ThermalCloud>>& clouds,
    const mapping::PoseGraphState& pose_graph,
    const proto::ThermalSlamOptions& options);

// Everything the session holds after its final optimisation. 'loaded_clouds'
// (records as read, kept verbatim) and 'new_clouds' together hold at most one
// cloud per node; clouds of nodes that the pose graph does not hold are left
// out.
SavedState CollectState(
    const proto::ThermalSlamOptions& options,
    const proto::SessionMetadata& session,
    const mapping::PoseGraphState& pose_graph,
    const std::vector<proto::ThermalCloudState>& loaded_clouds,
    const std::map<mapping::NodeId,
                   std::shared_ptr<const thermal::ThermalCloud>>& new_clouds,
    const std::vector<thermal::ThermalMapPoint>& thermal_map);

}  // namespace state
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_STATE_STATE_BUILDER_H_
