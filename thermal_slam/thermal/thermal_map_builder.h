#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_MAP_BUILDER_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_MAP_BUILDER_H_

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "common/rigid_transform.h"
#include "io/tum_trajectory.h"
#include "mapping/id.h"
#include "mapping/trajectory_node.h"
#include "proto/thermal_options.pb.h"
#include "thermal_slam/thermal/compact_thermal_cloud.h"
#include "thermal_slam/thermal/non_wall_filter.h"
#include "thermal_slam/thermal/thermal_cloud.h"
#include "thermal_slam/thermal/thermal_map.h"
#include "thermal_slam/thermal/thermal_plugin.h"

namespace thermal_slam {
namespace thermal {

struct ThermalMapBuildResult {
  std::vector<ThermalMapPoint> points;  // after the non-wall filter
  int num_fused = 0;                    // before it
  NonWallFilterResult filter;           // counts ('kept' moved to 'points')
};

// Fuses the clouds placed at 'map_from_node' (nodes without a pose are
// skipped) with 'z_offset' added to every height, then applies the non-wall
// filter if enabled.
ThermalMapBuildResult BuildThermalMap(
    const std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>>&
        clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    double z_offset, const proto::ThermalOptions& options);

// The same for the thermal plugin's compact clouds, decoding one at a time.
ThermalMapBuildResult BuildThermalMap(
    const std::map<mapping::NodeId, std::shared_ptr<const CompactThermalCloud>>&
        clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    double z_offset, const proto::ThermalOptions& options);

// The pose of each cloud's node frame (gravity-aligned laser frame) from a
// ground-truth trajectory of the laser (world_from_laser): the laser's
// position and heading at the node's stamp, roll and pitch removed. Nodes
// outside the trajectory's time span are left out.
std::map<mapping::NodeId, common::Rigid3d> NodePosesFromGroundTruth(
    const std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>>&
        clouds,
    const std::vector<io::TimedPose>& ground_truth);

// After the final optimisation of `thermal_slam run`: fuses the plugin's
// clouds with the optimised node poses (heights above the floor) and writes
// thermal_map.ply/.pcd, thermal_top_view.png and thermal_wall_NN.png into
// 'output_dir'; with output.ground_truth_trajectory set, also
// thermal_map_ground_truth_poses.ply. Logs the plugin's statistics.
absl::Status WriteThermalRunOutputs(
    const ThermalPlugin& plugin,
    const std::map<mapping::NodeId, mapping::TrajectoryNode>& nodes,
    double laser_height_above_floor, const std::string& output_dir);

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_MAP_BUILDER_H_
