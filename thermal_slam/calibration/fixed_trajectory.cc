#include "thermal_slam/calibration/fixed_trajectory.h"

#include <algorithm>
#include <cmath>

#include "common/math.h"
#include "glog/logging.h"

namespace thermal_slam {
namespace calibration {
namespace {

double Heading(const Eigen::Quaterniond& rotation) {
  const Eigen::Vector3d x = rotation * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

// The index i with times[i] <= time < times[i + 1] (times.size() >= 2 and
// times.front() <= time <= times.back()).
size_t SegmentOf(const std::vector<common::Time>& times, common::Time time) {
  const auto after = std::upper_bound(times.begin(), times.end(), time);
  const size_t i = static_cast<size_t>(after - times.begin());
  return std::clamp<size_t>(i, 1, times.size() - 1) - 1;
}

}  // namespace

FixedTrajectory::FixedTrajectory(
    const std::vector<io::TimedPose>& scans,
    std::vector<std::pair<common::Time, Eigen::Quaterniond>> gravity_alignments)
    : gravity_(std::move(gravity_alignments)) {
  times_.reserve(scans.size());
  planar_.reserve(scans.size());
  for (const io::TimedPose& scan : scans) {
    CHECK(times_.empty() || times_.back() <= scan.time)
        << "scans must come in time order";
    times_.push_back(scan.time);
    planar_.emplace_back(scan.pose.translation().x(),
                         scan.pose.translation().y(),
                         Heading(scan.pose.rotation()));
  }
  if (!scans.empty()) laser_height_ = scans.front().pose.translation().z();
}

Eigen::Vector3d FixedTrajectory::PlanarAt(const common::Time time) const {
  const size_t i = SegmentOf(times_, time);
  const double span = common::ToSeconds(times_[i + 1] - times_[i]);
  const double f = span > 0. ? common::ToSeconds(time - times_[i]) / span : 0.;
  Eigen::Vector3d delta = planar_[i + 1] - planar_[i];
  delta.z() = common::NormalizeAngleDifference(delta.z());
  Eigen::Vector3d planar = planar_[i] + f * delta;
  planar.z() = common::NormalizeAngleDifference(planar.z());
  return planar;
}

std::optional<FixedTrajectory::Pose> FixedTrajectory::At(
    const common::Time time) const {
  if (times_.size() < 2 || time < times_.front() || time > times_.back()) {
    return std::nullopt;
  }
  Pose pose;
  pose.planar = PlanarAt(time);
  // The rate over +-kRateHalfWindow (less at the ends): one scan's matching
  // noise divided by 50 ms would be centimetres per second.
  const common::Time before =
      std::max(times_.front(), time - common::FromSeconds(kRateHalfWindow));
  const common::Time after =
      std::min(times_.back(), time + common::FromSeconds(kRateHalfWindow));
  const double span = common::ToSeconds(after - before);
  if (span > 0.) {
    Eigen::Vector3d delta = PlanarAt(after) - PlanarAt(before);
    delta.z() = common::NormalizeAngleDifference(delta.z());
    pose.rate = delta / span;
  }
  pose.gravity_alignment = GravityAt(time);
  return pose;
}

Eigen::Quaterniond FixedTrajectory::GravityAt(const common::Time time) const {
  if (gravity_.empty()) return Eigen::Quaterniond::Identity();
  if (time <= gravity_.front().first) return gravity_.front().second;
  if (time >= gravity_.back().first) return gravity_.back().second;
  const auto after = std::upper_bound(
      gravity_.begin(), gravity_.end(), time,
      [](common::Time t, const auto& entry) { return t < entry.first; });
  const auto before = std::prev(after);
  const double span = common::ToSeconds(after->first - before->first);
  const double f =
      span > 0. ? common::ToSeconds(time - before->first) / span : 0.;
  return before->second.slerp(f, after->second);
}

}  // namespace calibration
}  // namespace thermal_slam
