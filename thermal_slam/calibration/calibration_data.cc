#include "thermal_slam/calibration/calibration_data.h"

#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace thermal_slam {
namespace calibration {
namespace {

using Cell = std::pair<int64_t, int64_t>;

// Normals within this angle face the same way.
constexpr double kMinNormalDot = 0.7071;

Cell CellOf(const Eigen::Vector2f& position, const double spacing) {
  return {static_cast<int64_t>(std::floor(position.x() / spacing)),
          static_cast<int64_t>(std::floor(position.y() / spacing))};
}

}  // namespace

void LinkWallColumns(const double spacing, WallModel* walls) {
  std::multimap<Cell, int> grid;
  for (int c = 0; c < static_cast<int>(walls->columns.size()); ++c) {
    grid.emplace(CellOf(walls->columns[c].position, spacing), c);
  }
  walls->neighbours.assign(walls->columns.size(), {-1, -1});
  for (int c = 0; c < static_cast<int>(walls->columns.size()); ++c) {
    const thermal::WallColumn& column = walls->columns[c];
    const Eigen::Vector2f tangent(-column.normal.y(), column.normal.x());
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector2f target =
          column.position +
          static_cast<float>((side == 0 ? -1. : 1.) * spacing) * tangent;
      const Cell centre = CellOf(target, spacing);
      double best = 0.5 * spacing;
      for (int64_t dx = -1; dx <= 1; ++dx) {
        for (int64_t dy = -1; dy <= 1; ++dy) {
          const auto range =
              grid.equal_range({centre.first + dx, centre.second + dy});
          for (auto it = range.first; it != range.second; ++it) {
            const thermal::WallColumn& other = walls->columns[it->second];
            const double distance = (other.position - target).norm();
            if (it->second == c || distance > best ||
                other.normal.dot(column.normal) < kMinNormalDot) {
              continue;
            }
            best = distance;
            walls->neighbours[c][side] = it->second;
          }
        }
      }
    }
  }
}

}  // namespace calibration
}  // namespace thermal_slam
