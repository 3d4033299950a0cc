#ifndef THERMAL_SLAM_THERMAL_SLAM_REGISTRATION_SESSION_REGISTRATION_H_
#define THERMAL_SLAM_THERMAL_SLAM_REGISTRATION_SESSION_REGISTRATION_H_

#include <string>

#include "absl/status/status.h"
#include "common/rigid_transform.h"
#include "proto/monitor_options.pb.h"
#include "thermal_slam/registration/wall_cloud.h"

namespace thermal_slam {
namespace registration {

struct RegistrationResult {
  // Maps the session's map frame into the site frame.
  common::Rigid2d site_from_session;
  double coarse_score = 0.;
  double fitness = 0.;  // inlier fraction of the session's thinned points
  double rms = 0.;      // m, of the inliers' point-to-plane distances
  int num_points = 0;   // session points used (thinned)
  int iterations = 0;
  double constraint = 0.;  // see IcpResult::constraint
  // False with a human-readable reason when the session does not register.
  bool accepted = false;
  std::string reason;
};

// Checks the registration options (positive sizes, a non-empty, decreasing
// list of correspondence distances, fractions in range); errors name the key.
absl::Status ValidateRegistrationOptions(
    const proto::MonitorRegistrationOptions& options);

// Aligns a session's wall points to the site's, geometry only: coarse global
// search (coarse_alignment.h) then robust point-to-plane ICP
// (point_to_plane_icp.h). Refused (accepted = false) when the coarse score,
// the fitness, the RMS or the constraint (walls in one direction only: the
// session could slide along them) misses its threshold; the reason gives the
// measured value and the threshold.
RegistrationResult RegisterSession(
    const WallCloud& session, const WallCloud& site,
    const proto::MonitorRegistrationOptions& options);

}  // namespace registration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_REGISTRATION_SESSION_REGISTRATION_H_
