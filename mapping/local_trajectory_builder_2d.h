#ifndef THERMAL_SLAM_MAPPING_LOCAL_TRAJECTORY_BUILDER_2D_H_
#define THERMAL_SLAM_MAPPING_LOCAL_TRAJECTORY_BUILDER_2D_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "common/rigid_transform.h"
#include "common/time.h"
#include "mapping/local_pose_refiner.h"
#include "mapping/motion_filter.h"
#include "mapping/pose_extrapolator_2d.h"
#include "mapping/scan_matching/ceres_scan_matcher_2d.h"
#include "mapping/scan_matching/real_time_correlative_scan_matcher_2d.h"
#include "mapping/scan_matching/scan_to_scans_matcher_2d.h"
#include "mapping/static_return_filter_2d.h"
#include "mapping/submap_2d.h"
#include "mapping/trajectory_node.h"
#include "proto/sensor_options.pb.h"
#include "proto/trajectory_builder_options.pb.h"
#include "sensor/imu_data.h"
#include "sensor/imu_gravity.h"
#include "sensor/laser_scan.h"
#include "sensor/odometry_data.h"

namespace thermal_slam {
namespace mapping {

// The translation of 'matched' moved towards 'predicted' along the directions
// where the matcher's cost has little curvature (options proto
// PredictionFusionOptions): per eigenvector v of 'cost_hessian' with
// eigenvalue h (negative ones count as 0), v.t = (h v.t_matched + p
// v.t_predicted) / (h + p) with p = 'prediction_information' > 0. The rotation
// is the matched one. If 'unconstrained_direction' is not null it is set to
// the unit eigenvector whose curvature was lowest below 'degenerate_curvature'
// (> 0), i.e. the direction along which the scan fixed nothing and the
// prediction alone set the translation, or to zero if there is none.
common::Rigid2d FuseWithPrediction(
    const common::Rigid2d& predicted, const common::Rigid2d& matched,
    const Eigen::Matrix2d& cost_hessian, double prediction_information,
    double degenerate_curvature,
    Eigen::Vector2d* unconstrained_direction = nullptr);

// Local SLAM for one trajectory (Hess et al. 2016, Sec. IV): each scan is
// gravity-compensated with the nearest IMU reading (projected on the level
// plane), motion-compensated per beam, filtered, matched against the active
// submap and, if the motion filter lets it through, inserted into the submaps.
class LocalTrajectoryBuilder2D {
 public:
  struct InsertionResult {
    std::shared_ptr<const TrajectoryNode::Data> constant_data;
    std::vector<std::shared_ptr<const Submap2D>> insertion_submaps;
  };
  struct MatchingResult {
    common::Time time;
    common::Rigid2d local_pose;
    // The scan's points in the local frame (after gravity and motion
    // compensation).
    sensor::RangeData range_data_in_local;
    // Set when the scan became a node.
    std::unique_ptr<const InsertionResult> insertion_result;
  };
  // What happened to the scans, for reports.
  struct Statistics {
    int num_scans = 0;
    // Skipped: they came before the IMU's first reading, within
    // imu_gravity.max_imu_time_offset_s of the first scan (a scan's tilt is
    // not guessed while the IMU is about to tell it).
    int num_scans_before_imu = 0;
    int num_scans_without_imu = 0;     // taken as level
    int num_scans_too_few_points = 0;  // skipped
    int num_nodes = 0;
    // Left out of an active submap whose grid would have grown beyond
    // submaps.max_grid_side_length (a pose far off).
    int num_nodes_beyond_max_submap_side = 0;
    // Static return filter: points offered / not confirmed (dropped).
    int64_t num_matching_points = 0;
    int64_t num_matching_points_unconfirmed = 0;
    int64_t num_inserted_returns = 0;
    int64_t num_inserted_returns_unconfirmed = 0;
    // Returns low enough to be the floor (ImuGravityOptions.floor_margin), and
    // those of them not matched, not standing on a structure.
    int64_t num_low_returns = 0;
    int64_t num_low_returns_off_structures = 0;
    // Prediction fusion (when enabled): scans fused, and those with a
    // direction below prediction_fusion.degenerate_curvature, whose position
    // along it came from the motion prediction alone (a corridor, two parallel
    // walls); the longest run of such consecutive scans, in seconds of data.
    int num_scans_fused = 0;
    int num_scans_prediction_only = 0;
    double longest_prediction_only_seconds = 0.;
    // Scan-to-scans matcher (when enabled): scans whose match scored below
    // its trigger_score, those searched again against the fallback references
    // (the first search's best below min_search_score), those whose pose a
    // wide search replaced, and of these the ones whose new match on the
    // submap was dropped for the search's pose (max_rematch_score_loss).
    int num_scan_to_scans_searches = 0;
    int num_scan_to_scans_fallback_searches = 0;
    int num_scan_to_scans_corrections = 0;
    int num_scan_to_scans_rematches_rejected = 0;
    // Scans the laser left unconstrained along a direction whose position
    // along it a LocalPoseRefiner set (not counted as prediction-only).
    int num_scans_refined = 0;
  };

  LocalTrajectoryBuilder2D(const proto::TrajectoryBuilderOptions& options,
                           const proto::SensorSetupOptions& sensors);

  LocalTrajectoryBuilder2D(const LocalTrajectoryBuilder2D&) = delete;
  LocalTrajectoryBuilder2D& operator=(const LocalTrajectoryBuilder2D&) = delete;

  // Returns nullptr when the scan was skipped (too few points).
  std::unique_ptr<MatchingResult> AddLaserScan(const sensor::LaserScan& scan);
  void AddImuData(const sensor::ImuData& imu_data);
  void AddOdometryData(const sensor::OdometryData& odometry_data);

