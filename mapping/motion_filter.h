#ifndef THERMAL_SLAM_MAPPING_MOTION_FILTER_H_
#define THERMAL_SLAM_MAPPING_MOTION_FILTER_H_

#include <optional>

#include "absl/status/status.h"
#include "common/rigid_transform.h"
#include "common/time.h"
#include "proto/motion_filter_options.pb.h"

namespace thermal_slam {
namespace mapping {

// OK if max_time_seconds, max_distance_meters and max_angle_radians are >= 0
// (math.huge: no limit by that criterion); a negative value or NaN (every scan
// would become a node) is InvalidArgument naming "motion_filter.<key>".
absl::Status ValidateMotionFilterOptions(
    const proto::MotionFilterOptions& options);

// Decides whether a scan-matched pose differs enough from the last accepted one
// (in time, distance or angle) to insert a new node.
class MotionFilter {
 public:
  explicit MotionFilter(const proto::MotionFilterOptions& options);

  // True if the motion is too small: the scan is then not inserted. When it
  // returns false the pose becomes the new reference.
  bool IsSimilar(common::Time time, const common::Rigid3d& pose);

  int num_total() const { return num_total_; }
  int num_different() const { return num_different_; }

 private:
  const proto::MotionFilterOptions options_;
  int num_total_ = 0;
  int num_different_ = 0;
  std::optional<common::Time> last_time_;
  common::Rigid3d last_pose_;
};

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_MOTION_FILTER_H_
