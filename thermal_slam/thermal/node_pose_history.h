#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_NODE_POSE_HISTORY_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_NODE_POSE_HISTORY_H_

#include <deque>
#include <optional>

#include "Eigen/Geometry"
#include "common/rigid_transform.h"
#include "common/time.h"

namespace thermal_slam {
namespace thermal {

// The local poses of the recent nodes of one trajectory, to place the camera at
// the stamp of a thermal frame (camera and laser are not synchronised): the
// pose of the gravity-aligned laser frame and the gravity alignment are
// interpolated between the two nodes around the stamp.
class NodePoseHistory {
 public:
  struct Pose {
    // Gravity-aligned laser frame in the local frame (planar).
    common::Rigid3d local_pose;
    // Laser frame -> gravity-aligned frame.
    Eigen::Quaterniond gravity_alignment = Eigen::Quaterniond::Identity();
  };

  // Nodes must come in time order; older ones are dropped once the newest is
  // more than 'keep_duration' ahead of them.
  explicit NodePoseHistory(common::Duration keep_duration)
      : keep_duration_(keep_duration) {}

  void Add(common::Time time, const Pose& pose);

  // The pose at 'time': interpolated between the nodes around it, or the
  // nearest node's pose if 'time' lies before the first or after the last
  // node (within 'max_extrapolation'); nullopt if there is no node or 'time'
  // is farther outside.
  std::optional<Pose> Interpolate(common::Time time,
                                  common::Duration max_extrapolation) const;

  std::optional<common::Time> newest_time() const {
    if (entries_.empty()) return std::nullopt;
    return entries_.back().time;
  }

  // The transform of the laser frame at 'time' into the local frame.
  static common::Rigid3d LocalFromLaser(const Pose& pose) {
    return pose.local_pose * common::Rigid3d::Rotation(pose.gravity_alignment);
  }

 private:
  struct Entry {
    common::Time time;
    Pose pose;
  };
  const common::Duration keep_duration_;
  std::deque<Entry> entries_;
};

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_NODE_POSE_HISTORY_H_
