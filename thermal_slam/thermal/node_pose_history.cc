#include "thermal_slam/thermal/node_pose_history.h"

#include <algorithm>

#include "glog/logging.h"

namespace thermal_slam {
namespace thermal {

void NodePoseHistory::Add(const common::Time time, const Pose& pose) {
  CHECK(entries_.empty() || entries_.back().time <= time)
      << "nodes must come in time order";
  entries_.push_back(Entry{time, pose});
  while (entries_.size() > 2 && time - entries_[1].time > keep_duration_) {
    entries_.pop_front();
  }
}

std::optional<NodePoseHistory::Pose> NodePoseHistory::Interpolate(
    const common::Time time, const common::Duration max_extrapolation) const {
  if (entries_.empty()) return std::nullopt;
  if (time <= entries_.front().time) {
    if (entries_.front().time - time > max_extrapolation) return std::nullopt;
    return entries_.front().pose;
  }
  if (time >= entries_.back().time) {
    if (time - entries_.back().time > max_extrapolation) return std::nullopt;
    return entries_.back().pose;
  }
  const auto after = std::lower_bound(
      entries_.begin(), entries_.end(), time,
      [](const Entry& entry, common::Time t) { return entry.time < t; });
  const auto before = std::prev(after);
  const double span = common::ToSeconds(after->time - before->time);
  const double f =
      span > 0. ? common::ToSeconds(time - before->time) / span : 0.;
  Pose pose;
  pose.local_pose =
      common::Interpolate(before->pose.local_pose, after->pose.local_pose, f);
  pose.gravity_alignment =
      before->pose.gravity_alignment.slerp(f, after->pose.gravity_alignment);
  return pose;
}

}  // namespace thermal
}  // namespace thermal_slam
