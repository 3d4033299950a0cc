#include "thermal_slam/registration/wall_cloud.h"

#include <array>
#include <cmath>
#include <map>

#include "common/math.h"

namespace thermal_slam {
namespace registration {
namespace {

constexpr int kNumNormalOctants = 8;
// A cell's summed normals must keep at least this fraction of their count to
// count as one surface (not two faces averaged away).
constexpr double kMinNormalAgreement = 0.5;

int NormalOctant(const Eigen::Vector2d& normal) {
  const double angle = std::atan2(normal.y(), normal.x()) + common::kPi;
  const int octant = static_cast<int>(
      std::floor(angle / (2. * common::kPi) * kNumNormalOctants));
  return std::min(std::max(octant, 0), kNumNormalOctants - 1);
}

}  // namespace

WallCloud ThinWallCloud(const WallCloud& cloud, const double voxel_size) {
  struct Cell {
    Eigen::Vector2d position_sum = Eigen::Vector2d::Zero();
    Eigen::Vector2d normal_sum = Eigen::Vector2d::Zero();
    int count = 0;
  };
  std::map<std::array<int64_t, 3>, Cell> cells;
  for (size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector2d& p = cloud.points[i];
    const Eigen::Vector2d& n = cloud.normals[i];
    if (!p.allFinite() || !n.allFinite() || n.squaredNorm() < 1e-12) continue;
    const std::array<int64_t, 3> key{
        static_cast<int64_t>(std::floor(p.x() / voxel_size)),
        static_cast<int64_t>(std::floor(p.y() / voxel_size)), NormalOctant(n)};
    Cell& cell = cells[key];
    cell.position_sum += p;
    cell.normal_sum += n.normalized();
    ++cell.count;
  }
  WallCloud thinned;
  thinned.points.reserve(cells.size());
  thinned.normals.reserve(cells.size());
  for (const auto& [key, cell] : cells) {
    if (cell.normal_sum.norm() < kMinNormalAgreement * cell.count) continue;
    thinned.points.push_back(cell.position_sum / cell.count);
    thinned.normals.push_back(cell.normal_sum.normalized());
  }
  return thinned;
}

WallCloud TransformWallCloud(const WallCloud& cloud,
                             const common::Rigid2d& transform) {
  WallCloud moved;
  moved.points.reserve(cloud.size());
  moved.normals.reserve(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) {
    moved.points.push_back(transform * cloud.points[i]);
    moved.normals.push_back(transform.rotation() * cloud.normals[i]);
  }
  return moved;
}

}  // namespace registration
}  // namespace thermal_slam
