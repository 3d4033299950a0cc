#ifndef THERMAL_SLAM_THERMAL_SLAM_EVALUATION_TRAJECTORY_METRICS_H_
#define THERMAL_SLAM_THERMAL_SLAM_EVALUATION_TRAJECTORY_METRICS_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/rigid_transform.h"
#include "common/time.h"
#include "io/relations_file.h"
#include "io/tum_trajectory.h"

namespace thermal_slam {
namespace evaluation {

// Summary statistics of a list of errors.
struct ErrorStatistics {
  int count = 0;
  double mean = 0.;
  double standard_deviation = 0.;
  double rmse = 0.;
  double median = 0.;
  double max = 0.;
};
ErrorStatistics ComputeStatistics(std::vector<double> errors);

// Absolute trajectory error (Sturm et al. 2012) in the plane: each estimated
// pose is paired with the ground truth interpolated at its stamp (ground truth
// must bracket it within 'max_interpolation_gap_s'), the estimate is rigidly
// aligned to the ground truth (2D least squares: rotation about z and
// translation, no scale; Umeyama 1991), and the translational errors after
// alignment are summarised.
struct AbsoluteTrajectoryError {
  ErrorStatistics translation;          // metres
  ErrorStatistics rotation;             // radians
  ErrorStatistics squared_translation;  // m^2
  ErrorStatistics squared_rotation;     // rad^2
  common::Rigid2d alignment;            // ground_truth_from_estimate
};
absl::StatusOr<AbsoluteTrajectoryError> ComputeAbsoluteTrajectoryError(
    const std::vector<io::TimedPose>& estimate,
    const std::vector<io::TimedPose>& ground_truth,
    double max_interpolation_gap_s);

// The relations metric of Kuemmerle et al. 2009: for each relation (t1, t2,
// delta) the estimated poses x1, x2 nearest to t1 and t2 (within
// 'max_time_difference_s') give x1^-1 x2; the error is delta^-1 (x1^-1 x2), its
// translation norm and the absolute value of its angle (planar).
struct RelationsError {
  ErrorStatistics translation;          // |e_t| in metres
  ErrorStatistics rotation;             // |e_r| in radians
  ErrorStatistics squared_translation;  // e_t^2 in m^2
  ErrorStatistics squared_rotation;     // e_r^2 in rad^2
  int num_relations_unmatched = 0;      // no estimate near t1 or t2
};
absl::StatusOr<RelationsError> ComputeRelationsError(
    const std::vector<io::TimedPose>& estimate,
    const std::vector<io::Relation>& relations, double max_time_difference_s);

}  // namespace evaluation
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_EVALUATION_TRAJECTORY_METRICS_H_
