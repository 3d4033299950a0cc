#ifndef THERMAL_SLAM_THERMAL_SLAM_REGISTRATION_WALL_CLOUD_INDEX_H_
#define THERMAL_SLAM_THERMAL_SLAM_REGISTRATION_WALL_CLOUD_INDEX_H_

#include <memory>
#include <optional>

#include "Eigen/Core"
#include "thermal_slam/registration/wall_cloud.h"

namespace thermal_slam {
namespace registration {

// Nearest-neighbour queries over a WallCloud's (x, y) with a normal test: a
// k-d tree (nanoflann) over the points, built once.
class WallCloudIndex {
 public:
  explicit WallCloudIndex(const WallCloud* cloud);
  ~WallCloudIndex();
  WallCloudIndex(const WallCloudIndex&) = delete;
  WallCloudIndex& operator=(const WallCloudIndex&) = delete;

  // The nearest point within 'max_distance' of 'point' whose normal makes at
  // most acos(min_normal_cosine) with 'normal' (among the nearest
  // 'num_candidates'), or nothing.
  std::optional<size_t> FindCompatible(const Eigen::Vector2d& point,
                                       const Eigen::Vector2d& normal,
                                       double max_distance,
                                       double min_normal_cosine) const;

  const WallCloud& cloud() const { return *cloud_; }

 private:
  struct Tree;
  const WallCloud* cloud_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace registration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_REGISTRATION_WALL_CLOUD_INDEX_H_
