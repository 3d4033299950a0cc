#ifndef THERMAL_SLAM_COMMON_KD_TREE_H_
#define THERMAL_SLAM_COMMON_KD_TREE_H_

#include <cstddef>
#include <vector>

#include "nanoflann.hpp"

namespace thermal_slam {
namespace common {

// What a point's coordinates are, for PointsAdaptor: the point itself (an
// Eigen vector) or its 'position' member.
struct PointItself {
  template <typename Point>
  const Point& operator()(const Point& point) const {
    return point;
  }
};
struct PointPosition {
  template <typename Point>
  const auto& operator()(const Point& point) const {
    return point.position;
  }
};

// nanoflann's dataset adaptor over a std::vector of points, reading
// coordinate 'dim' of Coordinates()(point) as a Scalar. It holds a pointer:
// the vector must outlive the tree and not change while it is used. No
// bounding box is given, so nanoflann computes it.
template <typename Point, typename Scalar, typename Coordinates = PointItself>
struct PointsAdaptor {
  const std::vector<Point>* points;

  size_t kdtree_get_point_count() const { return points->size(); }
  Scalar kdtree_get_pt(const size_t i, const size_t dim) const {
    return static_cast<Scalar>(Coordinates()((*points)[i])[dim]);
  }
  template <class BoundingBox>
  bool kdtree_get_bbox(BoundingBox& /*box*/) const {
    return false;
  }
};

// A static k-d tree with the Euclidean metric over the first kDims
// coordinates of an adaptor's points.
template <typename Adaptor, typename Scalar, int kDims>
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<Scalar, Adaptor>, Adaptor, kDims>;

}  // namespace common
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_COMMON_KD_TREE_H_
