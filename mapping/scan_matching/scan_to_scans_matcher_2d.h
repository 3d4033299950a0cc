#ifndef THERMAL_SLAM_MAPPING_SCAN_MATCHING_SCAN_TO_SCANS_MATCHER_2D_H_
#define THERMAL_SLAM_MAPPING_SCAN_MATCHING_SCAN_TO_SCANS_MATCHER_2D_H_

#include <deque>
#include <vector>

#include "Eigen/Core"
#include "absl/status/status.h"
#include "common/rigid_transform.h"
#include "proto/scan_matching_options.pb.h"
#include "sensor/range_data.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {

// OK if the options can be used (num_reference_scans 0 means off and needs
// nothing else); otherwise an error naming the field.
absl::Status ValidateScanToScansMatcherOptions(
    const proto::ScanToScansMatcherOptions2D& options);

// Matches a scan against the last few scans, not the submap, over a wide
// window. For logs whose scans are far apart (the Radish logs: about 1 m and
// up to 80 degrees from one scan to the next): there the constant-velocity
// prediction is no guide, and once one step is wrong the submap holds the
// scans twice and misleads every later match. Scan to scans, the pose is
// found again at each step.
//
// The score of a pose is the mean over the scan's points of
// exp(-d^2 / (2 sigma^2)), d the distance from the point to the nearest point
// of the reference scans (a likelihood field; Thrun, Burgard and Fox 2005,
// Sec. 6.4), 0 off the field; optionally weighted by the points' ranges. The
// search scores every pose of the windows at the search steps, then refines the
// best few by coordinate ascent.
class ScanToScansMatcher2D {
 public:
  explicit ScanToScansMatcher2D(
      const proto::ScanToScansMatcherOptions2D& options);

  // Adds a reference scan: its points and the pose they were seen from, both
  // in the local frame. The oldest beyond num_reference_scans (or
  // num_fallback_reference_scans, if more) is dropped. Scores and matches then
  // use the newest num_reference_scans.
  void AddReferenceScan(const common::Rigid2d& pose,
                        const sensor::PointCloud& points_in_local);
  bool HasReference() const { return !references_.empty(); }

  // Until the next AddReferenceScan, scores and matches use the newest
  // num_fallback_reference_scans references. False (and nothing changes) if
  // there are no more references than those in use.
  bool UseFallbackReferences();

  // Score in [0, 1] of 'point_cloud' (tracking frame) placed at 'pose' (local
  // frame). Needs a reference scan.
  double Score(const common::Rigid2d& pose,
               const sensor::PointCloud& point_cloud) const;

  // The weight exp(-(w_t |dt|^2 + w_r |dtheta|^2)) of 'pose', dt and dtheta
  // from the newest reference scan's pose. Needs a reference scan.
  double MotionWeight(const common::Rigid2d& pose) const;

  // The best pose within the windows around the newest reference scan's pose,
  // and its score times its MotionWeight. Needs a reference scan.
  double Match(const sensor::PointCloud& point_cloud,
               common::Rigid2d* pose) const;

 private:
  struct Reference {
    common::Rigid2d pose;
    sensor::PointCloud points;
  };
  // The likelihood field of the reference scans, on a grid.
  struct Field {
    Eigen::Vector2d origin;  // corner of cell (0, 0)
    int width = 0;
    int height = 0;
    std::vector<float> values;
    // The cell column / row holding x / y, or -1 off the field.
    int Column(double x, double inverse_resolution) const;
    int Row(double y, double inverse_resolution) const;
    float At(double x, double y, double inverse_resolution) const;
  };

  // A scan's points within max_range (tracking frame) and their weights
  // (point_weight_max_range), with the weights' sum.
  struct WeightedPoints {
    std::vector<Eigen::Vector2d> points;
    std::vector<double> weights;
    double total_weight = 0.;
  };
  WeightedPoints PointsToScore(const sensor::PointCloud& point_cloud) const;
  // The newest this many references make the field.
  int NumReferencesInUse() const;
  // Rebuilt when first needed after the references in use changed (into the
  // same storage).
  const Field& GetField() const;
  double ScoreOn(const Field& field, const common::Rigid2d& pose,
                 const WeightedPoints& points) const;
  // Coordinate ascent from 'pose' (improved in place); returns its score.
  double Refine(const Field& field, const WeightedPoints& points, double score,
                common::Rigid2d* pose) const;

  const proto::ScanToScansMatcherOptions2D options_;
  std::deque<Reference> references_;
  // Set by UseFallbackReferences, cleared by AddReferenceScan.
  bool use_fallback_references_ = false;
  mutable Field field_;
  mutable bool field_is_current_ = false;
};

}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_SCAN_MATCHING_SCAN_TO_SCANS_MATCHER_2D_H_
