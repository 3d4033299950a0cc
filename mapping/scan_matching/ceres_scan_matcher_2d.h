#ifndef THERMAL_SLAM_MAPPING_SCAN_MATCHING_CERES_SCAN_MATCHER_2D_H_
#define THERMAL_SLAM_MAPPING_SCAN_MATCHING_CERES_SCAN_MATCHER_2D_H_

#include "Eigen/Core"
#include "absl/status/status.h"
#include "ceres/ceres.h"
#include "common/rigid_transform.h"
#include "mapping/probability_grid.h"
#include "proto/scan_matching_options.pb.h"
#include "sensor/range_data.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {

// OK if the weights are non-negative, max_num_iterations >= 1 and num_threads
// >= 1; otherwise an error naming the field.
absl::Status ValidateCeresScanMatcherOptions(
    const proto::CeresScanMatcherOptions2D& options);

// Aligns a scan to a probability grid by non-linear least squares (Hess et al.
// 2016, Sec. IV-A, eq. (CS)): minimize sum_k (1 - M_smooth(T p_k))^2, with
// M_smooth the bicubic interpolation of the grid's probabilities, plus
// quadratic penalties keeping the translation near 'target_translation' and the
// rotation near the initial estimate's.
class CeresScanMatcher2D {
 public:
  explicit CeresScanMatcher2D(const proto::CeresScanMatcherOptions2D& options);

  // 'point_cloud' in the gravity-aligned laser frame; poses map it into the
  // grid's frame. 'summary' may be null.
  void Match(const Eigen::Vector2d& target_translation,
             const common::Rigid2d& initial_pose_estimate,
             const sensor::PointCloud& point_cloud, const ProbabilityGrid& grid,
             common::Rigid2d* pose_estimate,
             ceres::Solver::Summary* summary) const;

  // Curvature of the occupied-space cost F(x, y) = sum_k r_k^2 (the residuals
  // of Match, same scaling) in translation at 'pose', by central second
  // differences with step 'step' (m). Unlike J^T J this stays meaningful where
  // points sit on the peaks of the smoothed grid (zero gradient, large
  // curvature); a direction along which sliding the scan does not change the
  // cost (two parallel walls) has a near-zero eigenvalue.
  Eigen::Matrix2d TranslationCostHessian(const common::Rigid2d& pose,
                                         const sensor::PointCloud& point_cloud,
                                         const ProbabilityGrid& grid,
                                         double step) const;

 private:
  const proto::CeresScanMatcherOptions2D options_;
  ceres::Solver::Options ceres_solver_options_;
};

}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_SCAN_MATCHING_CERES_SCAN_MATCHER_2D_H_
