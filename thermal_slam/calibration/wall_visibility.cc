#include "thermal_slam/calibration/wall_visibility.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "common/thread_pool.h"
#include "thermal_slam/calibration/calibration_problem.h"

namespace thermal_slam {
namespace calibration {
namespace {

// Every this many points seen give a depth for the median.
constexpr int kDepthSampleStride = 16;
// A blurred sample reaches this many blur sigmas.
constexpr double kBlurReach = 3.;

// What one view sees: (column, height) pairs, some depths, the edges.
struct SeenFromView {
  std::vector<std::pair<int, int>> points;
  std::vector<float> depths;
  std::vector<EdgeView> edges;
};

// The columns within the viewing range of 'camera_xy', in the frame of
// 'map_from_node' (planar), and their indices.
void ColumnsNear(const WallModel& walls, const common::Rigid3d& map_from_node,
                 const Eigen::Vector2d& camera_xy, const double range,
                 std::vector<thermal::WallColumn>* local,
                 std::vector<int>* index) {
  const Eigen::Matrix3d rotation =
      map_from_node.rotation().toRotationMatrix().transpose();
  const Eigen::Matrix2f r = rotation.topLeftCorner<2, 2>().cast<float>();
  const Eigen::Vector2f origin =
      map_from_node.translation().head<2>().cast<float>();
  for (size_t c = 0; c < walls.columns.size(); ++c) {
    const thermal::WallColumn& column = walls.columns[c];
    if ((column.position.cast<double>() - camera_xy).norm() > range) continue;
    local->push_back(
        thermal::WallColumn{r * (column.position - origin), r * column.normal});
    index->push_back(static_cast<int>(c));
  }
}

// Whether the wall grid around (column, height) is seen by the view as far
// as 'steps' grid steps along the wall and up and down.
bool Inside(const WallModel& walls,
            const std::unordered_set<int64_t>& seen_keys, const int column,
            const int height, const int along_steps, const int up_steps) {
  const int64_t num_heights = static_cast<int64_t>(walls.heights.size());
  const auto seen = [&](const int c, const int h) {
    return c >= 0 && h >= 0 && h < num_heights &&
           seen_keys.count(c * num_heights + h) > 0;
  };
  for (int j = 1; j <= up_steps; ++j) {
    if (!seen(column, height - j) || !seen(column, height + j)) return false;
  }
  for (int side = 0; side < 2; ++side) {
    int c = column;
    for (int j = 1; j <= along_steps; ++j) {
      c = walls.neighbours.empty() ? -1 : walls.neighbours[c][side];
      if (!seen(c, height)) return false;
    }
  }
  return true;
}

SeenFromView SeeFromView(const CalibrationData& data, const ViewPose& view,
                         const int view_index,
                         const common::Rigid3d& laser_from_camera,
                         const double time_offset,
                         const VisibilityOptions& options) {
  SeenFromView seen;
  const WallModel& walls = data.walls;
  const common::Rigid3d map_from_node =
      MapFromAlignedLaser(view, time_offset - view.linearized_at);
  const common::Rigid3d node_from_camera =
      common::Rigid3d::Rotation(view.pose.gravity_alignment) *
      laser_from_camera;
  const Eigen::Vector2d camera_xy =
      (map_from_node * node_from_camera).translation().head<2>();
  std::vector<thermal::WallColumn> local;
  std::vector<int> index;
  ColumnsNear(walls, map_from_node, camera_xy,
              data.projection.max_viewing_range(), &local, &index);
  std::vector<float> heights = walls.heights;
  for (float& height : heights) {
    height -= static_cast<float>(view.laser_height);
  }
  // Without the column continuity test: it keeps what looks continuous from
  // this pose, and so would favour the pose the visibility is computed at.
  proto::ThermalProjectionOptions projection = data.projection;
  projection.mutable_column_continuity()->set_enabled(false);
  projection.set_border_pixels(
      std::max(projection.border_pixels(), kInterpolationBorder));
  const thermal::ThermalCloud cloud = thermal::ComputeThermalCloud(
      local, heights, node_from_camera.inverse(), *data.camera,
      data.images[view.image].celsius, projection);
  const int num_heights = static_cast<int>(heights.size());
  const double spacing = num_heights >= 2 ? heights[1] - heights[0] : 1.;
  const int reach = static_cast<int>(std::floor(options.edge_reach / spacing));
  std::vector<std::pair<int, int>> grid(cloud.points.size());
  std::unordered_set<int64_t> keys;
  for (size_t k = 0; k < cloud.points.size(); ++k) {
    const thermal::ThermalPoint& point = cloud.points[k];
    grid[k] = {index[point.column],
               std::clamp(static_cast<int>(std::lround(
                              (point.position.z() - heights[0]) / spacing)),
                          0, num_heights - 1)};
    keys.insert(static_cast<int64_t>(grid[k].first) * num_heights +
                grid[k].second);
  }
  const double fx = data.camera->fx();
  int count = 0;
  for (size_t k = 0; k < cloud.points.size(); ++k) {
    const thermal::ThermalPoint& point = cloud.points[k];
    const auto [column, height] = grid[k];
    // How far a sample reaches, in grid steps along the wall (foreshortened)
    // and up it.
    const double depth = std::max<double>(point.range, kMinProjectionDepth);
    const double sample_pixels = kInterpolationBorder + 1. +
                                 kBlurReach * options.world_blur * fx / depth;
    const double step_pixels = spacing * fx / depth;
    const int up_steps =
        static_cast<int>(std::ceil(sample_pixels / step_pixels));
    const int along_steps = static_cast<int>(
        std::ceil(sample_pixels /
                  std::max(step_pixels * std::cos(point.incidence), 1e-3)));
    if (Inside(walls, keys, column, height, along_steps, up_steps)) {
      seen.points.emplace_back(column, height);
    }
    if (count++ % kDepthSampleStride == 0) seen.depths.push_back(point.range);
    // The column's points come in ascending height.
    const bool first = k == 0 || cloud.points[k - 1].column != point.column;
    const bool last = k + 1 == cloud.points.size() ||
                      cloud.points[k + 1].column != point.column;
    if (first && height <= reach) {
      seen.edges.push_back(EdgeView{view_index, column, /*ceiling=*/false});
    }
    if (last && walls.ceiling_height > 0. &&
        height >= num_heights - 1 - reach) {
      seen.edges.push_back(EdgeView{view_index, column, /*ceiling=*/true});
    }
  }
  return seen;
}

}  // namespace

WallVisibility ComputeWallVisibility(const CalibrationData& data,
                                     const std::vector<ViewPose>& views,
                                     const common::Rigid3d& laser_from_camera,
                                     const double time_offset_change,
                                     const VisibilityOptions& options) {
  std::vector<SeenFromView> seen(views.size());
  const double time_offset = data.stated_time_offset + time_offset_change;
  common::ParallelForStrided(
      options.num_threads, views.size(), [&](const size_t k, int) {
        seen[k] = SeeFromView(data, views[k], static_cast<int>(k),
                              laser_from_camera, time_offset, options);
      });
  WallVisibility visibility;
  const int64_t num_heights = static_cast<int64_t>(data.walls.heights.size());
  std::unordered_map<int64_t, size_t> slot;
  std::vector<WallPointViews> all;
  std::vector<float> depths;
  for (size_t k = 0; k < seen.size(); ++k) {
    for (const auto& [column, height] : seen[k].points) {
      const int64_t key = column * num_heights + height;
      const auto [it, inserted] = slot.emplace(key, all.size());
      if (inserted) {
        WallPointViews& point = all.emplace_back();
        const thermal::WallColumn& wall = data.walls.columns[column];
        point.position = Eigen::Vector3d(wall.position.x(), wall.position.y(),
                                         data.walls.heights[height]);
        point.column = column;
        point.height = height;
      }
      all[it->second].views.push_back(static_cast<int>(k));
    }
    depths.insert(depths.end(), seen[k].depths.begin(), seen[k].depths.end());
    visibility.edges.insert(visibility.edges.end(), seen[k].edges.begin(),
                            seen[k].edges.end());
    seen[k] = SeenFromView();
  }
  for (WallPointViews& point : all) {
    if (point.views.size() >= 2) visibility.points.push_back(std::move(point));
  }
  if (!depths.empty()) {
    std::nth_element(depths.begin(), depths.begin() + depths.size() / 2,
                     depths.end());
    visibility.median_depth = depths[depths.size() / 2];
  }
  return visibility;
}

}  // namespace calibration
}  // namespace thermal_slam
