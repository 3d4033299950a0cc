#include "mapping/pose_extrapolator_2d.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "glog/logging.h"

namespace thermal_slam {
namespace mapping {

absl::Status ValidatePoseExtrapolatorOptions(
    const proto::PoseExtrapolatorOptions& options) {
  if (!(options.pose_queue_duration_s() >= 0.) ||
      !std::isfinite(options.pose_queue_duration_s())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "pose_extrapolator.pose_queue_duration_s: expected a finite number of "
        "seconds >= 0, got ",
        options.pose_queue_duration_s()));
  }
  if (!(options.max_odometry_gap_s() > 0.) ||
      !std::isfinite(options.max_odometry_gap_s())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "pose_extrapolator.max_odometry_gap_s: expected a finite number of "
        "seconds > 0, got ",
        options.max_odometry_gap_s()));
  }
  if (!(options.max_extrapolation_s() > 0.) ||
      !std::isfinite(options.max_extrapolation_s())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "pose_extrapolator.max_extrapolation_s: expected a finite number of "
        "seconds > 0, got ",
        options.max_extrapolation_s()));
  }
  return absl::OkStatus();
}

PoseExtrapolator2D::PoseExtrapolator2D(
    const proto::PoseExtrapolatorOptions& options)
    : options_(options) {}

void PoseExtrapolator2D::AddPose(const common::Time time,
                                 const common::Rigid2d& pose) {
  CHECK(poses_.empty() || time >= poses_.back().time);
  poses_.push_back(TimedPose{time, pose});
  TrimQueues();
  if (poses_.size() < 2) return;
  const TimedPose& oldest = poses_.front();
  const TimedPose& newest = poses_.back();
  const double dt = common::ToSeconds(newest.time - oldest.time);
  if (dt <= 0.) return;
  const common::Rigid2d delta = oldest.pose.inverse() * newest.pose;
  const Eigen::Vector2d velocity_in_local =
      (newest.pose.translation() - oldest.pose.translation()) / dt;
  // Velocity expressed in the newest laser frame.
  linear_velocity_in_laser_ =
      newest.pose.rotation().inverse() * velocity_in_local;
  angular_velocity_ = delta.normalized_angle() / dt;
}

void PoseExtrapolator2D::AddYawRate(const common::Time time,
                                    const double yaw_rate) {
  if (!yaw_rates_.empty() && time < yaw_rates_.back().time) return;
  yaw_rates_.push_back(TimedRate{time, yaw_rate});
  TrimQueues();
}

void PoseExtrapolator2D::AddOdometry(const common::Time time,
                                     const common::Rigid2d& odometry_pose) {
  if (!odometry_.empty()) {
    const TimedPose& last = odometry_.back();
    if (time <= last.time) return;
    const common::Rigid2d delta = last.pose.inverse() * odometry_pose;
    if (delta.translation().norm() == 0. && delta.rotation().angle() == 0.)
      return;
  }
  odometry_.push_back(TimedPose{time, odometry_pose});
  TrimQueues();
}

void PoseExtrapolator2D::TrimQueues() {
  if (poses_.empty()) return;
  const common::Time newest = poses_.back().time;
  const common::Duration keep =
      common::FromSeconds(options_.pose_queue_duration_s());
  while (poses_.size() > 2 && poses_[1].time <= newest - keep)
    poses_.pop_front();
  // Keep one yaw rate at or before the last pose so integration starts there.
  while (yaw_rates_.size() > 1 && yaw_rates_[1].time <= newest)
    yaw_rates_.pop_front();
  while (odometry_.size() > 2 && odometry_[1].time <= newest - keep)
    odometry_.pop_front();
}

std::optional<double> PoseExtrapolator2D::IntegrateYawRate(
    const common::Time from, const common::Time to) const {
  if (yaw_rates_.empty()) return std::nullopt;
  // Piecewise constant rates: each rate holds from its stamp to the next one.
  double angle = 0.;
  common::Time t = from;
  for (size_t i = 0; i < yaw_rates_.size() && t < to; ++i) {
    const common::Time end =
        i + 1 < yaw_rates_.size() ? std::min(to, yaw_rates_[i + 1].time) : to;
    if (end <= t) continue;
    angle += yaw_rates_[i].yaw_rate * common::ToSeconds(end - t);
    t = end;
  }
  return angle;
}

