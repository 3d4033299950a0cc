#include "mapping/scan_matching/ceres_scan_matcher_2d.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/options_checks.h"
#include "glog/logging.h"
#include "mapping/scan_matching/occupied_space_cost_function_2d.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {
namespace {

class TranslationDeltaCostFunction {
 public:
  TranslationDeltaCostFunction(const double weight,
                               const Eigen::Vector2d& target_translation)
      : weight_(weight), target_translation_(target_translation) {}

  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    residual[0] = weight_ * (pose[0] - target_translation_.x());
    residual[1] = weight_ * (pose[1] - target_translation_.y());
    return true;
  }

 private:
  const double weight_;
  const Eigen::Vector2d target_translation_;
};

class RotationDeltaCostFunction {
 public:
  RotationDeltaCostFunction(const double weight, const double target_angle)
      : weight_(weight), target_angle_(target_angle) {}

  template <typename T>
  bool operator()(const T* const pose, T* residual) const {
    residual[0] = weight_ * (pose[2] - target_angle_);
    return true;
  }

 private:
  const double weight_;
  const double target_angle_;
};

}  // namespace

absl::Status ValidateCeresScanMatcherOptions(
    const proto::CeresScanMatcherOptions2D& options) {
  if (absl::Status status = common::CheckFinite(
          "ceres_scan_matcher.",
          {{"occupied_space_weight", options.occupied_space_weight()},
           {"translation_weight", options.translation_weight()},
           {"rotation_weight", options.rotation_weight()}},
          /*positive=*/false);
      !status.ok()) {
    return status;
  }
  if (options.ceres_solver_options().max_num_iterations() < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "ceres_scan_matcher.ceres_solver_options.max_num_iterations: expected "
        ">= 1, got ",
        options.ceres_solver_options().max_num_iterations()));
  }
  if (options.ceres_solver_options().num_threads() < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "ceres_scan_matcher.ceres_solver_options.num_threads: expected >= 1, "
        "got ",
        options.ceres_solver_options().num_threads()));
  }
  return absl::OkStatus();
}

CeresScanMatcher2D::CeresScanMatcher2D(
    const proto::CeresScanMatcherOptions2D& options)
    : options_(options) {
  const absl::Status status = ValidateCeresScanMatcherOptions(options);
  CHECK(status.ok()) << status;
  ceres_solver_options_.use_nonmonotonic_steps =
      options.ceres_solver_options().use_nonmonotonic_steps();
  ceres_solver_options_.max_num_iterations =
      options.ceres_solver_options().max_num_iterations();
  ceres_solver_options_.num_threads =
      options.ceres_solver_options().num_threads();
  ceres_solver_options_.linear_solver_type = ceres::DENSE_QR;
  ceres_solver_options_.logging_type = ceres::SILENT;
  ceres_solver_options_.minimizer_progress_to_stdout = false;
}

void CeresScanMatcher2D::Match(const Eigen::Vector2d& target_translation,
                               const common::Rigid2d& initial_pose_estimate,
                               const sensor::PointCloud& point_cloud,
                               const ProbabilityGrid& grid,
                               common::Rigid2d* pose_estimate,
                               ceres::Solver::Summary* summary) const {
  CHECK(pose_estimate != nullptr);
  double pose[3] = {initial_pose_estimate.translation().x(),
                    initial_pose_estimate.translation().y(),
                    initial_pose_estimate.rotation().angle()};
  ceres::Problem problem;
  if (!point_cloud.empty() && options_.occupied_space_weight() > 0.) {
    // Scaled so that the weight does not depend on the number of points.
    const double scaling_factor =
        options_.occupied_space_weight() /
        std::sqrt(static_cast<double>(point_cloud.size()));
    auto* cost_function =
        new OccupiedSpaceCostFunction2D(scaling_factor, point_cloud, grid);
    problem.AddResidualBlock(cost_function, nullptr, pose);
  }
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<TranslationDeltaCostFunction, 2, 3>(
          new TranslationDeltaCostFunction(options_.translation_weight(),
                                           target_translation)),
      nullptr, pose);
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<RotationDeltaCostFunction, 1, 3>(
          new RotationDeltaCostFunction(
              options_.rotation_weight(),
              initial_pose_estimate.rotation().angle())),
      nullptr, pose);
  ceres::Solver::Summary local_summary;
  ceres::Solve(ceres_solver_options_, &problem,
               summary != nullptr ? summary : &local_summary);
  *pose_estimate = common::Rigid2d(Eigen::Vector2d(pose[0], pose[1]), pose[2]);
}

Eigen::Matrix2d CeresScanMatcher2D::TranslationCostHessian(
    const common::Rigid2d& pose, const sensor::PointCloud& point_cloud,
    const ProbabilityGrid& grid, const double step) const {
  CHECK_GT(step, 0.);
  if (point_cloud.empty()) return Eigen::Matrix2d::Zero();
  const OccupiedSpaceCostFunction2D cost_function(
      options_.occupied_space_weight() /
          std::sqrt(static_cast<double>(point_cloud.size())),
      point_cloud, grid);
  if (VLOG_IS_ON(3)) {
    std::vector<double> residuals(point_cloud.size());
    const auto cost = [&](const double dx, const double dy) {
      const double shifted[3] = {pose.translation().x() + dx,
                                 pose.translation().y() + dy,
                                 pose.rotation().angle()};
      cost_function.EvaluateResiduals(shifted, residuals.data());
      double sum = 0.;
      for (const double r : residuals) sum += r * r;
      return sum;
    };
    std::string line = "landscape";
    for (int k = -15; k <= 15; ++k)
      line += " " + std::to_string(cost(0.02 * k, 0.) - cost(0., 0.));
    VLOG(3) << line;
  }
  // costs[i][j]: the cost at the pose moved by ((i - 1) step, (j - 1) step).
  const double pose_array[3] = {pose.translation().x(), pose.translation().y(),
                                pose.rotation().angle()};
  double costs[3][3];
  cost_function.SumsOfSquaresAroundTranslation(pose_array, step, costs);
  const double h2 = step * step;
  const double center = costs[1][1];
  Eigen::Matrix2d hessian;
  hessian(0, 0) = (costs[2][1] - 2. * center + costs[0][1]) / h2;
  hessian(1, 1) = (costs[1][2] - 2. * center + costs[1][0]) / h2;
  hessian(0, 1) = hessian(1, 0) =
      (costs[2][2] - costs[2][0] - costs[0][2] + costs[0][0]) / (4. * h2);
  return hessian;
}

}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam
