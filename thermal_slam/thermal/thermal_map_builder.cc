#include "thermal_slam/thermal/thermal_map_builder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "glog/logging.h"
#include "thermal_slam/thermal/thermal_map_export.h"

namespace thermal_slam {
namespace thermal {

namespace {

// Extracts the fused points of 'map' and applies the non-wall filter.
ThermalMapBuildResult FinishThermalMap(const ThermalMap& map,
                                       const proto::ThermalOptions& options) {
  ThermalMapBuildResult result;
  std::vector<ThermalMapPoint> points = map.ExtractPoints();
  result.num_fused = static_cast<int>(points.size());
  if (options.non_wall_filter().enabled()) {
    result.filter = FilterNonWallPoints(points, options.map().voxel_size(),
                                        options.non_wall_filter());
    result.points = std::move(result.filter.kept);
    result.filter.kept.clear();
  } else {
    result.points = std::move(points);
  }
  return result;
}

common::Rigid3d Lift(const double z_offset) {
  return common::Rigid3d::Translation(Eigen::Vector3d(0., 0., z_offset));
}

}  // namespace

ThermalMapBuildResult BuildThermalMap(
    const std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>>&
        clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    const double z_offset, const proto::ThermalOptions& options) {
  ThermalMap map(options.map());
  const common::Rigid3d lift = Lift(z_offset);
  for (const auto& [id, cloud] : clouds) {
    const auto it = map_from_node.find(id);
    if (it == map_from_node.end()) continue;
    map.AddCloud(*cloud, lift * it->second);
  }
  return FinishThermalMap(map, options);
}

ThermalMapBuildResult BuildThermalMap(
    const std::map<mapping::NodeId, std::shared_ptr<const CompactThermalCloud>>&
        clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    const double z_offset, const proto::ThermalOptions& options) {
  ThermalMap map(options.map());
  const common::Rigid3d lift = Lift(z_offset);
  for (const auto& [id, cloud] : clouds) {
    const auto it = map_from_node.find(id);
    if (it == map_from_node.end()) continue;
    map.AddCloud(cloud->Decode(), lift * it->second);
  }
  return FinishThermalMap(map, options);
}

std::map<mapping::NodeId, common::Rigid3d> NodePosesFromGroundTruth(
    const std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>>&
        clouds,
    const std::vector<io::TimedPose>& ground_truth) {
  std::map<mapping::NodeId, common::Rigid3d> poses;
  if (ground_truth.empty()) return poses;
  for (const auto& [id, cloud] : clouds) {
    const common::Time t = cloud->node_time;
    const auto after =
        std::lower_bound(ground_truth.begin(), ground_truth.end(), t,
                         [](const io::TimedPose& pose, common::Time time) {
                           return pose.time < time;
                         });
    if (after == ground_truth.end()) continue;
    common::Rigid3d world_from_laser = after->pose;
    if (after->time != t) {
      if (after == ground_truth.begin()) continue;
      const auto before = std::prev(after);
      const double f = common::ToSeconds(t - before->time) /
                       common::ToSeconds(after->time - before->time);
      world_from_laser = common::Interpolate(before->pose, after->pose, f);
    }
    const Eigen::Vector3d heading =
        world_from_laser.rotation() * Eigen::Vector3d::UnitX();
    const double yaw = std::atan2(heading.y(), heading.x());
    poses[id] =
        common::Rigid3d(world_from_laser.translation(),
                        Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  }
  return poses;
}

absl::Status WriteThermalRunOutputs(
    const ThermalPlugin& plugin,
    const std::map<mapping::NodeId, mapping::TrajectoryNode>& nodes,
    const double laser_height_above_floor, const std::string& output_dir) {
  const auto start = std::chrono::steady_clock::now();
  const proto::ThermalOptions& options = plugin.options();
  const auto clouds = plugin.clouds();
  std::map<mapping::NodeId, common::Rigid3d> poses;
  for (const auto& [id, node] : nodes) poses[id] = node.global_pose;
  const ThermalMapBuildResult map =
      BuildThermalMap(clouds, poses, laser_height_above_floor, options);
  absl::Status status =
      WriteThermalMapOutputs(output_dir, map.points, options.output());
  if (!status.ok()) return status;
  if (options.output().has_ground_truth_trajectory()) {
    const absl::StatusOr<std::vector<io::TimedPose>> ground_truth =
        io::ReadTumTrajectory(options.output().ground_truth_trajectory());
    if (!ground_truth.ok()) return ground_truth.status();
    const ThermalMapBuildResult truth_map =
        BuildThermalMap(clouds, NodePosesFromGroundTruth(clouds, *ground_truth),
                        /*z_offset=*/0., options);
    status = WriteThermalMapPly((std::filesystem::path(output_dir) /
                                 "thermal_map_ground_truth_poses.ply")
                                    .string(),
                                truth_map.points, options.output());
    if (!status.ok()) return status;
  }
  const ThermalPlugin::Statistics stats = plugin.statistics();
  LOG(INFO) << "thermal plugin: " << stats.num_images << " images ("
            << stats.num_images_decoded << " decoded, "
            << stats.num_decode_errors << " bad), " << stats.num_nodes
            << " nodes (" << stats.num_nodes_without_image
            << " without a frame), " << stats.num_points << " wall points in "
            << stats.cloud_seconds
            << " s; residuals: " << stats.num_residual_pairs << " pairs, "
            << stats.num_correspondences << " correspondences (last), "
            << stats.num_pair_searches << " pair searches, "
            << stats.num_pair_reuses << " reuses, " << stats.residual_seconds
            << " s; map: " << map.num_fused
            << " voxels fused, non-wall filter tested " << map.filter.num_tested
            << ", inconsistent " << map.filter.num_inconsistent << ", dropped "
            << map.filter.num_dropped_by_consistency << " (consistency, "
            << map.filter.num_dropped_columns << " columns) + "
            << map.filter.num_dropped_by_segment << " (short segments), kept "
            << map.points.size() << "; outputs in "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                             start)
                   .count()
            << " s";
  return absl::OkStatus();
}

}  // namespace thermal
}  // namespace thermal_slam
