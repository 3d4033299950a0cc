#include "thermal_slam/registration/wall_cloud_index.h"

#include <vector>

#include "common/kd_tree.h"

namespace thermal_slam {
namespace registration {
namespace {

// Neighbours examined per query: enough to step past the other face of a
// thin wall and a few points of a crossing wall.
constexpr size_t kNumCandidates = 8;

using Adaptor = common::PointsAdaptor<Eigen::Vector2d, double>;

}  // namespace

struct WallCloudIndex::Tree {
  explicit Tree(const WallCloud* cloud)
      : adaptor{&cloud->points},
        index(2, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}
  Adaptor adaptor;
  common::KdTree<Adaptor, double, 2> index;
};

WallCloudIndex::WallCloudIndex(const WallCloud* cloud) : cloud_(cloud) {
  if (!cloud_->points.empty()) tree_ = std::make_unique<Tree>(cloud_);
}

WallCloudIndex::~WallCloudIndex() = default;

std::optional<size_t> WallCloudIndex::FindCompatible(
    const Eigen::Vector2d& point, const Eigen::Vector2d& normal,
    const double max_distance, const double min_normal_cosine) const {
  if (tree_ == nullptr) return std::nullopt;
  const size_t k = std::min(kNumCandidates, cloud_->points.size());
  uint32_t indices[kNumCandidates];
  double distances_squared[kNumCandidates];
  const size_t found =
      tree_->index.knnSearch(point.data(), k, indices, distances_squared);
  const double max_squared = max_distance * max_distance;
  // knnSearch returns the neighbours nearest first.
  for (size_t i = 0; i < found; ++i) {
    if (distances_squared[i] > max_squared) break;
    if (cloud_->normals[indices[i]].dot(normal) >= min_normal_cosine) {
      return indices[i];
    }
  }
  return std::nullopt;
}

}  // namespace registration
}  // namespace thermal_slam
