#ifndef THERMAL_SLAM_THERMAL_SLAM_REGISTRATION_WALL_CLOUD_H_
#define THERMAL_SLAM_THERMAL_SLAM_REGISTRATION_WALL_CLOUD_H_

#include <vector>

#include "Eigen/Core"
#include "common/rigid_transform.h"

namespace thermal_slam {
namespace registration {

// Wall points seen from above: x, y and the horizontal unit normal (pointing
// to the side the surface was seen from). Registration works on these; the
// ground is planar, so height carries no information about x, y, yaw.
struct WallCloud {
  std::vector<Eigen::Vector2d> points;
  std::vector<Eigen::Vector2d> normals;  // unit, one per point

  size_t size() const { return points.size(); }
};

// One point per occupied (x, y) cell of side 'voxel_size' and normal octant:
// the mean position and the normalised mean normal (the two faces of a thin
// wall stay apart because their normals fall into different octants). Cells
// whose normals cancel out are dropped. Deterministic (cells in key order).
WallCloud ThinWallCloud(const WallCloud& cloud, double voxel_size);

// Every point and normal moved by 'transform'.
WallCloud TransformWallCloud(const WallCloud& cloud,
                             const common::Rigid2d& transform);

}  // namespace registration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_REGISTRATION_WALL_CLOUD_H_