std::optional<common::Rigid2d> PoseExtrapolator2D::OdometryMotion(
    const common::Time from, const common::Time to) const {
  if (!options_.use_odometry() || odometry_.size() < 2) return std::nullopt;
  const TimedPose& front = odometry_.front();
  const TimedPose& back = odometry_.back();
  const double max_gap = options_.max_odometry_gap_s();
  if (front.time > from || back.time < from - common::FromSeconds(max_gap)) {
    return std::nullopt;
  }
  for (size_t i = 1; i < odometry_.size(); ++i) {
    if (common::ToSeconds(odometry_[i].time - odometry_[i - 1].time) >
        max_gap) {
      return std::nullopt;
    }
  }
  // Past the newest reading, the motion over the whole queue continues at
  // its mean rate in the robot's frame. Over the whole queue, not the last
  // pair: a pair whose stamps the log got wrong (the CARMEN clock then spaces
  // them 1 ms apart) gave velocities of 100 m/s and more.
  const common::Rigid2d queue_motion = front.pose.inverse() * back.pose;
  const double queue_duration = common::ToSeconds(back.time - front.time);
  if (!(queue_duration > 0.)) return std::nullopt;
  // A fraction of a motion: translation and angle scaled alike.
  const auto scaled = [](const common::Rigid2d& motion, const double f) {
    return common::Rigid2d(f * motion.translation(),
                           f * motion.normalized_angle());
  };
  const auto odometry_at = [&](const common::Time t) {
    if (t >= back.time) {
      const double beyond = std::min(common::ToSeconds(t - back.time),
                                     options_.max_extrapolation_s());
      return back.pose * scaled(queue_motion, beyond / queue_duration);
    }
    // Linear between the readings around 't' (front.time <= t here).
    size_t i = 1;
    while (odometry_[i].time < t) ++i;
    const TimedPose& before = odometry_[i - 1];
    const TimedPose& after = odometry_[i];
    const double f = common::ToSeconds(t - before.time) /
                     common::ToSeconds(after.time - before.time);
    return before.pose * scaled(before.pose.inverse() * after.pose, f);
  };
  return odometry_at(from).inverse() * odometry_at(to);
}

bool PoseExtrapolator2D::HeadingFromSensors(const common::Time time) const {
  CHECK(!poses_.empty());
  const common::Time last_pose_time = poses_.back().time;
  if (options_.use_imu_yaw_rate() && !yaw_rates_.empty() &&
      yaw_rates_.back().time > last_pose_time) {
    return true;
  }
  return OdometryMotion(last_pose_time, std::max(time, last_pose_time))
      .has_value();
}

common::Rigid2d PoseExtrapolator2D::ExtrapolatePose(
    const common::Time time) const {
  CHECK(!poses_.empty());
  const TimedPose& last = poses_.back();
  std::optional<double> imu_rotation;
  if (options_.use_imu_yaw_rate()) {
    imu_rotation = IntegrateYawRate(last.time, time);
  }
  // Odometry's own motion between the last pose and 'time' where it covers
  // the interval (readings at or before both ends, or a queue to continue):
  // with sparse scans (the Radish logs: 1 m and 30 degrees apart) a constant
  // velocity between readings misses every turn.
  const std::optional<common::Rigid2d> odometry_motion =
      OdometryMotion(last.time, time);
  if (odometry_motion.has_value()) {
    return last.pose *
           common::Rigid2d(
               odometry_motion->translation(),
               imu_rotation.value_or(odometry_motion->normalized_angle()));
  }
  const double dt = std::min(common::ToSeconds(time - last.time),
                             options_.max_extrapolation_s());
  const Eigen::Vector2d velocity = linear_velocity_in_laser_;
  const double rotation = imu_rotation.value_or(angular_velocity_ * dt);
  // Move along the arc at the mean heading of the interval.
  const Eigen::Vector2d translation_in_laser =
      Eigen::Rotation2Dd(rotation / 2.) * (velocity * dt);
  return last.pose * common::Rigid2d(translation_in_laser, rotation);
}

}  // namespace mapping
}  // namespace thermal_slam
