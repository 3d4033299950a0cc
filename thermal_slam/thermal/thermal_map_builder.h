#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_MAP_BUILDER_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_MAP_BUILDER_H_

#include <map>
#include <memory>
#include <vector>

#include "common/rigid_transform.h"
#include "io/tum_trajectory.h"
#include "mapping/id.h"
#include "proto/thermal_options.pb.h"
#include "thermal_slam/map_rendering.h"
#include "thermal_slam/thermal/compact_thermal_cloud.h"
#include "thermal_slam/thermal/frame_offsets.h"
#include "thermal_slam/thermal/non_wall_filter.h"
#include "thermal_slam/thermal/thermal_cloud.h"
#include "thermal_slam/thermal/thermal_map.h"

namespace thermal_slam {
namespace thermal {

struct ThermalMapBuildResult {
  std::vector<ThermalMapPoint> points;  // after the filters
  int num_fused = 0;                    // before them
  int num_dropped_in_free_space = 0;
  NonWallFilterResult filter;  // counts ('kept' moved to 'points')
};

// Fuses the clouds placed at 'map_from_node' (nodes without a pose are
// skipped): node poses in the map frame (mapping/map_frame.h: the floor at
// z = 0, as MapBuilder::SaveState gives them), so that the map's heights are
// above the floor. Then drops the points that lie in free pixels of
// 'free_space' if it is given (the final occupancy map, for
// map.drop_points_in_free_space), and applies the non-wall filter if enabled.
ThermalMapBuildResult BuildThermalMap(
    const std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>>&
        clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    const proto::ThermalOptions& options,
    const OccupancyImage* free_space = nullptr);

// BuildThermalMap in steps, for a caller with work to do in between:
// FuseThermalClouds places the clouds at 'map_from_node' (map frame, as
// above; nodes without a pose are skipped) and fuses them (the compact clouds
// decoded one at a time), each frame's offset in 'offsets' (if given)
// removed first; FinishThermalMap extracts the points, drops those in free
// pixels of 'free_space' (if given) and applies the non-wall filter if
// enabled. With options.equalize_frame_offsets, BuildThermalMap does so
// twice: the first map's points ('walls') tell EstimateFrameOffsets which
// voxels are walls (FrameOffsetEstimator: floor hits extruded into columns
// and other non-walls would only add disagreement), and the second map is
// fused with the offsets.
using FrameOffsets = std::map<mapping::NodeId, double>;  // degC per node
ThermalMap FuseThermalClouds(
    const std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>>&
        clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    const proto::ThermalMapOptions& options,
    const FrameOffsets* offsets = nullptr);
ThermalMap FuseThermalClouds(
    const std::map<mapping::NodeId, std::shared_ptr<const CompactThermalCloud>>&
        clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    const proto::ThermalMapOptions& options,
    const FrameOffsets* offsets = nullptr);
FrameOffsets EstimateFrameOffsets(
    const std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>>&
        clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    const proto::ThermalMapOptions& options,
    const std::vector<ThermalMapPoint>& walls,
    FrameOffsetStatistics* statistics = nullptr);
FrameOffsets EstimateFrameOffsets(
    const std::map<mapping::NodeId, std::shared_ptr<const CompactThermalCloud>>&
        clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    const proto::ThermalMapOptions& options,
    const std::vector<ThermalMapPoint>& walls,
    FrameOffsetStatistics* statistics = nullptr);
ThermalMapBuildResult FinishThermalMap(const ThermalMap& map,
                                       const proto::ThermalOptions& options,
                                       const OccupancyImage* free_space);

// The pose of each cloud's node frame (gravity-aligned laser frame) from a
// ground-truth trajectory of the laser (world_from_laser, a frame with the
// floor at z = 0 as the simulator's ground_truth.tum: the poses are then in
// the map frame as they are): the laser's position and heading at the node's
// stamp, roll and pitch removed. Nodes outside the trajectory's time span are
// left out.
std::map<mapping::NodeId, common::Rigid3d> NodePosesFromGroundTruth(
    const std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>>&
        clouds,
    const std::vector<io::TimedPose>& ground_truth);

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_MAP_BUILDER_H_
