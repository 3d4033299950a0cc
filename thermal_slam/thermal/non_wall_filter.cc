#include "thermal_slam/thermal/non_wall_filter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "absl/container/flat_hash_map.h"

namespace thermal_slam {
namespace thermal {
namespace {

using Cell = std::array<int32_t, 2>;

Cell CellOf(const Eigen::Vector3f& p, double inverse_size) {
  return Cell{static_cast<int32_t>(std::floor(p.x() * inverse_size)),
              static_cast<int32_t>(std::floor(p.y() * inverse_size))};
}

struct Column {
  std::vector<int> points;
  int tested = 0;
  int inconsistent = 0;
  int component = -1;
};

}  // namespace

NonWallFilterResult FilterNonWallPoints(
    const std::vector<ThermalMapPoint>& points, const double voxel_size,
    const proto::NonWallFilterOptions& options) {
  NonWallFilterResult result;
  const double inverse_size = 1. / voxel_size;
  absl::flat_hash_map<Cell, Column> columns;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const ThermalMapPoint& point = points[i];
    Column& column = columns[CellOf(point.position, inverse_size)];
    column.points.push_back(i);
    if (point.num_views >= 2 &&
        point.viewpoint_baseline >= options.min_viewpoint_baseline()) {
      ++column.tested;
      ++result.num_tested;
      if (point.standard_deviation > options.max_temperature_stddev()) {
        ++column.inconsistent;
        ++result.num_inconsistent;
      }
    }
  }
  // 2. Columns that fail the consistency test.
  std::vector<std::pair<Cell, Column*>> kept_columns;
  for (auto& [cell, column] : columns) {
    if (column.tested > 0 &&
        column.inconsistent >
            options.max_inconsistent_fraction() * column.tested) {
      ++result.num_dropped_columns;
      result.num_dropped_by_consistency +=
          static_cast<int>(column.points.size());
      continue;
    }
    kept_columns.emplace_back(cell, &column);
  }
  // 3. Connected components of the remaining footprint (breadth first over
  // cells within the connection distance).
  absl::flat_hash_map<Cell, Column*> remaining(kept_columns.begin(),
                                               kept_columns.end());
  const int reach = std::max(
      1, static_cast<int>(
             std::ceil(options.segment_connection_distance() * inverse_size)));
  std::sort(kept_columns.begin(), kept_columns.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  int num_components = 0;
  std::vector<bool> component_kept;
  for (auto& [seed_cell, seed_column] : kept_columns) {
    if (seed_column->component >= 0) continue;
    const int component = num_components++;
    std::vector<Cell> members{seed_cell};
    seed_column->component = component;
    Eigen::Vector2d min = Eigen::Vector2d(seed_cell[0], seed_cell[1]);
    Eigen::Vector2d max = min;
    for (size_t k = 0; k < members.size(); ++k) {
      const Cell cell = members[k];
      for (int dx = -reach; dx <= reach; ++dx) {
        for (int dy = -reach; dy <= reach; ++dy) {
          const auto it = remaining.find(Cell{cell[0] + dx, cell[1] + dy});
          if (it == remaining.end() || it->second->component >= 0) continue;
          it->second->component = component;
          members.push_back(it->first);
          const Eigen::Vector2d c(it->first[0], it->first[1]);
          min = min.cwiseMin(c);
          max = max.cwiseMax(c);
        }
      }
    }
    const double extent = ((max - min).norm() + 1.) * voxel_size;
    component_kept.push_back(extent >= options.min_segment_length());
  }
  std::vector<bool> keep(points.size(), false);
  for (const auto& [cell, column] : kept_columns) {
    if (component_kept[column->component]) {
      for (const int i : column->points) keep[i] = true;
    } else {
      result.num_dropped_by_segment += static_cast<int>(column->points.size());
    }
  }
  for (size_t i = 0; i < points.size(); ++i) {
    if (keep[i]) result.kept.push_back(points[i]);
  }
  return result;
}

}  // namespace thermal
}  // namespace thermal_slam
