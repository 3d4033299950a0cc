#include "mapping/local_trajectory_builder_2d.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "Eigen/Eigenvalues"
#include "common/transform_proto.h"
#include "glog/logging.h"
#include "sensor/voxel_filter.h"

namespace thermal_slam {
namespace mapping {
namespace {

// The correlative search's options for a heading the IMU or odometry
// predicted: the narrower angular window, if one is set.
proto::RealTimeCorrelativeScanMatcherOptions2D SensedHeadingSearchOptions(
    proto::RealTimeCorrelativeScanMatcherOptions2D options) {
  if (options.sensed_heading_angular_search_window() > 0.) {
    options.set_angular_search_window(
        options.sensed_heading_angular_search_window());
  }
  return options;
}

}  // namespace

LocalTrajectoryBuilder2D::LocalTrajectoryBuilder2D(
    const proto::TrajectoryBuilderOptions& options,
    const proto::SensorSetupOptions& sensors)
    : options_(options),
      laser_from_imu_rotation_(
          common::ToRigid3(sensors.imu().laser_from_imu()).rotation()),
      active_submaps_(options.submaps()),
      motion_filter_(options.motion_filter()),
      extrapolator_(options.pose_extrapolator()),
      gravity_estimator_(options.imu_gravity(), laser_from_imu_rotation_),
      real_time_matcher_(options.real_time_correlative_scan_matcher()),
      sensed_heading_real_time_matcher_(SensedHeadingSearchOptions(
          options.real_time_correlative_scan_matcher())),
      ceres_matcher_(options.ceres_scan_matcher()),
      // Heights relative to the laser; unknown heights (0) give no limit.
      min_vertical_offset_(sensors.laser_height_above_floor() > 0.
                               ? options.imu_gravity().floor_margin() -
                                     sensors.laser_height_above_floor()
                               : -std::numeric_limits<double>::infinity()),
      max_vertical_offset_(sensors.floor_to_ceiling_height() > 0.
                               ? sensors.floor_to_ceiling_height() -
                                     sensors.laser_height_above_floor() -
                                     options.imu_gravity().ceiling_margin()
                               : std::numeric_limits<double>::infinity()) {
  // The filter is for returns where a tilted laser plane meets the floor: it
  // needs a floor, which a robot without a laser height does not declare.
  if (options_.static_return_filter().enabled() &&
      sensors.laser_height_above_floor() > 0.) {
    static_return_filter_.emplace(options_.static_return_filter());
  }
  if (options_.scan_to_scans_matcher().num_reference_scans() > 0) {
    scan_to_scans_matcher_.emplace(options_.scan_to_scans_matcher());
  }
}

void LocalTrajectoryBuilder2D::AddImuData(const sensor::ImuData& imu_data) {
  if (!options_.imu_gravity().use_imu() &&
      !options_.pose_extrapolator().use_imu_yaw_rate()) {
    return;
  }
  gravity_estimator_.AddImuData(imu_data);
  if (options_.pose_extrapolator().use_imu_yaw_rate()) {
    // Yaw rate = angular velocity about the up axis, both in the laser frame.
    const std::optional<Eigen::Vector3d> up =
        gravity_estimator_.UpDirectionAt(imu_data.time);
    const Eigen::Vector3d up_axis = up.value_or(Eigen::Vector3d::UnitZ());
    extrapolator_.AddYawRate(
        imu_data.time,
        (laser_from_imu_rotation_ * imu_data.angular_velocity).dot(up_axis));
  }
}

void LocalTrajectoryBuilder2D::AddOdometryData(
    const sensor::OdometryData& odometry_data) {
  if (!options_.pose_extrapolator().use_odometry()) return;
  extrapolator_.AddOdometry(odometry_data.time, odometry_data.pose.ToRigid2());
}

std::optional<common::Rigid2d> LocalTrajectoryBuilder2D::ExtrapolatePose(
    const common::Time time) const {
  if (!extrapolator_.HasPose()) return std::nullopt;
  return extrapolator_.ExtrapolatePose(
      std::max(time, extrapolator_.last_pose_time()));
}

sensor::PointCloud LocalTrajectoryBuilder2D::GravityAlignedPoints(
    const sensor::LaserScan& scan, const Eigen::Vector3d& up,
    std::vector<float>* const heights, std::vector<char>* const low) const {
  // Low points are judged later (JudgeLowPoints), not here.
  const sensor::HorizontalProjector projector(
      up, -std::numeric_limits<double>::infinity(), max_vertical_offset_);
  const bool compensate =
      options_.use_per_beam_motion_compensation() && extrapolator_.HasPose();
  common::Rigid2d reference_from_local;
  if (compensate) {
    reference_from_local = extrapolator_.ExtrapolatePose(scan.time).inverse();
  }
  sensor::PointCloud points;
  points.reserve(scan.beams.size());
  heights->clear();
  heights->reserve(scan.beams.size());
  low->clear();
  low->reserve(scan.beams.size());
  for (const sensor::LaserBeam& beam : scan.beams) {
    const Eigen::Vector3f in_laser(beam.range * std::cos(beam.angle),
                                   beam.range * std::sin(beam.angle), 0.f);
    float height = 0.f;
    std::optional<Eigen::Vector3f> level = projector.Project(in_laser, &height);
    if (!level.has_value()) continue;
    heights->push_back(height);
    low->push_back(IsLow(height, level->head<2>().norm()));
    if (compensate && beam.time_offset != 0.f) {
      const common::Rigid2d local_from_beam = extrapolator_.ExtrapolatePose(
          scan.time + common::FromSeconds(beam.time_offset));
      const Eigen::Vector2d moved = (reference_from_local * local_from_beam) *
                                    level->head<2>().cast<double>();
      level = Eigen::Vector3f(static_cast<float>(moved.x()),
                              static_cast<float>(moved.y()), 0.f);
    }
    points.push_back(*level);
  }
  return points;
}

bool LocalTrajectoryBuilder2D::IsLow(const float height,
                                     const float horizontal_range) const {
  return height <
         min_vertical_offset_ +
             options_.imu_gravity().floor_margin_per_meter() * horizontal_range;
}

std::vector<char> LocalTrajectoryBuilder2D::JudgeLowPoints(
    const common::Rigid2d& predicted, sensor::PointCloud* const points,
    std::vector<float>* const heights, std::vector<char>* const low) {
  sensor::PointCloud low_points;
  std::vector<int> low_indices;
  for (size_t i = 0; i < points->size(); ++i) {
    if ((*low)[i]) {
      low_points.push_back((*points)[i]);
      low_indices.push_back(static_cast<int>(i));
    }
  }
  std::vector<char> unmatched(points->size(), 0);
  if (low_points.empty()) return unmatched;
  for (const int i : low_indices) unmatched[i] = 1;
  if (static_return_filter_.has_value()) {
    for (const int k :
         static_return_filter_->OnStructureIndices(predicted, low_points)) {
      unmatched[low_indices[k]] = 0;
    }
  }
  // Off a structure and below floor_margin: the floor, dropped.
  size_t kept = 0;
  int64_t num_unmatched = 0;
  for (size_t i = 0; i < points->size(); ++i) {
    if (unmatched[i] && (*heights)[i] < min_vertical_offset_) continue;
    num_unmatched += unmatched[i];
    (*points)[kept] = (*points)[i];
    (*heights)[kept] = (*heights)[i];
    (*low)[kept] = (*low)[i];
    unmatched[kept] = unmatched[i];
    ++kept;
  }
  statistics_.num_low_returns += static_cast<int64_t>(low_points.size());
  statistics_.num_low_returns_off_structures +=
      static_cast<int64_t>(points->size() - kept) + num_unmatched;
  points->resize(kept);
  heights->resize(kept);
  low->resize(kept);
  unmatched.resize(kept);
  return unmatched;
}

common::Rigid2d FuseWithPrediction(
    const common::Rigid2d& predicted, const common::Rigid2d& matched,
    const Eigen::Matrix2d& cost_hessian, const double prediction_information,
    const double degenerate_curvature,
    Eigen::Vector2d* const unconstrained_direction) {
  // Per eigen-direction of the curvature: a weighted mean of the matched and
  // predicted translations. Negative curvature (not at a minimum) carries no
  // information.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(cost_hessian);
  const Eigen::Vector2d& t_matched = matched.translation();
  const Eigen::Vector2d& t_predicted = predicted.translation();
  Eigen::Vector2d fused = Eigen::Vector2d::Zero();
  if (unconstrained_direction != nullptr) unconstrained_direction->setZero();
  bool found_degenerate = false;
  // Eigenvalues ascend: the first degenerate direction is the lowest.
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector2d direction = solver.eigenvectors().col(i);
    double information = std::max(0., solver.eigenvalues()(i));
    if (information < degenerate_curvature) {
      information = 0.;
      if (unconstrained_direction != nullptr && !found_degenerate) {
        *unconstrained_direction = direction;
      }
      found_degenerate = true;
    }
    fused += direction *
             (information * direction.dot(t_matched) +
              prediction_information * direction.dot(t_predicted)) /
             (information + prediction_information);
  }
  VLOG(1) << "curvature " << solver.eigenvalues().transpose() << " shift "
          << (fused - t_matched).transpose();
  return common::Rigid2d(fused, matched.rotation().angle());
}

common::Rigid2d LocalTrajectoryBuilder2D::ScanMatch(
    const common::Rigid2d& predicted, const sensor::PointCloud& point_cloud,
    const bool heading_sensed,
    Eigen::Vector2d* const unconstrained_direction) const {
  unconstrained_direction->setZero();
  const std::vector<std::shared_ptr<const Submap2D>> submaps =
      active_submaps_.submaps();
  if (submaps.empty()) return predicted;
  const ProbabilityGrid& grid = submaps.front()->grid();
  common::Rigid2d initial = predicted;
  if (options_.use_online_correlative_scan_matching()) {
    (heading_sensed ? sensed_heading_real_time_matcher_ : real_time_matcher_)
        .Match(predicted, point_cloud, grid, &initial);
  }
  common::Rigid2d matched;
  ceres::Solver::Summary summary;
  // The translation term pulls towards the correlative search's cell: the
  // constant-velocity prediction is the weaker guess.
  const Eigen::Vector2d target_translation = initial.translation();
  ceres_matcher_.Match(target_translation, initial, point_cloud, grid, &matched,
                       &summary);
  VLOG(2) << "match predicted " << predicted.translation().transpose()
          << " correlative " << initial.translation().transpose() << " ceres "
          << matched.translation().transpose();
  if (!options_.prediction_fusion().enabled()) return matched;
  return FuseWithPrediction(
      predicted, matched,
      ceres_matcher_.TranslationCostHessian(
          matched, point_cloud, grid,
          options_.prediction_fusion().hessian_step()),
      options_.prediction_fusion().prediction_information(),
      options_.prediction_fusion().degenerate_curvature(),
      unconstrained_direction);
}

common::Rigid2d LocalTrajectoryBuilder2D::SearchRecentScans(
    const sensor::PointCloud& point_cloud, const common::Rigid2d& matched,
    Eigen::Vector2d* const unconstrained_direction) {
  if (!scan_to_scans_matcher_.has_value() ||
      !scan_to_scans_matcher_->HasReference()) {
    return matched;
  }
  const proto::ScanToScansMatcherOptions2D& options =
      options_.scan_to_scans_matcher();
  double matched_score = scan_to_scans_matcher_->Score(matched, point_cloud);
  if (matched_score >= options.trigger_score()) {
    VLOG(1) << "scan to scans: matched " << matched_score << " at " << matched
            << ", not searched";
    return matched;
  }
  ++statistics_.num_scan_to_scans_searches;
  common::Rigid2d found;
  double found_score = scan_to_scans_matcher_->Match(point_cloud, &found);
  VLOG(1) << "scan to scans: matched " << matched_score << " at " << matched
          << ", found " << found_score << " at " << found;
  if (!(found_score >= options.min_search_score()) &&
      scan_to_scans_matcher_->UseFallbackReferences()) {
    // Everything from here on is scored against the fallback references.
    ++statistics_.num_scan_to_scans_fallback_searches;
    matched_score = scan_to_scans_matcher_->Score(matched, point_cloud);
    found_score = scan_to_scans_matcher_->Match(point_cloud, &found);
    VLOG(1) << "scan to scans: with the fallback references matched "
            << matched_score << ", found " << found_score << " at " << found;
  }
  if (!(found_score >=
        matched_score * scan_to_scans_matcher_->MotionWeight(matched) +
            options.min_score_gain()) ||
      !(found_score >= options.min_search_score())) {
    return matched;
  }
  ++statistics_.num_scan_to_scans_corrections;
  const common::Rigid2d rematched = ScanMatch(
      found, point_cloud, /*heading_sensed=*/false, unconstrained_direction);
  const double rematched_score =
      scan_to_scans_matcher_->Score(rematched, point_cloud) *
      scan_to_scans_matcher_->MotionWeight(rematched);
  VLOG(1) << "scan to scans: rematched " << rematched_score << " at "
          << rematched;
  if (rematched_score >= found_score - options.max_rematch_score_loss()) {
    return rematched;
  }
  ++statistics_.num_scan_to_scans_rematches_rejected;
  unconstrained_direction->setZero();
  return found;
}

void LocalTrajectoryBuilder2D::CountFusedScan(const common::Time time,
                                              const bool prediction_only) {
  ++statistics_.num_scans_fused;
  if (!prediction_only) {
    prediction_only_since_.reset();
    return;
  }
  ++statistics_.num_scans_prediction_only;
  if (!prediction_only_since_.has_value()) prediction_only_since_ = time;
  statistics_.longest_prediction_only_seconds =
      std::max(statistics_.longest_prediction_only_seconds,
               common::ToSeconds(time - *prediction_only_since_));
}

Eigen::Vector2d LocalTrajectoryBuilder2D::TrackUnconstrainedRun(
    const common::Time time, const Eigen::Vector2d& direction) {
  const proto::PredictionFusionOptions& options = options_.prediction_fusion();
  if (!(options.unconstrained_run_s() > 0.)) return Eigen::Vector2d::Zero();
  if (!direction.isZero()) {
    if (!run_.since.has_value()) run_.since = time;
    run_.last_prediction_only = time;
    run_.direction = direction;
    run_.constrained_since.reset();
  } else if (run_.since.has_value()) {
    if (!run_.constrained_since.has_value()) run_.constrained_since = time;
    if (common::ToSeconds(time - *run_.constrained_since) >=
        options.unconstrained_run_gap_s()) {
      // The run is over: the scans that follow must not share a submap with
      // its nodes.
      if (common::ToSeconds(run_.last_prediction_only - *run_.since) >=
          options.unconstrained_run_s()) {
        active_submaps_.StartAfresh();
      }
      run_ = UnconstrainedRun();
      return Eigen::Vector2d::Zero();
    }
  }
  if (!run_.since.has_value() ||
      common::ToSeconds(time - *run_.since) < options.unconstrained_run_s()) {
    return Eigen::Vector2d::Zero();
  }
  // A constrained scan inside the run is placed well in a submap that is
  // itself placed by the prediction: it keeps the run's direction.
  return run_.direction;
}

void LocalTrajectoryBuilder2D::TrackSubmapStarts(const common::Time time) {
  std::vector<std::pair<std::shared_ptr<const Submap2D>, common::Time>> starts;
  for (std::shared_ptr<const Submap2D>& submap : active_submaps_.submaps()) {
    const auto known = std::find_if(
        submap_starts_.begin(), submap_starts_.end(),
        [&submap](const auto& start) { return start.first == submap; });
    const common::Time since =
        known != submap_starts_.end() ? known->second : time;
    starts.emplace_back(std::move(submap), since);
  }
  submap_starts_ = std::move(starts);
}

void LocalTrajectoryBuilder2D::SetPoseRefiner(LocalPoseRefiner* const refiner,
                                              const int trajectory_id) {
  pose_refiner_ = refiner;
  refiner_trajectory_id_ = trajectory_id;
}

std::unique_ptr<LocalTrajectoryBuilder2D::MatchingResult>
LocalTrajectoryBuilder2D::AddLaserScan(const sensor::LaserScan& scan) {
  ++statistics_.num_scans;
  if (!first_scan_time_.has_value()) first_scan_time_ = scan.time;
  std::optional<Eigen::Vector3d> up;
  if (options_.imu_gravity().use_imu()) {
    up = gravity_estimator_.UpDirectionAt(scan.time);
    if (!up.has_value() && !gravity_estimator_.has_readings() &&
        scan.time - *first_scan_time_ <=
            common::FromSeconds(
                options_.imu_gravity().max_imu_time_offset_s())) {
      ++statistics_.num_scans_before_imu;
      return nullptr;
    }
  }
  if (!up.has_value()) {
    if (options_.imu_gravity().use_imu()) ++statistics_.num_scans_without_imu;
    up = Eigen::Vector3d::UnitZ();
  }
  const common::Rigid2d predicted =
      extrapolator_.HasPose() ? extrapolator_.ExtrapolatePose(scan.time)
                              : common::Rigid2d::Identity();
  std::vector<float> heights;
  std::vector<char> low;
  sensor::PointCloud points = GravityAlignedPoints(scan, *up, &heights, &low);
  const std::vector<char> unmatched =
      JudgeLowPoints(predicted, &points, &heights, &low);
  if (static_cast<int>(points.size()) < options_.min_num_points()) {
    ++statistics_.num_scans_too_few_points;
    return nullptr;
  }
  sensor::RangeData returns_in_tracking;
  std::vector<char> returns_low;
  for (const int i : sensor::VoxelFilterIndices(
           points, static_cast<float>(options_.voxel_filter_size()))) {
    returns_in_tracking.returns.push_back(points[i]);
    returns_in_tracking.return_heights.push_back(heights[i]);
    returns_low.push_back(low[i]);
  }
  returns_in_tracking.beam_angle_step = sensor::BeamAngleStep(scan);
  const sensor::PointCloud& returns = returns_in_tracking.returns;
  // Match only what was also seen from elsewhere (at the predicted pose), as
  // long as enough of it is left.
  sensor::PointCloud matchable;
  matchable.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    if (!unmatched[i]) matchable.push_back(points[i]);
  }
  const sensor::PointCloud* points_to_match = &matchable;
  sensor::PointCloud confirmed_points;
  if (static_return_filter_.has_value() &&
      options_.static_return_filter().use_for_matching()) {
    for (const int i :
         static_return_filter_->ConfirmedIndices(predicted, matchable)) {
      confirmed_points.push_back(matchable[i]);
    }
    statistics_.num_matching_points += static_cast<int64_t>(matchable.size());
    statistics_.num_matching_points_unconfirmed +=
        static_cast<int64_t>(matchable.size() - confirmed_points.size());
    if (static_cast<int>(confirmed_points.size()) >=
        options_.min_num_points()) {
      points_to_match = &confirmed_points;
    }
  }
  proto::AdaptiveVoxelFilterOptions matching_filter =
      options_.adaptive_voxel_filter();
  matching_filter.set_min_num_points(sensor::AdaptiveVoxelFilterMinNumPoints(
      matching_filter, scan.num_beams > 0
                           ? scan.num_beams
                           : static_cast<int>(scan.beams.size())));
  const sensor::PointCloud matching_cloud =
      sensor::AdaptiveVoxelFilter(*points_to_match, matching_filter);

