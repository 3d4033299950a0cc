#ifndef THERMAL_SLAM_IO_RELATIONS_FILE_H_
#define THERMAL_SLAM_IO_RELATIONS_FILE_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/rigid_transform.h"
#include "common/time.h"

namespace thermal_slam {
namespace io {

// One ground-truth relation of Kuemmerle et al. 2009 ("On measuring the
// accuracy of SLAM algorithms"): the true pose of the robot at time2 seen from
// time1.
struct Relation {
  common::Time time1;
  common::Time time2;
  common::Rigid3d relative_pose;
};

// Reads a relations file: one relation per line, `t1 t2 x y z roll pitch yaw`
// (seconds; metres; radians). Blank lines and lines starting with '#' are
// skipped. A malformed line is an error naming the file and the line number.
absl::StatusOr<std::vector<Relation>> ReadRelationsFile(
    const std::string& path);

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_RELATIONS_FILE_H_
