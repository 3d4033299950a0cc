#ifndef THERMAL_SLAM_MAPPING_POSE_EXTRAPOLATOR_2D_H_
#define THERMAL_SLAM_MAPPING_POSE_EXTRAPOLATOR_2D_H_

#include <deque>
#include <optional>

#include "absl/status/status.h"
#include "common/rigid_transform.h"
#include "common/time.h"
#include "proto/pose_extrapolator_options.pb.h"

namespace thermal_slam {
namespace mapping {

// OK if pose_queue_duration_s is finite and >= 0 and max_odometry_gap_s is
// finite and > 0; otherwise InvalidArgument naming "pose_extrapolator.<key>".
absl::Status ValidatePoseExtrapolatorOptions(
    const proto::PoseExtrapolatorOptions& options);

// Predicts the planar pose of the gravity-aligned laser frame at a given time
// from the recent scan-matched poses (constant velocity), the IMU's yaw rate
// about gravity and, optionally, wheel odometry.
class PoseExtrapolator2D {
 public:
  explicit PoseExtrapolator2D(const proto::PoseExtrapolatorOptions& options);

  // A scan-matched pose. Poses must come in time order.
  void AddPose(common::Time time, const common::Rigid2d& pose);
  // Angular velocity about the up axis (rad/s), measured at 'time'.
  void AddYawRate(common::Time time, double yaw_rate);
  // An odometry pose (robot in its odometry frame, planar). Readings that
  // repeat the previous value are stale and ignored.
  void AddOdometry(common::Time time, const common::Rigid2d& odometry_pose);

  bool HasPose() const { return !poses_.empty(); }
  common::Time last_pose_time() const { return poses_.back().time; }
  // True if a sensor measured the heading change from the last pose to 'time':
  // yaw rates (with use_imu_yaw_rate) measured after the last pose, or
  // odometry covering the interval. Requires HasPose().
  bool HeadingFromSensors(common::Time time) const;
  // The extrapolated pose at 'time' (not before the last added pose).
  common::Rigid2d ExtrapolatePose(common::Time time) const;

 private:
  struct TimedPose {
    common::Time time;
    common::Rigid2d pose;
  };
  struct TimedRate {
    common::Time time;
    double yaw_rate;
  };

  // Rotation angle between 'from' and 'to' by integrating the yaw rates, or
  // std::nullopt when there are none covering the interval.
  std::optional<double> IntegrateYawRate(common::Time from,
                                         common::Time to) const;
  // The odometry's motion from 'from' to 'to' (in the robot's frame at
  // 'from'): interpolated between readings, continued past the newest one at
  // the queue's mean rate. std::nullopt without odometry, when the queue
  // starts after 'from', its newest reading is more than max_odometry_gap_s
  // before 'from', or two readings are farther apart than that.
  std::optional<common::Rigid2d> OdometryMotion(common::Time from,
                                                common::Time to) const;
  void TrimQueues();

  const proto::PoseExtrapolatorOptions options_;
  std::deque<TimedPose> poses_;
  std::deque<TimedRate> yaw_rates_;
  std::deque<TimedPose> odometry_;  // fresh readings only
  // Velocity in the laser frame (m/s) and angular velocity (rad/s).
  Eigen::Vector2d linear_velocity_in_laser_ = Eigen::Vector2d::Zero();
  double angular_velocity_ = 0.;
};

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_POSE_EXTRAPOLATOR_2D_H_
