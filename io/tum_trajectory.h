#ifndef THERMAL_SLAM_IO_TUM_TRAJECTORY_H_
#define THERMAL_SLAM_IO_TUM_TRAJECTORY_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/rigid_transform.h"
#include "common/time.h"

namespace thermal_slam {
namespace io {

struct TimedPose {
  common::Time time;
  common::Rigid3d pose;
};

// One TUM line "t x y z qx qy qz qw": t in seconds since the epoch with
// nanosecond precision, the rest with enough digits for micrometres.
std::string ToTumLine(const TimedPose& pose);

// Writes the poses (one line each) atomically.
absl::Status WriteTumTrajectory(const std::string& path,
                                const std::vector<TimedPose>& poses);

// Reads a TUM file: blank lines and lines starting with '#' are skipped; every
// other line needs 8 finite numbers and a quaternion of norm near 1 (it is
// normalized). A stamp with up to 9 decimals is read exactly. Errors name the
// file, the line number and what was wrong.
absl::StatusOr<std::vector<TimedPose>> ReadTumTrajectory(
    const std::string& path);
absl::StatusOr<std::vector<TimedPose>> ParseTumTrajectory(
    const std::string& text, const std::string& name_for_errors);

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_TUM_TRAJECTORY_H_
