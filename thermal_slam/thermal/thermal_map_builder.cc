#include "thermal_slam/thermal/thermal_map_builder.h"

#include <algorithm>
#include <cmath>
#include <iterator>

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

template <typename Cloud, typename Decode>
ThermalMap Fuse(
    const std::map<mapping::NodeId, std::shared_ptr<const Cloud>>& clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    const proto::ThermalMapOptions& options, const Decode& decode) {
  ThermalMap map(options);
  for (const auto& [id, cloud] : clouds) {
    const auto it = map_from_node.find(id);
    if (it == map_from_node.end()) continue;
    map.AddCloud(decode(*cloud), it->second);
  }
  return map;
}

}  // namespace

ThermalMap FuseThermalClouds(
    const std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>>&
        clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    const proto::ThermalMapOptions& options) {
  return Fuse(
      clouds, map_from_node, options,
      [](const ThermalCloud& cloud) -> const ThermalCloud& { return cloud; });
}

ThermalMap FuseThermalClouds(
    const std::map<mapping::NodeId, std::shared_ptr<const CompactThermalCloud>>&
        clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    const proto::ThermalMapOptions& options) {
  return Fuse(clouds, map_from_node, options,
              [](const CompactThermalCloud& cloud) { return cloud.Decode(); });
}

ThermalMapBuildResult BuildThermalMap(
    const std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>>&
        clouds,
    const std::map<mapping::NodeId, common::Rigid3d>& map_from_node,
    const proto::ThermalOptions& options,
    const OccupancyImage* const free_space) {
  return FinishThermalMap(
      FuseThermalClouds(clouds, map_from_node, options.map()), options,
      free_space);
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
