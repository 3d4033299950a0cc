#ifndef THERMAL_SLAM_MAPPING_SCAN_MATCHING_REAL_TIME_CORRELATIVE_SCAN_MATCHER_2D_H_
#define THERMAL_SLAM_MAPPING_SCAN_MATCHING_REAL_TIME_CORRELATIVE_SCAN_MATCHER_2D_H_

#include <vector>

#include "absl/status/status.h"
#include "common/rigid_transform.h"
#include "mapping/probability_grid.h"
#include "mapping/scan_matching/correlative_scan_matcher_2d.h"
#include "proto/scan_matching_options.pb.h"
#include "sensor/range_data.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {

// OK if the windows and weights are non-negative; otherwise an error naming
// the field.
absl::Status ValidateRealTimeCorrelativeScanMatcherOptions(
    const proto::RealTimeCorrelativeScanMatcherOptions2D& options);

// Exhaustive correlative search in a small window around the initial estimate
// (Olson 2009), used by local SLAM before the Ceres matcher when the motion
// estimate is poor. Each candidate's score, the mean probability of its cells,
// is weighted by exp(-(w_t |dt|^2 + w_r |dtheta|^2)) so that among equally good
// poses the one nearest the estimate wins.
class RealTimeCorrelativeScanMatcher2D {
 public:
  explicit RealTimeCorrelativeScanMatcher2D(
      const proto::RealTimeCorrelativeScanMatcherOptions2D& options);

  // Returns the best (weighted) score in [0, 1] and the pose giving it.
  double Match(const common::Rigid2d& initial_pose_estimate,
               const sensor::PointCloud& point_cloud,
               const ProbabilityGrid& grid,
               common::Rigid2d* pose_estimate) const;

  // Scores every candidate (exposed for tests).
  void ScoreCandidates(const ProbabilityGrid& grid,
                       const std::vector<DiscreteScan2D>& discrete_scans,
                       const SearchParameters& search_parameters,
                       std::vector<Candidate2D>* candidates) const;

 private:
  // Per rotated scan: an upper bound of its candidates' scores (each point's
  // largest value over the offset window).
  std::vector<float> RotationScoreBounds(
      const ProbabilityGrid& grid,
      const std::vector<DiscreteScan2D>& discrete_scans,
      const SearchParameters& search_parameters) const;

  const proto::RealTimeCorrelativeScanMatcherOptions2D options_;
};

}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_SCAN_MATCHING_REAL_TIME_CORRELATIVE_SCAN_MATCHER_2D_H_