  const bool heading_sensed =
      extrapolator_.HasPose() && extrapolator_.HeadingFromSensors(scan.time);
  Eigen::Vector2d unconstrained_direction = Eigen::Vector2d::Zero();
  common::Rigid2d local_pose =
      SearchRecentScans(matching_cloud,
                        ScanMatch(predicted, matching_cloud, heading_sensed,
                                  &unconstrained_direction),
                        &unconstrained_direction);
  const Eigen::Quaterniond gravity_alignment = sensor::GravityAlignment(*up);
  LocalPoseRefiner::Scan refiner_scan;
  if (pose_refiner_ != nullptr) {
    refiner_scan.trajectory_id = refiner_trajectory_id_;
    refiner_scan.time = scan.time;
    refiner_scan.gravity_alignment = gravity_alignment;
    refiner_scan.returns = &returns;
    // The prediction's motion from the scan to 't', from wherever local_pose
    // is (before and after the refinement; the extrapolator's pose at the
    // scan's time is the same before and after AddPose).
    refiner_scan.local_pose_at = [this, &local_pose, &scan](common::Time t) {
      return local_pose * extrapolator_.ExtrapolatePose(scan.time).inverse() *
             extrapolator_.ExtrapolatePose(t);
    };
    if (!submap_starts_.empty()) {
      refiner_scan.local_map_since = submap_starts_.front().second;
    }
  }
  bool refined = false;
  if (pose_refiner_ != nullptr && !unconstrained_direction.isZero() &&
      extrapolator_.HasPose()) {
    refiner_scan.local_pose = local_pose;
    const std::optional<double> shift =
        pose_refiner_->RefineAlong(refiner_scan, unconstrained_direction);
    if (shift.has_value()) {
      local_pose = common::Rigid2d(
          local_pose.translation() + *shift * unconstrained_direction,
          local_pose.rotation());
      refined = true;
      ++statistics_.num_scans_refined;
    }
  }
  if (options_.prediction_fusion().enabled() &&
      !active_submaps_.submaps().empty()) {
    if (refined) unconstrained_direction.setZero();
    CountFusedScan(scan.time, !unconstrained_direction.isZero());
    unconstrained_direction =
        TrackUnconstrainedRun(scan.time, unconstrained_direction);
  }
  extrapolator_.AddPose(scan.time, local_pose);
  if (pose_refiner_ != nullptr) {
    refiner_scan.local_pose = local_pose;
    pose_refiner_->AddScan(refiner_scan);
  }

