#include "mapping/motion_filter.h"

#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"

namespace thermal_slam {
namespace mapping {

absl::Status ValidateMotionFilterOptions(
    const proto::MotionFilterOptions& options) {
  const std::pair<const char*, double> fields[] = {
      {"max_time_seconds", options.max_time_seconds()},
      {"max_distance_meters", options.max_distance_meters()},
      {"max_angle_radians", options.max_angle_radians()}};
  for (const auto& [name, value] : fields) {
    // NaN fails the comparison: it would make every scan a node.
    if (!(value >= 0.)) {
      return absl::InvalidArgumentError(absl::StrCat(
          "motion_filter.", name,
          ": expected a number >= 0 (math.huge: no limit), got ", value));
    }
  }
  return absl::OkStatus();
}

MotionFilter::MotionFilter(const proto::MotionFilterOptions& options)
    : options_(options) {}

bool MotionFilter::IsSimilar(const common::Time time,
                             const common::Rigid3d& pose) {
  ++num_total_;
  if (last_time_.has_value()) {
    const common::Rigid3d delta = last_pose_.inverse() * pose;
    const double angle = Eigen::AngleAxisd(delta.rotation()).angle();
    if (common::ToSeconds(time - *last_time_) <= options_.max_time_seconds() &&
        delta.translation().norm() <= options_.max_distance_meters() &&
        std::abs(angle) <= options_.max_angle_radians()) {
      return true;
    }
  }
  ++num_different_;
  last_time_ = time;
  last_pose_ = pose;
  return false;
}

}  // namespace mapping
}  // namespace thermal_slam
