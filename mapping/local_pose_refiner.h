#ifndef THERMAL_SLAM_MAPPING_LOCAL_POSE_REFINER_H_
#define THERMAL_SLAM_MAPPING_LOCAL_POSE_REFINER_H_

#include <functional>
#include <optional>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "common/rigid_transform.h"
#include "common/time.h"
#include "sensor/range_data.h"

namespace thermal_slam {
namespace mapping {

// Fixes local SLAM's pose along a direction the laser left unconstrained
// (a corridor: two parallel walls), from another sensor; the thermal plugin's
// wall texture is one (thermal/thermal_odometry.h). Local SLAM calls it on
// the thread that feeds the map builder, once or twice per matched scan, in
// the order of the scans.
class LocalPoseRefiner {
 public:
  // One matched scan.
  struct Scan {
    int trajectory_id = 0;
    common::Time time;
    // Local pose (laser plane) and the rotation that takes the laser frame to
    // the gravity-aligned one (TrajectoryNode::Data::gravity_alignment).
    common::Rigid2d local_pose;
    Eigen::Quaterniond gravity_alignment = Eigen::Quaterniond::Identity();
    // The scan's returns in the gravity-aligned laser frame (z = 0).
    const sensor::PointCloud* returns = nullptr;
    // The local pose at another time near the scan's (the motion
    // prediction, anchored at 'local_pose'): to place a sensor whose stamps
    // differ from the scan's.
    std::function<common::Rigid2d(common::Time)> local_pose_at;
    // The first scan of the oldest active submap: local SLAM matches against
    // nothing older, so what a refiner remembers from before it is placed in
    // a part of the local frame that may have drifted since.
    common::Time local_map_since = common::Time::min();
  };

  virtual ~LocalPoseRefiner() = default;

  // The translation (m) to add to 'scan.local_pose' along 'direction' (unit,
  // local frame), along which the laser fixed nothing; nullopt when this
  // refiner cannot tell either (no data, or data without information along
  // it).
  virtual std::optional<double> RefineAlong(
      const Scan& scan, const Eigen::Vector2d& direction) = 0;

  // The scan's final pose (refined or not): what it saw can be remembered.
  virtual void AddScan(const Scan& scan) = 0;
};

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_LOCAL_POSE_REFINER_H_
