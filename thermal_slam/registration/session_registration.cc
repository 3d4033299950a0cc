#include "thermal_slam/registration/session_registration.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "thermal_slam/registration/coarse_alignment.h"
#include "thermal_slam/registration/point_to_plane_icp.h"
#include "thermal_slam/registration/wall_cloud_index.h"

namespace thermal_slam {
namespace registration {
namespace {

absl::Status ExpectPositive(const char* key, double value) {
  if (!(value > 0.) || !std::isfinite(value)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "registration.", key, ": expected a finite number > 0, got ", value));
  }
  return absl::OkStatus();
}

absl::Status ExpectFraction(const char* key, double value) {
  if (!(value >= 0. && value <= 1.)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "registration.", key, ": expected a value in [0, 1], got ", value));
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status ValidateRegistrationOptions(
    const proto::MonitorRegistrationOptions& o) {
  for (const absl::Status& status :
       {ExpectPositive("coarse_resolution", o.coarse_resolution()),
        ExpectPositive("coarse_voxel_size", o.coarse_voxel_size()),
        ExpectFraction("coarse_min_score", o.coarse_min_score()),
        ExpectPositive("icp_voxel_size", o.icp_voxel_size()),
        ExpectPositive("huber_scale", o.huber_scale()),
        ExpectPositive("icp_convergence_translation",
                       o.icp_convergence_translation()),
        ExpectPositive("icp_convergence_rotation_degrees",
                       o.icp_convergence_rotation_degrees()),
        ExpectPositive("max_normal_angle_degrees",
                       o.max_normal_angle_degrees()),
        ExpectPositive("inlier_distance", o.inlier_distance()),
        ExpectFraction("min_fitness", o.min_fitness()),
        ExpectPositive("max_rms", o.max_rms()),
        ExpectFraction("min_constraint", o.min_constraint())}) {
    if (!status.ok()) return status;
  }
  if (o.coarse_blur_cells() < 0 || o.coarse_blur_cells() > 10) {
    return absl::InvalidArgumentError(
        absl::StrCat("registration.coarse_blur_cells: expected 0 to 10, got ",
                     o.coarse_blur_cells()));
  }
  if (o.coarse_branch_and_bound_depth() < 1 ||
      o.coarse_branch_and_bound_depth() > 16) {
    return absl::InvalidArgumentError(absl::StrCat(
        "registration.coarse_branch_and_bound_depth: expected 1 to 16, got ",
        o.coarse_branch_and_bound_depth()));
  }
  if (o.icp_max_iterations() < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("registration.icp_max_iterations: expected >= 1, got ",
                     o.icp_max_iterations()));
  }
  if (o.icp_max_correspondence_distances().empty()) {
    return absl::InvalidArgumentError(
        "registration.icp_max_correspondence_distances: expected at least "
        "one distance");
  }
  for (int i = 0; i < o.icp_max_correspondence_distances_size(); ++i) {
    const double d = o.icp_max_correspondence_distances(i);
    if (!(d > 0.) || !std::isfinite(d) ||
        (i > 0 && d > o.icp_max_correspondence_distances(i - 1))) {
      return absl::InvalidArgumentError(absl::StrCat(
          "registration.icp_max_correspondence_distances[", i + 1,
          "]: expected finite positive distances, coarse to fine (not "
          "increasing), got ",
          d));
    }
  }
  return absl::OkStatus();
}

RegistrationResult RegisterSession(
    const WallCloud& session, const WallCloud& site,
    const proto::MonitorRegistrationOptions& options) {
  RegistrationResult result;
  const WallCloud source = ThinWallCloud(session, options.icp_voxel_size());
  const WallCloud target = ThinWallCloud(site, options.icp_voxel_size());
  result.num_points = static_cast<int>(source.size());
  if (source.size() == 0) {
    result.reason = "the session has no wall points";
    return result;
  }
  if (target.size() == 0) {
    result.reason = "the site has no wall points";
    return result;
  }
  const std::optional<CoarseAlignment> coarse =
      AlignCoarse(source, target, options);
  if (!coarse) {
    result.reason = "the global search found no pose";
    return result;
  }
  result.coarse_score = coarse->score;
  result.site_from_session = coarse->target_from_source;
  if (coarse->score < options.coarse_min_score()) {
    result.reason = absl::StrFormat(
        "the best global match covers too little of the site's walls: score "
        "%.3f < registration.coarse_min_score %.3f",
        coarse->score, options.coarse_min_score());
    return result;
  }
  const WallCloudIndex index(&target);
  const IcpResult icp =
      AlignPointToPlane(source, index, coarse->target_from_source, options);
  result.site_from_session = icp.target_from_source;
  result.fitness = icp.fitness;
  result.rms = icp.rms;
  result.iterations = icp.iterations;
  if (icp.fitness < options.min_fitness()) {
    result.reason = absl::StrFormat(
        "only %.1f %% of the session's wall points lie within %.2f m of the "
        "site's walls after ICP (registration.min_fitness %.1f %%)",
        100. * icp.fitness, options.inlier_distance(),
        100. * options.min_fitness());
    return result;
  }
  if (icp.rms > options.max_rms()) {
    result.reason = absl::StrFormat(
        "point-to-plane RMS %.3f m after ICP exceeds registration.max_rms "
        "%.3f m",
        icp.rms, options.max_rms());
    return result;
  }
  result.constraint = icp.constraint;
  if (icp.constraint < options.min_constraint()) {
    result.reason = absl::StrFormat(
        "the matched walls do not fix the position along (%.2f, %.2f): only "
        "%.3f of their normals' weight lies in that direction "
        "(registration.min_constraint %.3f); the session could slide along "
        "its walls",
        icp.weakest_direction.x(), icp.weakest_direction.y(), icp.constraint,
        options.min_constraint());
    return result;
  }
  result.accepted = true;
  return result;
}

}  // namespace registration
}  // namespace thermal_slam
