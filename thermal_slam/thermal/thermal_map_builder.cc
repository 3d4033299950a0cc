#include "thermal_slam/thermal/thermal_map_builder.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>

#include "absl/container/flat_hash_set.h"

namespace thermal_slam {
namespace thermal {

ThermalMapBuildResult FinishThermalMap(const ThermalMap& map,
                                       const proto::ThermalOptions& options,
                                       const OccupancyImage* const free_space) {
  ThermalMapBuildResult result;
  std::vector<ThermalMapPoint> points = map.ExtractPoints();
  result.num_fused = static_cast<int>(points.size());
  if (free_space != nullptr) {
    const auto end = std::remove_if(
        points.begin(), points.end(), [free_space](const ThermalMapPoint& p) {
          return free_space->IsFree(p.position.head<2>().cast<double>());
        });
    result.num_dropped_in_free_space =
        static_cast<int>(std::distance(end, points.end()));
    points.erase(end, points.end());
  }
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

namespace {

// The placed clouds, in node order (time order within a trajectory).
template <typename Cloud>
std::vector<
    std::pair<mapping::NodeId, std::pair<const Cloud*, const common::Rigid3d*>>>
Placed(const std::map<mapping::NodeId, std::shared_ptr<const Cloud>>& clouds,
       const std::map<mapping::NodeId, common::Rigid3d>& map_from_node) {
  std::vector<std::pair<mapping::NodeId,
                        std::pair<const Cloud*, const common::Rigid3d*>>>
      placed;
  for (const auto& [id, cloud] : clouds) {
    const auto it = map_from_node.find(id);
    if (it != map_from_node.end()) {
      placed.push_back({id, {cloud.get(), &it->second}});
    }
  }
  return placed;
}

template <typename Cloud, typename Decode>
ThermalMap Fuse(
    const std::map<mapping::NodeId, std::shared_ptr<const Cloud>>& clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    const proto::ThermalMapOptions& options, const Decode& decode,
    const FrameOffsets* const offsets) {
  ThermalMap map(options);
  for (const auto& [id, cloud_and_pose] : Placed(clouds, map_from_node)) {
    double offset = 0.;
    if (offsets != nullptr) {
      const auto it = offsets->find(id);
      if (it != offsets->end()) offset = it->second;
    }
    map.AddCloud(decode(*cloud_and_pose.first), *cloud_and_pose.second, offset);
  }
  return map;
}

template <typename Cloud, typename Decode>
FrameOffsets Estimate(
    const std::map<mapping::NodeId, std::shared_ptr<const Cloud>>& clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    const proto::ThermalMapOptions& options,
    const std::vector<ThermalMapPoint>& walls, const Decode& decode,
    FrameOffsetStatistics* const statistics) {
  const double inverse_voxel_size = 1. / options.voxel_size();
  absl::flat_hash_set<std::array<int32_t, 3>> wall_voxels;
  for (const ThermalMapPoint& point : walls) {
    // A fused point is the weighted mean of its voxel's samples: inside it
    // (up to the float rounding of its position).
    wall_voxels.insert(
        VoxelIndex(point.position.cast<double>(), inverse_voxel_size));
  }
  FrameOffsetEstimator estimator(
      options.voxel_size(), options.reference_range(), std::move(wall_voxels));
  const auto placed = Placed(clouds, map_from_node);
  for (const auto& [id, cloud_and_pose] : placed) {
    estimator.AddCloud(decode(*cloud_and_pose.first), *cloud_and_pose.second);
  }
  const std::vector<double> solved = estimator.Solve(statistics);
  FrameOffsets offsets;
  for (size_t i = 0; i < placed.size(); ++i) {
    offsets[placed[i].first] = solved[i];
  }
  return offsets;
}

const ThermalCloud& Itself(const ThermalCloud& cloud) { return cloud; }
ThermalCloud Decoded(const CompactThermalCloud& cloud) {
  return cloud.Decode();
}

}  // namespace

ThermalMap FuseThermalClouds(
    const std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>>&
        clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    const proto::ThermalMapOptions& options,
    const FrameOffsets* const offsets) {
  return Fuse(clouds, map_from_node, options, Itself, offsets);
}

ThermalMap FuseThermalClouds(
    const std::map<mapping::NodeId, std::shared_ptr<const CompactThermalCloud>>&
        clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    const proto::ThermalMapOptions& options,
    const FrameOffsets* const offsets) {
  return Fuse(clouds, map_from_node, options, Decoded, offsets);
}

FrameOffsets EstimateFrameOffsets(
    const std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>>&
        clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    const proto::ThermalMapOptions& options,
    const std::vector<ThermalMapPoint>& walls,
    FrameOffsetStatistics* const statistics) {
  return Estimate(clouds, map_from_node, options, walls, Itself, statistics);
}

FrameOffsets EstimateFrameOffsets(
    const std::map<mapping::NodeId, std::shared_ptr<const CompactThermalCloud>>&
        clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    const proto::ThermalMapOptions& options,
    const std::vector<ThermalMapPoint>& walls,
    FrameOffsetStatistics* const statistics) {
  return Estimate(clouds, map_from_node, options, walls, Decoded, statistics);
}

ThermalMapBuildResult BuildThermalMap(
    const std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>>&
        clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    const proto::ThermalOptions& options,
    const OccupancyImage* const free_space) {
  ThermalMapBuildResult built =
      FinishThermalMap(FuseThermalClouds(clouds, map_from_node, options.map()),
                       options, free_space);
  if (!options.map().equalize_frame_offsets()) return built;
  const FrameOffsets offsets =
      EstimateFrameOffsets(clouds, map_from_node, options.map(), built.points);
  return FinishThermalMap(
      FuseThermalClouds(clouds, map_from_node, options.map(), &offsets),
      options, free_space);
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

}  // namespace thermal
}  // namespace thermal_slam
