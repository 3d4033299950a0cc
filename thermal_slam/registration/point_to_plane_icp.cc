#include "thermal_slam/registration/point_to_plane_icp.h"

#include <cmath>

#include "Eigen/Dense"
#include "Eigen/Eigenvalues"
#include "common/math.h"

namespace thermal_slam {
namespace registration {
namespace {

// Levenberg damping relative to the normal matrix's trace: keeps the step
// finite along directions the walls do not constrain (a corridor's axis).
constexpr double kRelativeDamping = 1e-6;

Eigen::Vector2d Perpendicular(const Eigen::Vector2d& v) {
  return Eigen::Vector2d(-v.y(), v.x());
}

}  // namespace

void EvaluateAlignment(const WallCloud& source, const WallCloudIndex& target,
                       const common::Rigid2d& target_from_source,
                       const proto::MonitorRegistrationOptions& options,
                       IcpResult* result) {
  const double min_cosine =
      std::cos(common::DegToRad(options.max_normal_angle_degrees()));
  double sum_squared = 0.;
  int inliers = 0;
  Eigen::Matrix2d normal_moments = Eigen::Matrix2d::Zero();
  for (size_t i = 0; i < source.size(); ++i) {
    const Eigen::Vector2d p = target_from_source * source.points[i];
    const Eigen::Vector2d n = target_from_source.rotation() * source.normals[i];
    const std::optional<size_t> match =
        target.FindCompatible(p, n, options.inlier_distance(), min_cosine);
    if (!match) continue;
    const double r =
        target.cloud().normals[*match].dot(p - target.cloud().points[*match]);
    sum_squared += r * r;
    ++inliers;
    const Eigen::Vector2d& target_normal = target.cloud().normals[*match];
    normal_moments += target_normal * target_normal.transpose();
  }
  if (inliers > 0) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(normal_moments /
                                                                inliers);
    result->constraint = solver.eigenvalues()(0);
    result->weakest_direction = solver.eigenvectors().col(0);
  }
  result->num_inliers = inliers;
  result->fitness =
      source.size() == 0 ? 0. : static_cast<double>(inliers) / source.size();
  result->rms = inliers == 0 ? 0. : std::sqrt(sum_squared / inliers);
}

IcpResult AlignPointToPlane(const WallCloud& source,
                            const WallCloudIndex& target,
                            const common::Rigid2d& initial_target_from_source,
                            const proto::MonitorRegistrationOptions& options) {
  IcpResult result;
  Eigen::Vector2d translation = initial_target_from_source.translation();
  double yaw = initial_target_from_source.normalized_angle();
  const double min_cosine =
      std::cos(common::DegToRad(options.max_normal_angle_degrees()));
  const double convergence_rotation =
      common::DegToRad(options.icp_convergence_rotation_degrees());
  for (const double max_distance : options.icp_max_correspondence_distances()) {
    for (int iteration = 0; iteration < options.icp_max_iterations();
         ++iteration) {
      ++result.iterations;
      const Eigen::Rotation2Dd rotation(yaw);
      Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
      Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
      int pairs = 0;
      for (size_t i = 0; i < source.size(); ++i) {
        const Eigen::Vector2d rotated = rotation * source.points[i];
        const Eigen::Vector2d p = rotated + translation;
        const std::optional<size_t> match = target.FindCompatible(
            p, rotation * source.normals[i], max_distance, min_cosine);
        if (!match) continue;
        const Eigen::Vector2d& n = target.cloud().normals[*match];
        const double r = n.dot(p - target.cloud().points[*match]);
        // d r / d (tx, ty, yaw).
        const Eigen::Vector3d jacobian(n.x(), n.y(),
                                       n.dot(Perpendicular(rotated)));
        // Huber weight (IRLS): 1 inside the knee, knee / |r| outside.
        const double weight = std::abs(r) <= options.huber_scale()
                                  ? 1.
                                  : options.huber_scale() / std::abs(r);
        hessian += weight * jacobian * jacobian.transpose();
        gradient += weight * jacobian * r;
        ++pairs;
      }
      if (pairs < 3) break;
      hessian +=
          kRelativeDamping * hessian.trace() * Eigen::Matrix3d::Identity();
      const Eigen::Vector3d step = -hessian.ldlt().solve(gradient);
      if (!step.allFinite()) break;
      translation += step.head<2>();
      yaw = common::NormalizeAngleDifference(yaw + step.z());
      if (step.head<2>().norm() < options.icp_convergence_translation() &&
          std::abs(step.z()) < convergence_rotation) {
        break;
      }
    }
  }
  result.target_from_source = common::Rigid2d(translation, yaw);
  EvaluateAlignment(source, target, result.target_from_source, options,
                    &result);
  return result;
}

}  // namespace registration
}  // namespace thermal_slam
