#ifndef THERMAL_SLAM_MAPPING_OPTIONS_VALIDATION_H_
#define THERMAL_SLAM_MAPPING_OPTIONS_VALIDATION_H_

#include "absl/status/status.h"
#include "proto/filters_options.pb.h"
#include "proto/pose_graph_options.pb.h"
#include "proto/thermal_slam_options.pb.h"
#include "proto/trajectory_builder_options.pb.h"

// One validation pass over the options of mapping/ as loaded from Lua, run
// before anything is constructed (MapBuilder::Create, `thermal_slam run` and
// `config`), so that a bad value is an error naming its key instead of a CHECK
// failure or silent misbehaviour deep in SLAM. Each Validate*Options function
// checks one options message and names the failing field by its key path
// starting with the field name its parent gives the message (as
// ValidateSubmapsOptions' "submaps.num_range_data"); the composite ones
// prefix their children's messages, so ValidateMapBuilderOptions names the
// full Lua key path, e.g. "trajectory_builder.submaps.num_range_data:
// expected >= 1, got 0".

namespace thermal_slam {
namespace mapping {

// "adaptive_voxel_filter.<key>": max_length and max_range finite and > 0,
// min_num_points >= 1.
absl::Status ValidateAdaptiveVoxelFilterOptions(
    const proto::AdaptiveVoxelFilterOptions& options);

// "static_return_filter.<key>": match_radius and max_history_travel finite
// and > 0, min_baseline finite and >= 0, min_confirming_nodes and
// max_history_nodes >= 1 (checked when disabled too: the values are in the
// file and would be wrong the day it is enabled).
// prediction_fusion.*: prediction_information and hessian_step > 0,
// degenerate_curvature >= 0, all finite.
absl::Status ValidatePredictionFusionOptions(
    const proto::PredictionFusionOptions& options);
absl::Status ValidateStaticReturnFilterOptions(
    const proto::StaticReturnFilterOptions& options);

// "trajectory_builder.<key path>": voxel_filter_size finite and > 0,
// min_num_points >= 1, and every group of local SLAM (submaps, imu_gravity,
// adaptive_voxel_filter, real_time_correlative_scan_matcher,
// ceres_scan_matcher, motion_filter, pose_extrapolator,
// static_return_filter).
absl::Status ValidateTrajectoryBuilderOptions(
    const proto::TrajectoryBuilderOptions& options);

// "constraint_builder.<key path>": sampling_ratio in [0, 1],
// max_constraint_distance finite and >= 0, min_score and
// global_localization_min_score in [0, 1], loop closure weights finite and
// >= 0, the fast correlative and Ceres matchers' options.
absl::Status ValidateConstraintBuilderOptions(
    const proto::ConstraintBuilderOptions& options);

// "optimization.<key>": weights, Huber scales and function_tolerance finite
// and >= 0, max_num_iterations >= 0, num_threads >= 1.
absl::Status ValidateOptimizationOptions(
    const proto::OptimizationOptions& options);

// "pose_graph.<key path>": optimize_every_n_nodes, max_num_final_iterations,
// num_background_threads and max_queued_nodes >= 0, global_sampling_ratio in
// [0, 1], global_constraint_search_after_n_seconds finite and >= 0,
// optimization and constraint_builder.
absl::Status ValidatePoseGraphOptions(const proto::PoseGraphOptions& options);

// What MapBuilder uses: "sensors.", "trajectory_builder." and "pose_graph."
// key paths.
absl::Status ValidateMapBuilderOptions(
    const proto::ThermalSlamOptions& options);

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_OPTIONS_VALIDATION_H_
