#ifndef THERMAL_SLAM_MAPPING_POSE_GRAPH_SPA_COST_FUNCTION_2D_H_
#define THERMAL_SLAM_MAPPING_POSE_GRAPH_SPA_COST_FUNCTION_2D_H_

#include <array>
#include <cmath>

#include "ceres/ceres.h"
#include "common/math.h"
#include "common/rigid_transform.h"
#include "mapping/pose_graph/constraint.h"

namespace thermal_slam {
namespace mapping {

// Planar poses in Ceres parameter blocks are double[3]: {x, y, theta}.
inline std::array<double, 3> ToPoseBlock(const common::Rigid2d& pose) {
  return {pose.translation().x(), pose.translation().y(),
          pose.rotation().angle()};
}
inline common::Rigid2d FromPoseBlock(const double* pose) {
  return common::Rigid2d({pose[0], pose[1]},
                         common::NormalizeAngleDifference(pose[2]));
}

// The pose of 'end' in the frame of 'start', both {x, y, theta} blocks, as
// {x, y, theta} with the angle normalised to [-pi, pi].
template <typename T>
std::array<T, 3> RelativePose2D(const T* const start, const T* const end) {
  using std::cos;
  using std::sin;
  const T cos_theta = cos(start[2]);
  const T sin_theta = sin(start[2]);
  const T dx = end[0] - start[0];
  const T dy = end[1] - start[1];
  return {cos_theta * dx + sin_theta * dy, -sin_theta * dx + cos_theta * dy,
          common::NormalizeAngleDifference(end[2] - start[2])};
}

// Sparse pose adjustment residual (Konolige et al. 2010; Hess et al. 2016,
// eq. (3)-(5)): the difference between the measured relative pose zbar_ij and
// the relative pose of node j in submap i's frame implied by the current
// estimates, scaled by the translation and rotation weights.
//
// Optionally the translation error along one unit direction 'weak_direction'
// (in the start frame) is scaled by 'weak_scale' on top: where local SLAM's
// scan fixed nothing along a corridor, its relative pose should not hold the
// node there against other evidence.
class SpaCostFunction2D {
 public:
  explicit SpaCostFunction2D(
      const Constraint::Pose& observed,
      const Eigen::Vector2d& weak_direction = Eigen::Vector2d::Zero(),
      const double weak_scale = 1.)
      : observed_(ToPoseBlock(observed.zbar_ij.ToRigid2())),
        translation_weight_(observed.translation_weight),
        rotation_weight_(observed.rotation_weight),
        weak_direction_(weak_direction),
        weak_reduction_(1. - weak_scale) {}

  // A cost function over the parameter blocks (start pose, end pose).
  static ceres::CostFunction* Create(
      const Constraint::Pose& observed,
      const Eigen::Vector2d& weak_direction = Eigen::Vector2d::Zero(),
      const double weak_scale = 1.) {
    return new ceres::AutoDiffCostFunction<SpaCostFunction2D, 3, 3, 3>(
        new SpaCostFunction2D(observed, weak_direction, weak_scale));
  }

  // The translational (2) and the rotational (1) residuals alone, so that
  // each can get its own robust loss.
  static ceres::CostFunction* CreateTranslation(
      const Constraint::Pose& observed);
  static ceres::CostFunction* CreateRotation(const Constraint::Pose& observed);

  template <typename T>
  bool operator()(const T* const start_pose, const T* const end_pose,
                  T* residual) const {
    const std::array<T, 3> relative = RelativePose2D(start_pose, end_pose);
    T error[2] = {T(observed_[0]) - relative[0], T(observed_[1]) - relative[1]};
    if (weak_reduction_ != 0.) {
      const T along =
          weak_direction_.x() * error[0] + weak_direction_.y() * error[1];
      error[0] -= weak_reduction_ * along * weak_direction_.x();
      error[1] -= weak_reduction_ * along * weak_direction_.y();
    }
    residual[0] = translation_weight_ * error[0];
    residual[1] = translation_weight_ * error[1];
    residual[2] = rotation_weight_ * common::NormalizeAngleDifference(
                                         T(observed_[2]) - relative[2]);
    return true;
  }

 private:
  const std::array<double, 3> observed_;
  const double translation_weight_;
  const double rotation_weight_;
  const Eigen::Vector2d weak_direction_;
  const double weak_reduction_;  // 1 - weak_scale
};

// Residuals [kBegin, kBegin + kSize) of SpaCostFunction2D.
template <int kBegin, int kSize>
class SpaCostFunction2DPart {
 public:
  explicit SpaCostFunction2DPart(const Constraint::Pose& observed)
      : full_(observed) {}

  template <typename T>
  bool operator()(const T* const start_pose, const T* const end_pose,
                  T* residual) const {
    T all[3];
    full_(start_pose, end_pose, all);
    for (int i = 0; i < kSize; ++i) residual[i] = all[kBegin + i];
    return true;
  }

 private:
  const SpaCostFunction2D full_;
};

inline ceres::CostFunction* SpaCostFunction2D::CreateTranslation(
    const Constraint::Pose& observed) {
  return new ceres::AutoDiffCostFunction<SpaCostFunction2DPart<0, 2>, 2, 3, 3>(
      new SpaCostFunction2DPart<0, 2>(observed));
}

inline ceres::CostFunction* SpaCostFunction2D::CreateRotation(
    const Constraint::Pose& observed) {
  return new ceres::AutoDiffCostFunction<SpaCostFunction2DPart<2, 1>, 1, 3, 3>(
      new SpaCostFunction2DPart<2, 1>(observed));
}

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_POSE_GRAPH_SPA_COST_FUNCTION_2D_H_
