#include "mapping/options_validation.h"

#include <cmath>
#include <string>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "common/options_checks.h"
#include "mapping/motion_filter.h"
#include "mapping/pose_extrapolator_2d.h"
#include "mapping/scan_matching/ceres_scan_matcher_2d.h"
#include "mapping/scan_matching/fast_correlative_scan_matcher_2d.h"
#include "mapping/scan_matching/real_time_correlative_scan_matcher_2d.h"
#include "mapping/scan_matching/scan_to_scans_matcher_2d.h"
#include "mapping/submap_2d.h"
#include "sensor/imu_gravity.h"
#include "sensor/sensor_options_validation.h"

namespace thermal_slam {
namespace mapping {
namespace {

using common::CheckAtLeast;
using common::CheckFinite;
using common::CheckRatio;
using common::FirstError;
using common::Prefixed;

}  // namespace

absl::Status ValidateAdaptiveVoxelFilterOptions(
    const proto::AdaptiveVoxelFilterOptions& options) {
  return FirstError({CheckFinite("adaptive_voxel_filter.",
                                 {{"max_length", options.max_length()},
                                  {"max_range", options.max_range()}},
                                 /*positive=*/true),
                     CheckFinite("adaptive_voxel_filter.",
                                 {{"min_num_points_per_beam",
                                   options.min_num_points_per_beam()}},
                                 /*positive=*/false),
                     CheckAtLeast("adaptive_voxel_filter.min_num_points",
                                  options.min_num_points(), 1)});
}

absl::Status ValidateStaticReturnFilterOptions(
    const proto::StaticReturnFilterOptions& options) {
  return FirstError(
      {CheckFinite("static_return_filter.",
                   {{"match_radius", options.match_radius()},
                    {"max_history_travel", options.max_history_travel()}},
                   /*positive=*/true),
       CheckFinite("static_return_filter.",
                   {{"min_baseline", options.min_baseline()}},
                   /*positive=*/false),
       CheckAtLeast("static_return_filter.min_confirming_nodes",
                    options.min_confirming_nodes(), 1),
       CheckAtLeast("static_return_filter.max_history_nodes",
                    options.max_history_nodes(), 1)});
}

absl::Status ValidatePredictionFusionOptions(
    const proto::PredictionFusionOptions& options) {
  return FirstError(
      {CheckFinite(
           "prediction_fusion.",
           {{"prediction_information", options.prediction_information()},
            {"hessian_step", options.hessian_step()}},
           /*positive=*/true),
       CheckFinite(
           "prediction_fusion.",
           {{"degenerate_curvature", options.degenerate_curvature()},
            {"unconstrained_run_s", options.unconstrained_run_s()},
            {"unconstrained_run_gap_s", options.unconstrained_run_gap_s()}},
           /*positive=*/false)});
}

absl::Status ValidateTrajectoryBuilderOptions(
    const proto::TrajectoryBuilderOptions& options) {
  return Prefixed(
      "trajectory_builder.",
      FirstError(
          {ValidateSubmapsOptions(options.submaps()),
           sensor::ValidateImuGravityOptions(options.imu_gravity()),
           CheckFinite("", {{"voxel_filter_size", options.voxel_filter_size()}},
                       /*positive=*/true),
           ValidateAdaptiveVoxelFilterOptions(options.adaptive_voxel_filter()),
           CheckAtLeast("min_num_points", options.min_num_points(), 1),
           scan_matching::ValidateRealTimeCorrelativeScanMatcherOptions(
               options.real_time_correlative_scan_matcher()),
           scan_matching::ValidateCeresScanMatcherOptions(
               options.ceres_scan_matcher()),
           ValidateMotionFilterOptions(options.motion_filter()),
           ValidatePoseExtrapolatorOptions(options.pose_extrapolator()),
           ValidateStaticReturnFilterOptions(options.static_return_filter()),
           ValidatePredictionFusionOptions(options.prediction_fusion()),
           scan_matching::ValidateScanToScansMatcherOptions(
               options.scan_to_scans_matcher())}));
}

absl::Status ValidateConstraintBuilderOptions(
    const proto::ConstraintBuilderOptions& options) {
  return Prefixed(
      "constraint_builder.",
      FirstError(
          {CheckRatio("sampling_ratio", options.sampling_ratio()),
           CheckFinite(
               "",
               {{"max_constraint_distance", options.max_constraint_distance()},
                {"loop_closure_translation_weight",
                 options.loop_closure_translation_weight()},
                {"loop_closure_rotation_weight",
                 options.loop_closure_rotation_weight()},
                {"min_translation_curvature",
                 options.min_translation_curvature()}},
               /*positive=*/false),
           CheckFinite("", {{"curvature_step", options.curvature_step()}},
                       /*positive=*/true),
           CheckRatio("min_score", options.min_score()),
           CheckRatio("global_localization_min_score",
                      options.global_localization_min_score()),
           scan_matching::ValidateFastCorrelativeScanMatcherOptions(
               options.fast_correlative_scan_matcher()),
           scan_matching::ValidateCeresScanMatcherOptions(
               options.ceres_scan_matcher())}));
}

absl::Status ValidateOptimizationOptions(
    const proto::OptimizationOptions& options) {
  return Prefixed(
      "optimization.",
      FirstError(
          {CheckFinite(
               "",
               {{"translation_weight", options.translation_weight()},
                {"rotation_weight", options.rotation_weight()},
                {"huber_scale", options.huber_scale()},
                {"rotation_huber_scale", options.rotation_huber_scale()},
                {"local_slam_pose_translation_weight",
                 options.local_slam_pose_translation_weight()},
                {"local_slam_pose_rotation_weight",
                 options.local_slam_pose_rotation_weight()},
                {"function_tolerance", options.function_tolerance()}},
               /*positive=*/false),
           CheckAtLeast("max_num_iterations", options.max_num_iterations(), 0),
           CheckAtLeast("num_threads", options.num_threads(), 1),
           CheckRatio("unconstrained_direction_weight_scale",
                      options.unconstrained_direction_weight_scale())}));
}

absl::Status ValidatePoseGraphOptions(const proto::PoseGraphOptions& options) {
  return Prefixed(
      "pose_graph.",
      FirstError(
          {CheckAtLeast("optimize_every_n_nodes",
                        options.optimize_every_n_nodes(), 0),
           ValidateOptimizationOptions(options.optimization()),
           ValidateConstraintBuilderOptions(options.constraint_builder()),
           CheckAtLeast("max_num_final_iterations",
                        options.max_num_final_iterations(), 0),
           CheckRatio("global_sampling_ratio", options.global_sampling_ratio()),
           CheckFinite("",
                       {{"global_constraint_search_after_n_seconds",
                         options.global_constraint_search_after_n_seconds()}},
                       /*positive=*/false),
           CheckAtLeast("num_background_threads",
                        options.num_background_threads(), 0),
           CheckAtLeast("max_queued_nodes", options.max_queued_nodes(), 0)}));
}

absl::Status ValidateMapBuilderOptions(
    const proto::ThermalSlamOptions& options) {
  return FirstError(
      {sensor::ValidateSensorSetupOptions(options.sensors()),
       ValidateTrajectoryBuilderOptions(options.trajectory_builder()),
       ValidatePoseGraphOptions(options.pose_graph())});
}

}  // namespace mapping
}  // namespace thermal_slam
