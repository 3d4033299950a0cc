#include "thermal_slam/state/state_builder.h"

#include <set>

#include "mapping/pose_graph_state.h"
#include "thermal_slam/state/state_outputs.h"
#include "thermal_slam/thermal/thermal_map_builder.h"
#include "thermal_slam/thermal/thermal_state.h"

namespace thermal_slam {
namespace state {

mapping::PoseGraphState PoseGraphPart(const SavedState& state) {
  mapping::PoseGraphState result;
  result.trajectories = state.trajectories;
  result.submaps = state.submaps;
  result.nodes = state.nodes;
  result.constraints = state.constraints;
  return result;
}

absl::Status LoadIntoMapBuilder(const SavedState& state, const bool freeze,
                                mapping::MapBuilder* map_builder) {
  return map_builder->LoadState(PoseGraphPart(state), freeze);
}

absl::StatusOr<
    std::map<mapping::NodeId, std::shared_ptr<const thermal::ThermalCloud>>>
ThermalCloudsOf(const SavedState& state) {
  std::map<mapping::NodeId, std::shared_ptr<const thermal::ThermalCloud>>
      clouds;
  for (const proto::ThermalCloudState& proto : state.thermal_clouds) {
    absl::StatusOr<thermal::ThermalCloudFromState> cloud =
        thermal::ThermalCloudFromProto(proto);
    if (!cloud.ok()) return cloud.status();
    clouds[cloud->node_id] =
        std::make_shared<const thermal::ThermalCloud>(std::move(cloud->cloud));
  }
  return clouds;
}

std::map<mapping::NodeId, common::Rigid3d> NodeGlobalPoses(
    const std::vector<proto::NodeState>& nodes) {
  std::map<mapping::NodeId, common::Rigid3d> poses;
  for (const proto::NodeState& node : nodes) {
    const absl::StatusOr<common::Rigid3d> pose =
        mapping::Rigid3dFromStateProto(node.global_pose(), "node");
    if (pose.ok()) poses[mapping::FromProto(node.id())] = *pose;
  }
  return poses;
}

absl::StatusOr<std::optional<OccupancyImage>> FreeSpaceForThermalMap(
    const std::vector<proto::NodeState>& nodes,
    const proto::ThermalSlamOptions& options) {
  if (!options.thermal().map().drop_points_in_free_space()) {
    return std::optional<OccupancyImage>();
  }
  absl::StatusOr<OccupancyImage> map = RenderNodesOccupancy(nodes, options);
  if (!map.ok()) return map.status();
  return std::optional<OccupancyImage>(std::move(*map));
}

absl::StatusOr<std::vector<thermal::ThermalMapPoint>> FuseThermalMap(
    const std::map<mapping::NodeId,
                   std::shared_ptr<const thermal::ThermalCloud>>& clouds,
    const mapping::PoseGraphState& pose_graph,
    const proto::ThermalSlamOptions& options) {
  const std::map<mapping::NodeId, common::Rigid3d> poses =
      NodeGlobalPoses(pose_graph.nodes);
  const absl::StatusOr<std::optional<OccupancyImage>> free_space =
      FreeSpaceForThermalMap(pose_graph.nodes, options);
  if (!free_space.ok()) return free_space.status();
  return thermal::BuildThermalMap(
             clouds, poses, options.thermal(),
             free_space->has_value() ? &**free_space : nullptr)
      .points;
}

SavedState CollectState(
    const proto::ThermalSlamOptions& options,
    const proto::SessionMetadata& session,
    const mapping::PoseGraphState& pose_graph,
    const std::vector<proto::ThermalCloudState>& loaded_clouds,
    const std::map<mapping::NodeId,
                   std::shared_ptr<const thermal::ThermalCloud>>& new_clouds,
    const std::vector<thermal::ThermalMapPoint>& thermal_map) {
  SavedState state;
  state.header = CurrentHeader();
  state.options = options;
  state.session = session;
  state.trajectories = pose_graph.trajectories;
  state.submaps = pose_graph.submaps;
  state.nodes = pose_graph.nodes;
  state.constraints = pose_graph.constraints;
  std::set<mapping::NodeId> nodes;
  for (const proto::NodeState& node : pose_graph.nodes) {
    nodes.insert(mapping::FromProto(node.id()));
  }
  std::map<mapping::NodeId, proto::ThermalCloudState> clouds;
  for (const proto::ThermalCloudState& cloud : loaded_clouds) {
    const mapping::NodeId id = mapping::FromProto(cloud.node_id());
    if (nodes.count(id) != 0) clouds[id] = cloud;
  }
  for (const auto& [id, cloud] : new_clouds) {
    if (nodes.count(id) != 0 && clouds.count(id) == 0) {
      clouds[id] = thermal::ThermalCloudToProto(id, *cloud);
    }
  }
  for (auto& [id, cloud] : clouds) {
    state.thermal_clouds.push_back(std::move(cloud));
  }
  state.thermal_map = thermal::ThermalMapToProto(thermal_map);
  return state;
}

}  // namespace state
}  // namespace thermal_slam
