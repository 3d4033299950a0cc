#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_RESIDUAL_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_RESIDUAL_H_

#include <memory>
#include <optional>
#include <vector>

#include "Eigen/Core"
#include "ceres/ceres.h"
#include "common/kd_tree.h"
#include "common/rigid_transform.h"
#include "proto/thermal_options.pb.h"
#include "thermal_slam/thermal/thermal_cloud.h"

namespace thermal_slam {
namespace thermal {

// One point pair between the clouds of nodes i and j: point a of node i (its
// frame) and its partner b in node j (its frame) with j's wall normal and
// j's temperature field linearised at b, T_j(p) ~ T_b + g . (p - b).
struct ThermalCorrespondence {
  Eigen::Vector3d a;
  double temperature_a;
  Eigen::Vector3d b;
  Eigen::Vector2d normal_b;    // horizontal unit normal in j's frame
  Eigen::Vector3d gradient_b;  // degC per m in j's frame
  double temperature_b;
};

// The residuals of one correspondence over the planar poses {x, y, theta} of
// nodes i and j (global frame): with a' = T_j^-1 T_i a and d = a' - b,
//   r0 = normal_weight * n . d_xy            (point to wall plane)
//   r1 = tangential_weight * t . d_xy        (along the wall, t = n rotated
//                                             by 90 degrees)
//   r2 = temperature_weight * (T_b + g . d - T_a)
// The temperature term is differentiable in the poses through g: it slides a
// along the wall to where j's field has a's temperature (the method's
// ||T(x_i) - T(x_j)|| term, Lee, Cho, Myung).
class ThermalPairCost {
 public:
  ThermalPairCost(const ThermalCorrespondence& correspondence,
                  double normal_weight, double tangential_weight,
                  double temperature_weight)
      : c_(correspondence),
        normal_weight_(normal_weight),
        tangential_weight_(tangential_weight),
        temperature_weight_(temperature_weight) {}

  template <typename T>
  bool operator()(const T* const pose_i, const T* const pose_j,
                  T* residuals) const {
    const T ci = cos(pose_i[2]);
    const T si = sin(pose_i[2]);
    const T wx = ci * c_.a.x() - si * c_.a.y() + pose_i[0];
    const T wy = si * c_.a.x() + ci * c_.a.y() + pose_i[1];
    const T cj = cos(pose_j[2]);
    const T sj = sin(pose_j[2]);
    const T dx_w = wx - pose_j[0];
    const T dy_w = wy - pose_j[1];
    // Into j's frame.
    const T ax = cj * dx_w + sj * dy_w;
    const T ay = -sj * dx_w + cj * dy_w;
    const T dx = ax - c_.b.x();
    const T dy = ay - c_.b.y();
    const double dz = c_.a.z() - c_.b.z();
    const double nx = c_.normal_b.x();
    const double ny = c_.normal_b.y();
    residuals[0] = normal_weight_ * (nx * dx + ny * dy);
    residuals[1] = tangential_weight_ * (-ny * dx + nx * dy);
    residuals[2] =
        temperature_weight_ *
        (c_.temperature_b + c_.gradient_b.x() * dx + c_.gradient_b.y() * dy +
         c_.gradient_b.z() * dz - c_.temperature_a);
    return true;
  }

  static ceres::CostFunction* Create(const ThermalCorrespondence& c,
                                     double normal_weight,
                                     double tangential_weight,
                                     double temperature_weight) {
    return new ceres::AutoDiffCostFunction<ThermalPairCost, 3, 3, 3>(
        new ThermalPairCost(c, normal_weight, tangential_weight,
                            temperature_weight));
  }

 private:
  const ThermalCorrespondence c_;
  const double normal_weight_;
  const double tangential_weight_;
  const double temperature_weight_;
};

// Nearest-neighbour search over one node's thermal cloud (nanoflann k-d trees)
// and the spatial temperature gradient of its points, each fitted when first
// asked for (a search uses a few hundred of a cloud's thousands of points).
// Not thread-safe (gradient() fills a cache).
class ThermalCloudIndex {
 public:
  // 'temperature_scale' (m per degC) weighs temperature in the joint search;
  // gradients are least-squares fits over 'gradient_neighbours' neighbours in
  // the wall plane (horizontal tangent and vertical).
  ThermalCloudIndex(std::shared_ptr<const ThermalCloud> cloud,
                    double temperature_scale, int gradient_neighbours);
  ~ThermalCloudIndex();

  // The point of this cloud nearest to (p, temperature) in
  // (x, y, z, temperature_scale * T), if within 'max_distance'; its index.
  std::optional<int> FindNearest(const Eigen::Vector3d& p, double temperature,
                                 double max_distance) const;

  // The point nearest to 'p' by position alone, if within 'max_distance'.
  std::optional<int> FindNearestPosition(const Eigen::Vector3d& p,
                                         double max_distance) const;

  const ThermalCloud& cloud() const { return *cloud_; }
  const Eigen::Vector3d& gradient(int i) const;

 private:
  using Adaptor = common::PointsAdaptor<Eigen::Vector4f, float>;
  using Tree = common::KdTree<Adaptor, float, 4>;
  // A 3D tree over positions only, for the gradient fits.
  using PositionAdaptor =
      common::PointsAdaptor<ThermalPoint, float, common::PointPosition>;
  using PositionTree = common::KdTree<PositionAdaptor, float, 3>;

  Eigen::Vector3d FitGradient(int i) const;
  // Builds position_tree_ on first use.
  const PositionTree& position_tree() const;

  std::shared_ptr<const ThermalCloud> cloud_;
  const double temperature_scale_;
  const int gradient_neighbours_;
  std::vector<Eigen::Vector4f> features_;
  std::unique_ptr<Adaptor> adaptor_;
  std::unique_ptr<Tree> tree_;
  // Built by the first gradient() call.
  mutable std::unique_ptr<PositionAdaptor> position_adaptor_;
  mutable std::unique_ptr<PositionTree> position_tree_;
  mutable std::vector<Eigen::Vector3d> gradients_;
  mutable std::vector<bool> has_gradient_;
};

// Options of FindOffsetAlong (proto ThermalResidualOptions.unconstrained_*).
struct OffsetSearchOptions {
  double window;     // m: offsets in [-window, window]
  double step;       // m, > 0
  double radius;     // m: a point's partner is the nearest by position within
  int min_partners;  // an offset needs this many points with a partner
};

// A 1-D search for where node j's cloud (behind 'index') lies along a
// corridor relative to node i, whose scans fixed nothing along it: the offset
// along 'direction' (unit, j's frame) that best aligns the temperatures of
// 'points' (of node i, its frame) once moved into j's frame by 'j_from_i' and
// the offset. Each point is compared with its partner, the point of j nearest
// by position within options.radius; the score is the mean absolute
// temperature difference over the points with a partner, at least
// options.min_partners of them (consecutive corridor nodes can share only a
// few metres of wall). The smallest offset of equal scores wins; 0 if no
// offset has enough partners.
double FindOffsetAlong(const std::vector<ThermalPoint>& points,
                       const common::Rigid2d& j_from_i,
                       const Eigen::Vector2d& direction,
                       const ThermalCloudIndex& index,
                       const OffsetSearchOptions& options);

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_RESIDUAL_H_
