#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_WALL_TEXTURE_MAP_FOR_TESTING_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_WALL_TEXTURE_MAP_FOR_TESTING_H_

// Test helper (header only) for the tests of WallTextureMap's derivatives.

#include <cmath>

#include "Eigen/Core"

namespace thermal_slam {
namespace thermal {
namespace testing {

// Whether the horizontal 'position' is at least 'margin' (m) from the lines
// through the centres of 'voxel_size' voxels, where WallTextureMap's
// interpolation changes its set of voxels and its gradient jumps.
inline bool InsideAnInterpolationCell(const Eigen::Vector2f& position,
                                      double voxel_size, double margin) {
  for (int axis = 0; axis < 2; ++axis) {
    const double f = position[axis] / voxel_size - 0.5;
    const double fraction = f - std::floor(f);
    if (fraction < margin / voxel_size || fraction > 1. - margin / voxel_size) {
      return false;
    }
  }
  return true;
}

}  // namespace testing
}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_WALL_TEXTURE_MAP_FOR_TESTING_H_
