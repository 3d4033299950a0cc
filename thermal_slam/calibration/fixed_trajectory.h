#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_FIXED_TRAJECTORY_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_FIXED_TRAJECTORY_H_

#include <optional>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "common/time.h"
#include "io/tum_trajectory.h"

namespace thermal_slam {
namespace calibration {

// The laser's trajectory that the calibration holds fixed: the planar pose of
// the gravity-aligned laser frame in the map frame at every matched scan (what
// trajectory.tum holds: x, y, heading, z the laser's height above the floor)
// and the gravity alignment (laser frame -> gravity-aligned frame) of every
// trajectory node. Between scans the pose is interpolated linearly, between
// nodes the gravity alignment by slerp.
class FixedTrajectory {
 public:
  struct Pose {
    // x, y (m) and heading (rad) in the map frame.
    Eigen::Vector3d planar = Eigen::Vector3d::Zero();
    // Their rate of change (m/s, rad/s) over kRateHalfWindow either side.
    Eigen::Vector3d rate = Eigen::Vector3d::Zero();
    Eigen::Quaterniond gravity_alignment = Eigen::Quaterniond::Identity();
  };

  // Half the time span (s) the rate is taken over.
  static constexpr double kRateHalfWindow = 0.1;

  FixedTrajectory() = default;
  // 'scans' and 'gravity_alignments' in time order; the scans' z (the laser
  // height) is taken from the first scan.
  FixedTrajectory(const std::vector<io::TimedPose>& scans,
                  std::vector<std::pair<common::Time, Eigen::Quaterniond>>
                      gravity_alignments);

  // The pose at 'time', or nullopt outside the scans' time span.
  std::optional<Pose> At(common::Time time) const;

  double laser_height() const { return laser_height_; }
  bool empty() const { return times_.empty(); }
  common::Time start() const { return times_.front(); }
  common::Time end() const { return times_.back(); }

 private:
  // Within the scans' span.
  Eigen::Vector3d PlanarAt(common::Time time) const;
  Eigen::Quaterniond GravityAt(common::Time time) const;

  std::vector<common::Time> times_;
  std::vector<Eigen::Vector3d> planar_;
  double laser_height_ = 0.;
  std::vector<std::pair<common::Time, Eigen::Quaterniond>> gravity_;
};

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_FIXED_TRAJECTORY_H_
