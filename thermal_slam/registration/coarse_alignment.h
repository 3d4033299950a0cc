#ifndef THERMAL_SLAM_THERMAL_SLAM_REGISTRATION_COARSE_ALIGNMENT_H_
#define THERMAL_SLAM_THERMAL_SLAM_REGISTRATION_COARSE_ALIGNMENT_H_

#include <optional>

#include "common/rigid_transform.h"
#include "proto/monitor_options.pb.h"
#include "thermal_slam/registration/wall_cloud.h"

namespace thermal_slam {
namespace registration {

struct CoarseAlignment {
  common::Rigid2d target_from_source;
  // Mean occupancy probability of the grid under the moved source points.
  double score = 0.;
};

// Global initialisation without a prior: the target's points are drawn into a
// probability grid (cell options.coarse_resolution, blurred by
// coarse_blur_cells), and the branch-and-bound correlative matcher of the
// loop closures (mapping/scan_matching/fast_correlative_scan_matcher_2d.h,
// Hess et al. 2016) searches every x, y over the grid and every yaw for the
// source's points (thinned to coarse_voxel_size, centred on their mean so the
// angular step is as coarse as the cloud's radius allows). Nothing when no
// pose reaches a score above zero or either cloud is empty.
std::optional<CoarseAlignment> AlignCoarse(
    const WallCloud& source, const WallCloud& target,
    const proto::MonitorRegistrationOptions& options);

}  // namespace registration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_REGISTRATION_COARSE_ALIGNMENT_H_
