#ifndef THERMAL_SLAM_THERMAL_SLAM_APP_RUN_SUMMARY_H_
#define THERMAL_SLAM_THERMAL_SLAM_APP_RUN_SUMMARY_H_

#include <string>

#include "mapping/local_trajectory_builder_2d.h"
#include "mapping/pose_graph_2d.h"

namespace thermal_slam {
namespace app {

// The local SLAM block of `thermal_slam run`'s final summary, e.g.
//   local SLAM: 3000 scans, 412 nodes
//     scans without an IMU reading (taken as level): 2 (0.1%)
//     scans skipped, too few points: 0 (0.0%)
//     static return filter: off
// With the static return filter used, its line gives the matching points
// and inserted returns it did not confirm (dropped) out of those it saw.
std::string LocalSlamSummary(
    const mapping::LocalTrajectoryBuilder2D::Statistics& statistics);

// The global SLAM lines of the summary: where the pose graph's time went, e.g.
//   global SLAM: 19 optimisations, 6.2 s solving (longest 1.9 s), 3.1 s
//   waiting for constraint searches
//   local SLAM waited 0.4 s for global SLAM (queue up to 100 nodes)
// The first waiting is the pose graph's thread's, before an optimisation
// until the background searches were done; the second is local SLAM's, on a
// full queue and at the end: large when global SLAM, not local SLAM, sets the
// pace.
std::string GlobalSlamSummary(
    const mapping::PoseGraph2D::Statistics& statistics);

}  // namespace app
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_APP_RUN_SUMMARY_H_
