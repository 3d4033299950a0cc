#ifndef THERMAL_SLAM_THERMAL_SLAM_REGISTRATION_POINT_TO_PLANE_ICP_H_
#define THERMAL_SLAM_THERMAL_SLAM_REGISTRATION_POINT_TO_PLANE_ICP_H_

#include "common/rigid_transform.h"
#include "proto/monitor_options.pb.h"
#include "thermal_slam/registration/wall_cloud.h"
#include "thermal_slam/registration/wall_cloud_index.h"

namespace thermal_slam {
namespace registration {

struct IcpResult {
  common::Rigid2d target_from_source;
  int iterations = 0;  // over all stages
  // Over the source points after the last iteration: the fraction with a
  // compatible target point within inlier_distance, and the RMS of their
  // point-to-plane distances (m).
  double fitness = 0.;
  double rms = 0.;
  int num_inliers = 0;
  // Smallest eigenvalue of sum n n^T over the inliers' target normals,
  // divided by their number: how well the walls fix the weakest direction.
  double constraint = 0.;
  Eigen::Vector2d weakest_direction = Eigen::Vector2d::UnitX();
};

// Robust point-to-plane ICP in the plane (Chen & Medioni 1992; Low 2004 for
// the linearisation): minimises sum_i rho(n_i . (R p_i + t - q_i)) over (x, y,
// yaw), q_i the nearest target point with a compatible normal n_i, rho the
// Huber loss solved by iteratively reweighted Gauss-Newton. One stage per
// options.icp_max_correspondence_distances entry (coarse to fine).
IcpResult AlignPointToPlane(const WallCloud& source,
                            const WallCloudIndex& target,
                            const common::Rigid2d& initial_target_from_source,
                            const proto::MonitorRegistrationOptions& options);

// Fitness and RMS of 'source' moved by 'target_from_source' (as in
// IcpResult).
void EvaluateAlignment(const WallCloud& source, const WallCloudIndex& target,
                       const common::Rigid2d& target_from_source,
                       const proto::MonitorRegistrationOptions& options,
                       IcpResult* result);

}  // namespace registration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_REGISTRATION_POINT_TO_PLANE_ICP_H_