  const common::Rigid3d local_pose_3d = common::Rigid3d::FromRigid2(local_pose);
  auto result = std::make_unique<MatchingResult>();
  result->time = scan.time;
  result->local_pose = local_pose;
  result->range_data_in_local = sensor::TransformRangeData(
      returns_in_tracking, local_pose_3d.cast<float>());
  if (motion_filter_.IsSimilar(scan.time, local_pose_3d)) return result;

  auto insertion = std::make_unique<InsertionResult>();
  if (static_return_filter_.has_value() &&
      options_.static_return_filter().use_for_insertion()) {
    sensor::RangeData confirmed;
    confirmed.origin = result->range_data_in_local.origin;
    confirmed.beam_angle_step = result->range_data_in_local.beam_angle_step;
    for (const int i :
         static_return_filter_->ConfirmedIndices(local_pose, returns)) {
      confirmed.returns.push_back(result->range_data_in_local.returns[i]);
      confirmed.return_heights.push_back(
          result->range_data_in_local.return_heights[i]);
    }
    statistics_.num_inserted_returns += static_cast<int64_t>(returns.size());
    statistics_.num_inserted_returns_unconfirmed +=
        static_cast<int64_t>(returns.size() - confirmed.returns.size());
    insertion->insertion_submaps = active_submaps_.InsertRangeData(confirmed);
  } else {
    insertion->insertion_submaps =
        active_submaps_.InsertRangeData(result->range_data_in_local);
  }
  TrackSubmapStarts(scan.time);
  statistics_.num_nodes_beyond_max_submap_side =
      active_submaps_.num_range_data_beyond_max_side();
  if (scan_to_scans_matcher_.has_value()) {
    scan_to_scans_matcher_->AddReferenceScan(
        local_pose, result->range_data_in_local.returns);
  }
  if (static_return_filter_.has_value()) {
    static_return_filter_->Remember(local_pose.translation().cast<float>(),
                                    result->range_data_in_local.returns,
                                    returns_low);
  }
  auto data = std::make_shared<TrajectoryNode::Data>();
  data->time = scan.time;
  data->gravity_alignment = gravity_alignment;
  data->filtered_gravity_aligned_point_cloud = matching_cloud;
  data->gravity_aligned_returns = returns;
  data->local_pose = local_pose_3d;
  data->unconstrained_direction =
      local_pose.rotation().inverse() * unconstrained_direction;
  insertion->constant_data = std::move(data);
  result->insertion_result = std::move(insertion);
  ++statistics_.num_nodes;
  return result;
}

}  // namespace mapping
}  // namespace thermal_slam
