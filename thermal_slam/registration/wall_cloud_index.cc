#include "thermal_slam/registration/wall_cloud_index.h"

#include <vector>

#include "nanoflann.hpp"

namespace thermal_slam {
namespace registration {
namespace {

// Neighbours examined per query: enough to step past the other face of a
// thin wall and a few points of a crossing wall.
constexpr size_t kNumCandidates = 8;

struct Adaptor {
  const WallCloud* cloud;
  size_t kdtree_get_point_count() const { return cloud->points.size(); }
  double kdtree_get_pt(size_t i, size_t dim) const {
    return cloud->points[i][dim];
  }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};

}  // namespace

struct WallCloudIndex::Tree {
  explicit Tree(const WallCloud* cloud)
      : adaptor{cloud},
        index(2, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}
  Adaptor adaptor;
  nanoflann::KDTreeSingleIndexAdaptor<
      nanoflann::L2_Simple_Adaptor<double, Adaptor>, Adaptor, 2>
      index;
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
