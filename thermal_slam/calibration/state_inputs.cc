#include "thermal_slam/calibration/state_inputs.h"

#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/math.h"
#include "mapping/pose_graph_state.h"
#include "thermal_slam/state/state_outputs.h"
#include "thermal_slam/thermal/thermal_cloud.h"

namespace thermal_slam {
namespace calibration {
namespace {

// Normal directions are binned by this many sectors: a thin wall's two faces
// stay apart.
constexpr int kNormalSectors = 8;

struct Cell {
  Eigen::Vector2d position_sum = Eigen::Vector2d::Zero();
  Eigen::Vector2d normal_sum = Eigen::Vector2d::Zero();
  int count = 0;
  std::set<int> nodes;
};

using CellKey = std::tuple<int64_t, int64_t, int>;

CellKey KeyOf(const Eigen::Vector2d& position, const Eigen::Vector2d& normal,
              const double spacing) {
  const double angle = std::atan2(normal.y(), normal.x()) + common::kPi;
  const int sector =
      static_cast<int>(angle / (2. * common::kPi) * kNormalSectors) %
      kNormalSectors;
  return CellKey(static_cast<int64_t>(std::floor(position.x() / spacing)),
                 static_cast<int64_t>(std::floor(position.y() / spacing)),
                 sector);
}

// Every node's wall columns in the map frame, binned.
absl::Status BinColumns(const state::SavedState& state, const double spacing,
                        std::map<CellKey, Cell>* cells) {
  const proto::ThermalOptions& thermal = state.options.thermal();
  for (size_t n = 0; n < state.nodes.size(); ++n) {
    absl::StatusOr<mapping::NodeFromState> node =
        mapping::NodeFromProto(state.nodes[n]);
    if (!node.ok()) return node.status();
    const std::vector<thermal::WallColumn> columns =
        thermal::ComputeWallColumns(
            node->node.constant_data->gravity_aligned_returns,
            thermal.extrusion(), thermal.projection());
    const common::Rigid3d& pose = node->node.global_pose;
    const Eigen::Matrix3d rotation = pose.rotation().toRotationMatrix();
    for (const thermal::WallColumn& column : columns) {
      const Eigen::Vector3d p =
          pose * Eigen::Vector3d(column.position.x(), column.position.y(), 0.);
      const Eigen::Vector2d normal =
          (rotation * Eigen::Vector3d(column.normal.x(), column.normal.y(), 0.))
              .head<2>();
      Cell& cell = (*cells)[KeyOf(p.head<2>(), normal, spacing)];
      cell.position_sum += p.head<2>();
      cell.normal_sum += normal;
      ++cell.count;
      cell.nodes.insert(static_cast<int>(n));
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<WallModel> WallModelFromState(const state::SavedState& state,
                                             const double spacing) {
  const proto::ThermalSlamOptions& options = state.options;
  std::map<CellKey, Cell> cells;
  if (absl::Status status = BinColumns(state, spacing, &cells); !status.ok()) {
    return status;
  }
  std::optional<OccupancyImage> free_space;
  if (options.thermal().map().drop_points_in_free_space()) {
    absl::StatusOr<OccupancyImage> map =
        state::RenderNodesOccupancy(state.nodes, options);
    if (!map.ok()) return map.status();
    free_space = std::move(*map);
  }
  WallModel walls;
  for (const auto& [key, cell] : cells) {
    if (static_cast<int>(cell.nodes.size()) <
            options.thermal().map().min_views() ||
        !(cell.normal_sum.norm() > 0.)) {
      continue;
    }
    const Eigen::Vector2d position = cell.position_sum / cell.count;
    if (free_space.has_value() && free_space->IsFree(position)) continue;
    walls.columns.push_back(thermal::WallColumn{
        position.cast<float>(), cell.normal_sum.normalized().cast<float>()});
  }
  const proto::SensorSetupOptions& sensors = options.sensors();
  proto::WallExtrusionOptions extrusion = options.thermal().extrusion();
  extrusion.set_vertical_spacing(spacing);
  walls.heights =
      thermal::ExtrusionHeights(sensors.laser_height_above_floor(),
                                sensors.floor_to_ceiling_height(), extrusion);
  for (float& height : walls.heights) {
    height += static_cast<float>(sensors.laser_height_above_floor());
  }
  walls.ceiling_height = sensors.floor_to_ceiling_height();
  LinkWallColumns(spacing, &walls);
  if (walls.columns.empty() || walls.heights.empty()) {
    return absl::FailedPreconditionError(absl::StrCat(
        "the map has no wall seen by ", options.thermal().map().min_views(),
        " nodes between the floor and the ceiling (", walls.columns.size(),
        " wall columns, ", walls.heights.size(), " heights)"));
  }
  return walls;
}

absl::StatusOr<FixedTrajectory> TrajectoryFromState(
    const state::SavedState& state) {
  absl::StatusOr<std::vector<io::TimedPose>> scans =
      state::NewestScanPosesInMap(state);
  if (!scans.ok()) return scans.status();
  const int newest = state.trajectories.back().trajectory_id();
  std::vector<std::pair<common::Time, Eigen::Quaterniond>> gravity;
  for (const proto::NodeState& proto : state.nodes) {
    if (proto.id().trajectory_id() != newest) continue;
    absl::StatusOr<mapping::NodeFromState> node = mapping::NodeFromProto(proto);
    if (!node.ok()) return node.status();
    gravity.emplace_back(node->node.constant_data->time,
                         node->node.constant_data->gravity_alignment);
  }
  return FixedTrajectory(*scans, std::move(gravity));
}

}  // namespace calibration
}  // namespace thermal_slam
