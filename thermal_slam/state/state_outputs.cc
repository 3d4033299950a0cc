#include "thermal_slam/state/state_outputs.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "io/image_writer.h"
#include "mapping/map_frame.h"
#include "mapping/pose_graph_state.h"
#include "thermal_slam/map_rendering.h"
#include "thermal_slam/thermal/thermal_map_builder.h"
#include "thermal_slam/thermal/thermal_map_export.h"
#include "thermal_slam/thermal/thermal_state.h"

namespace thermal_slam {
namespace state {
namespace {

struct NodePoses {
  common::Time time;
  common::Rigid3d local_pose;
  common::Rigid3d global_pose;
};

absl::StatusOr<std::map<int, NodePoses>> TrajectoryNodes(
    const SavedState& state, const int trajectory_id) {
  std::map<int, NodePoses> nodes;
  for (const proto::NodeState& node : state.nodes) {
    if (node.id().trajectory_id() != trajectory_id) continue;
    const std::string what = absl::StrCat("node (", trajectory_id, ", ",
                                          node.id().node_index(), ")");
    const auto local =
        mapping::Rigid3dFromStateProto(node.local_pose(), what + " local_pose");
    if (!local.ok()) return local.status();
    const auto global = mapping::Rigid3dFromStateProto(node.global_pose(),
                                                       what + " global_pose");
    if (!global.ok()) return global.status();
    nodes[node.id().node_index()] =
        NodePoses{common::FromNanoseconds(node.time_ns()), *local, *global};
  }
  return nodes;
}

// map.yaml's comment: the map frame, and the height of the laser plane the
// grid is a slice of (each trajectory's, where they differ).
std::string MapYamlComment(const SavedState& state) {
  std::map<double, std::vector<int>> trajectories_by_height;
  for (const proto::TrajectoryState& trajectory : state.trajectories) {
    const double height = mapping::LaserPlaneToMapFrame(
                              common::Rigid3d::Identity(), trajectory.sensors())
                              .translation()
                              .z();
    trajectories_by_height[height].push_back(trajectory.trajectory_id());
  }
  std::string heights;
  for (const auto& [height, ids] : trajectories_by_height) {
    if (!heights.empty()) heights += ", ";
    absl::StrAppendFormat(&heights, "%g", height);
    if (trajectories_by_height.size() > 1) {
      absl::StrAppend(&heights, " (trajectory ", absl::StrJoin(ids, ", "), ")");
    }
  }
  return absl::StrCat(
      "frame: the map frame of trajectory.tum and thermal_map.ply, z up, the "
      "floor at z = 0\n"
      "this grid: the laser plane, the laser at z = ",
      heights,
      " (sensors.laser_height_above_floor; 0: unknown); origin: [x, y, yaw] "
      "of its lower-left pixel");
}

}  // namespace

absl::StatusOr<std::vector<io::TimedPose>> ScanPosesInMap(
    const SavedState& state, const int trajectory_id) {
  const auto trajectory =
      std::find_if(state.trajectories.begin(), state.trajectories.end(),
                   [trajectory_id](const proto::TrajectoryState& t) {
                     return t.trajectory_id() == trajectory_id;
                   });
  if (trajectory == state.trajectories.end()) {
    return absl::NotFoundError(
        absl::StrCat("the state has no trajectory ", trajectory_id));
  }
  const absl::StatusOr<std::map<int, NodePoses>> nodes =
      TrajectoryNodes(state, trajectory_id);
  if (!nodes.ok()) return nodes.status();
  std::vector<std::pair<common::Time, const NodePoses*>> node_times;
  for (const auto& [index, node] : *nodes)
    node_times.emplace_back(node.time, &node);
  std::sort(node_times.begin(), node_times.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<io::TimedPose> poses;
  if (node_times.empty()) return poses;
  const proto::ScanPosesState& scans = trajectory->scans();
  const int n = scans.time_ns_size();
  if (scans.local_pose_size() != 7 * n || scans.node_index_size() != n) {
    return absl::InvalidArgumentError(absl::StrCat(
        "trajectory ", trajectory_id, " scans: packed arrays of wrong length"));
  }
  poses.reserve(n);
  for (int i = 0; i < n; ++i) {
    const common::Time time = common::FromNanoseconds(scans.time_ns(i));
    const auto node = nodes->find(scans.node_index(i));
    if (scans.node_index(i) >= 0 && node != nodes->end()) {
      poses.push_back(io::TimedPose{time, node->second.global_pose});
      continue;
    }
    const double* p = scans.local_pose().data() + 7 * i;
    const common::Rigid3d local_pose(
        Eigen::Vector3d(p[0], p[1], p[2]),
        Eigen::Quaterniond(p[6], p[3], p[4], p[5]));
    auto it = std::lower_bound(
        node_times.begin(), node_times.end(), time,
        [](const auto& entry, common::Time t) { return entry.first < t; });
    if (it == node_times.end()) {
      it = std::prev(it);
    } else if (it != node_times.begin() &&
               time - std::prev(it)->first < it->first - time) {
      it = std::prev(it);
    }
    const NodePoses& nearest = *it->second;
    poses.push_back(io::TimedPose{
        time, nearest.global_pose * nearest.local_pose.inverse() * local_pose});
  }
  return poses;
}

absl::StatusOr<std::vector<io::TimedPose>> NewestScanPosesInMap(
    const SavedState& state) {
  if (state.trajectories.empty()) {
    return absl::InvalidArgumentError("the state holds no trajectory");
  }
  absl::StatusOr<std::vector<io::TimedPose>> poses =
      ScanPosesInMap(state, state.trajectories.back().trajectory_id());
  if (poses.ok() && poses->empty()) {
    return absl::InvalidArgumentError("the newest trajectory has no pose");
  }
  return poses;
}

absl::StatusOr<OccupancyImage> RenderNodesOccupancy(
    const std::vector<proto::NodeState>& nodes,
    const proto::ThermalSlamOptions& options) {
  // Every node's returns as local SLAM inserted them into its submaps.
  std::vector<PlacedScan> placed;
  placed.reserve(nodes.size());
  for (const proto::NodeState& proto : nodes) {
    absl::StatusOr<mapping::NodeFromState> node = mapping::NodeFromProto(proto);
    if (!node.ok()) return node.status();
    const mapping::TrajectoryNode::Data& data = *node->node.constant_data;
    sensor::RangeData returns;  // origin at the node, no misses
    returns.returns = data.gravity_aligned_returns;
    placed.push_back(PlacedScan{
        data.local_pose, node->node.global_pose,
        sensor::TransformRangeData(returns, data.local_pose.cast<float>())});
  }
  return RenderOccupancy(placed, options.trajectory_builder().submaps(),
                         options.map_output());
}

absl::StatusOr<std::pair<common::Time, common::Time>> ProbeTimeSpan(
    const SavedState& state, const thermal::ReferenceReadings& readings) {
  const absl::StatusOr<std::vector<io::TimedPose>> poses =
      NewestScanPosesInMap(state);
  if (!poses.ok()) {
    return absl::FailedPreconditionError(absl::StrCat(
        readings.path,
        ": no time span for the session: ", poses.status().message()));
  }
  return std::make_pair(poses->front().time, poses->back().time);
}

absl::StatusOr<thermal::TemperatureCorrection> AnchorThermalMap(
    const SavedState& state, const thermal::ReferenceReadings& readings,
    const thermal::ProbeFitOptions& fit_options) {
  if (!state.options.thermal().enabled()) {
    return absl::FailedPreconditionError(
        absl::StrCat(readings.path,
                     ": the session has no thermal map (thermal.enabled is "
                     "false) to anchor to the reference temperatures"));
  }
  const absl::StatusOr<std::pair<common::Time, common::Time>> span =
      ProbeTimeSpan(state, readings);
  if (!span.ok()) return span.status();
  const absl::StatusOr<std::vector<thermal::ThermalMapPoint>> points =
      thermal::ThermalMapFromProto(state.thermal_map);
  if (!points.ok()) return points.status();
  return thermal::FitReferenceTemperatures(readings, *points, span->first,
                                           span->second, fit_options);
}

absl::Status WriteStateOutputs(
    const SavedState& state, const std::string& output_dir,
    const OccupancyImage* occupancy,
    const thermal::TemperatureCorrection* correction) {
  const std::filesystem::path out(output_dir);
  if (state.trajectories.empty()) {
    return absl::InvalidArgumentError("the state holds no trajectory");
  }
  const int newest = state.trajectories.back().trajectory_id();
  std::vector<io::TimedPose> newest_poses;
  for (const proto::TrajectoryState& trajectory : state.trajectories) {
    const int id = trajectory.trajectory_id();
    absl::StatusOr<std::vector<io::TimedPose>> poses =
        ScanPosesInMap(state, id);
    if (!poses.ok()) return poses.status();
    if (state.trajectories.size() > 1) {
      absl::Status status = io::WriteTumTrajectory(
          (out / absl::StrCat("trajectory_", id, ".tum")).string(), *poses);
      if (!status.ok()) return status;
    }
    if (id == newest) newest_poses = std::move(*poses);
  }
  absl::Status status =
      io::WriteTumTrajectory((out / "trajectory.tum").string(), newest_poses);
  if (!status.ok()) return status;

  std::vector<Eigen::Vector2d> path;
  path.reserve(newest_poses.size());
  for (const io::TimedPose& pose : newest_poses) {
    path.push_back(pose.pose.translation().head<2>());
  }
  std::optional<OccupancyImage> rendered;
  if (occupancy == nullptr) {
    absl::StatusOr<OccupancyImage> map =
        RenderNodesOccupancy(state.nodes, state.options);
    if (!map.ok()) return map.status();
    rendered = std::move(*map);
    occupancy = &*rendered;
  }
  const OccupancyImage& map = *occupancy;
  status = io::WritePng((out / "map.png").string(), DrawTrajectory(map, path));
  if (!status.ok()) return status;
  status = io::WriteRosMap((out / "map").string(), map.pixels, map.resolution,
                           map.origin, MapYamlComment(state));
  if (!status.ok()) return status;

  const proto::ThermalOptions& thermal = state.options.thermal();
  if (!thermal.enabled()) return absl::OkStatus();
  absl::StatusOr<std::vector<thermal::ThermalMapPoint>> points =
      thermal::ThermalMapFromProto(state.thermal_map);
  if (!points.ok()) return points.status();
  std::string ply_comment;
  if (correction != nullptr) {
    thermal::ApplyTemperatureCorrection(*correction, &*points);
    ply_comment = thermal::TemperatureCorrectionComment(*correction);
  }
  status = thermal::WriteThermalMapOutputs(output_dir, *points,
                                           thermal.output(), &map, ply_comment);
  if (!status.ok()) return status;
  if (thermal.output().has_ground_truth_trajectory()) {
    std::map<mapping::NodeId, std::shared_ptr<const thermal::ThermalCloud>>
        clouds;
    for (const proto::ThermalCloudState& proto : state.thermal_clouds) {
      absl::StatusOr<thermal::ThermalCloudFromState> cloud =
          thermal::ThermalCloudFromProto(proto);
      if (!cloud.ok()) return cloud.status();
      clouds[cloud->node_id] = std::make_shared<const thermal::ThermalCloud>(
          std::move(cloud->cloud));
    }
    const absl::StatusOr<std::vector<io::TimedPose>> ground_truth =
        io::ReadTumTrajectory(thermal.output().ground_truth_trajectory());
    if (!ground_truth.ok()) return ground_truth.status();
    // ground_truth.tum has the floor at z = 0, as the map frame.
    const thermal::ThermalMapBuildResult truth_map = thermal::BuildThermalMap(
        clouds, thermal::NodePosesFromGroundTruth(clouds, *ground_truth),
        thermal);
    status = thermal::WriteThermalMapPly(
        (out / "thermal_map_ground_truth_poses.ply").string(), truth_map.points,
        thermal.output());
    if (!status.ok()) return status;
  }
  return absl::OkStatus();
}

}  // namespace state
}  // namespace thermal_slam