  // 'refiner' (not owned, may be null) fixes prediction-only scans along the
  // direction the laser left unconstrained, and sees every matched scan, as
  // trajectory 'trajectory_id'.
  void SetPoseRefiner(LocalPoseRefiner* refiner, int trajectory_id);

  const Statistics& statistics() const { return statistics_; }
  // The local pose predicted at 'time', if any scan was matched yet.
  std::optional<common::Rigid2d> ExtrapolatePose(common::Time time) const;

 private:
  // The scan's returns in the gravity-aligned frame at the scan's reference
  // time (its stamp), with per-beam motion compensation; 'up' is the gravity
  // direction. '*heights' gets each point's height above the laser's level
  // plane before the projection, '*low' whether it IsLow.
  sensor::PointCloud GravityAlignedPoints(const sensor::LaserScan& scan,
                                          const Eigen::Vector3d& up,
                                          std::vector<float>* heights,
                                          std::vector<char>* low) const;
  // Whether a return 'height' above the laser at 'horizontal_range' may be
  // the floor (ImuGravityOptions.floor_margin and floor_margin_per_meter).
  bool IsLow(float height, float horizontal_range) const;
  // Judges the low 'points' by whether they stand on a structure seen from
  // elsewhere (at the 'predicted' pose; StaticReturnFilter2D::
  // OnStructureIndices, none without the filter). Those that do not are not
  // matched (marked in the result); below floor_margin they are dropped, with
  // their 'heights' and 'low' marks.
  std::vector<char> JudgeLowPoints(const common::Rigid2d& predicted,
                                   sensor::PointCloud* points,
                                   std::vector<float>* heights,
                                   std::vector<char>* low);
  // '*unconstrained_direction': as FuseWithPrediction's (local frame); zero
  // without fusion. 'heading_sensed': the IMU's yaw rate or odometry predicted
  // the heading (the correlative search then uses the narrower window).
  common::Rigid2d ScanMatch(const common::Rigid2d& predicted,
                            const sensor::PointCloud& point_cloud,
                            bool heading_sensed,
                            Eigen::Vector2d* unconstrained_direction) const;
  // When the scan-to-scans matcher is on: 'matched' (ScanMatch's pose) if it
  // fits the last scans well enough, else the wide search's pose if that
  // scores min_score_gain more, matched again on the submap from there.
  common::Rigid2d SearchRecentScans(const sensor::PointCloud& point_cloud,
                                    const common::Rigid2d& matched,
                                    Eigen::Vector2d* unconstrained_direction);
  // Counts a fused scan in statistics_ (prediction_only as from ScanMatch).
  void CountFusedScan(common::Time time, bool prediction_only);
  // Follows runs of prediction-only scans ('direction' from ScanMatch, local
  // frame) and returns the direction this scan's node is unconstrained along:
  // zero unless the run has lasted unconstrained_run_s. Starts the submaps
  // afresh when such a run ends.
  Eigen::Vector2d TrackUnconstrainedRun(common::Time time,
                                        const Eigen::Vector2d& direction);
  // Updates submap_starts_ after an insertion at 'time'.
  void TrackSubmapStarts(common::Time time);

  const proto::TrajectoryBuilderOptions options_;
  const Eigen::Quaterniond laser_from_imu_rotation_;
  ActiveSubmaps2D active_submaps_;
  // The active submaps, oldest first, with the time of their first scan
  // (LocalPoseRefiner::Scan::local_map_since).
  std::vector<std::pair<std::shared_ptr<const Submap2D>, common::Time>>
      submap_starts_;
  MotionFilter motion_filter_;
  PoseExtrapolator2D extrapolator_;
  sensor::GravityEstimator gravity_estimator_;
  // Set if options.static_return_filter().enabled() and the laser's height
  // above the floor is known.
  std::optional<StaticReturnFilter2D> static_return_filter_;
  const scan_matching::RealTimeCorrelativeScanMatcher2D real_time_matcher_;
  // The same search with sensed_heading_angular_search_window (if set), for
  // scans whose heading a sensor predicted.
  const scan_matching::RealTimeCorrelativeScanMatcher2D
      sensed_heading_real_time_matcher_;
  const scan_matching::CeresScanMatcher2D ceres_matcher_;
  // Set if options.scan_to_scans_matcher().num_reference_scans() > 0.
  std::optional<scan_matching::ScanToScansMatcher2D> scan_to_scans_matcher_;
  // Scan points below these heights relative to the laser (along gravity),
  // plus floor_margin_per_meter per metre of range, are low (IsLow); above
  // these, ceiling hits, dropped.
  const double min_vertical_offset_;
  const double max_vertical_offset_;
  Statistics statistics_;
  // Stamp of the first scan of the current run of prediction-only scans.
  std::optional<common::Time> prediction_only_since_;
  std::optional<common::Time> first_scan_time_;
  // The current run of prediction-only scans for
  // PredictionFusionOptions.unconstrained_run_s: its first and last such scan,
  // the direction of the last one, and since when scans are constrained again
  // (shorter than unconstrained_run_gap_s: still the same run).
  struct UnconstrainedRun {
    std::optional<common::Time> since;
    common::Time last_prediction_only;
    Eigen::Vector2d direction = Eigen::Vector2d::Zero();
    std::optional<common::Time> constrained_since;
  };
  UnconstrainedRun run_;
  LocalPoseRefiner* pose_refiner_ = nullptr;
  int refiner_trajectory_id_ = 0;
};

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_LOCAL_TRAJECTORY_BUILDER_2D_H_
