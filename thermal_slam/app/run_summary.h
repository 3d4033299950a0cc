#ifndef THERMAL_SLAM_THERMAL_SLAM_APP_RUN_SUMMARY_H_
#define THERMAL_SLAM_THERMAL_SLAM_APP_RUN_SUMMARY_H_

#include <string>

#include "mapping/local_trajectory_builder_2d.h"
#include "mapping/pose_graph_2d.h"
#include "proto/thermal_slam_options.pb.h"
#include "sensor/source_report.h"
#include "thermal_slam/thermal/thermal_plugin.h"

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

// Thermal odometry's line (thermal.odometry), "" when local SLAM never asked
// it (no direction the laser left unfixed, or odometry off), e.g.
//   thermal odometry: asked along 3145 scans' unfixed direction: 1282 fixed,
//   1500 on thermally flat walls (too little texture along the direction),
//   363 without a new frame; 4.2 s in thermal odometry
// and, when most frames saw flat walls, a line saying so: there the motion
// prediction alone placed the scans.
std::string ThermalOdometrySummary(
    const thermal::ThermalPlugin::Statistics& statistics);

// The damaged parts of the input the source skipped (SourceReport::
// damaged_parts), "" when there are none, e.g.
//   damaged input: 1 part skipped, 788533 bytes, 278 messages lost:
//     /data/a.bag: byte 4117, 788533 bytes, 278 messages lost: damaged bz2
//     chunk at byte 4117: ...
// At most kMaxDamagedPartLines parts are listed, then how many more.
inline constexpr int kMaxDamagedPartLines = 20;
std::string DamagedInputSummary(const sensor::SourceReport& report);

// The warning line `run` ends its summary with when the thermal plugin is on
// (thermal.enabled) but the camera gave no usable image, so the run has no
// thermal map: the topic, how many images arrived, why none was used and what
// to set, e.g.
//   warning: thermal camera: 2 images arrived on /thermal/image_raw, none
//   usable (2 unsupported encoding 'rgb8' (...)), so there is no thermal
//   map. Record the camera's radiometric image ...
// Empty when the plugin is off or used an image, and when images were
// delivered but no scan became a node (nothing to colour: not the camera's
// fault).
std::string MissingThermalCameraWarning(
    const proto::ThermalSlamOptions& options,
    const sensor::SourceReport& report,
    const thermal::ThermalPlugin::Statistics& statistics);

}  // namespace app
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_APP_RUN_SUMMARY_H_
