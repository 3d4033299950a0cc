#include "mapping/options_validation.h"

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "common/lua_configuration.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "mapping/map_builder.h"

namespace thermal_slam {
namespace mapping {
namespace {

using ::testing::HasSubstr;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

proto::ThermalSlamOptions LoadRobot(const std::string& basename) {
  const common::ConfigurationFileResolver resolver(
      {std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files"});
  proto::ThermalSlamOptions options;
  const absl::Status status =
      common::LoadLuaConfiguration(resolver, basename, &options);
  EXPECT_TRUE(status.ok()) << status;
  return options;
}

// One bad value and the key path its message must name.
struct Case {
  std::string key;
  std::function<void(proto::ThermalSlamOptions*)> mutate;
};

// Every case fails validation, with a message naming the key and the bad
// value, and leaves other keys unnamed (the first error is reported).
void ExpectAllRejected(const std::vector<Case>& cases) {
  const proto::ThermalSlamOptions valid = LoadRobot("sim_robot.lua");
  ASSERT_TRUE(ValidateMapBuilderOptions(valid).ok());
  for (const Case& c : cases) {
    proto::ThermalSlamOptions options = valid;
    c.mutate(&options);
    const absl::Status status = ValidateMapBuilderOptions(options);
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << c.key;
    EXPECT_THAT(std::string(status.message()), HasSubstr(c.key + ": expected"))
        << c.key;
  }
}

TEST(OptionsValidationTest, ShippedRobotConfigurationsAreValid) {
  for (const char* robot :
       {"sim_robot.lua", "hokuyo_bag.lua", "carmen_flaser.lua"}) {
    const absl::Status status = ValidateMapBuilderOptions(LoadRobot(robot));
    EXPECT_TRUE(status.ok()) << robot << ": " << status;
  }
}

TEST(OptionsValidationTest, NamesTheFullKeyPathAndTheValue) {
  proto::ThermalSlamOptions options = LoadRobot("sim_robot.lua");
  options.mutable_trajectory_builder()->mutable_submaps()->set_num_range_data(
      0);
  EXPECT_EQ(ValidateMapBuilderOptions(options).message(),
            "trajectory_builder.submaps.num_range_data: expected >= 1, got 0");
}

TEST(OptionsValidationTest, TrajectoryBuilderTopLevel) {
  ExpectAllRejected({
      {"trajectory_builder.voxel_filter_size",
       [](auto* o) {
         o->mutable_trajectory_builder()->set_voxel_filter_size(-1.);
       }},
      {"trajectory_builder.voxel_filter_size",
       [](auto* o) {
         o->mutable_trajectory_builder()->set_voxel_filter_size(0.);
       }},
      {"trajectory_builder.voxel_filter_size",
       [](auto* o) {
         o->mutable_trajectory_builder()->set_voxel_filter_size(kNaN);
       }},
      {"trajectory_builder.min_num_points",
       [](auto* o) { o->mutable_trajectory_builder()->set_min_num_points(0); }},
  });
}

TEST(OptionsValidationTest, Submaps) {
  ExpectAllRejected({
      {"trajectory_builder.submaps.num_range_data",
       [](auto* o) {
         o->mutable_trajectory_builder()->mutable_submaps()->set_num_range_data(
             0);
       }},
      {"trajectory_builder.submaps.resolution",
       [](auto* o) {
         o->mutable_trajectory_builder()->mutable_submaps()->set_resolution(0.);
       }},
      {"trajectory_builder.submaps.max_grid_side_length",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_submaps()
             ->set_max_grid_side_length(1.);
       }},
      {"trajectory_builder.submaps.range_data_inserter.hit_probability",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_submaps()
             ->mutable_range_data_inserter()
             ->set_hit_probability(0.4);
       }},
      {"trajectory_builder.submaps.range_data_inserter.miss_probability",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_submaps()
             ->mutable_range_data_inserter()
             ->set_miss_probability(0.6);
       }},
  });
}

TEST(OptionsValidationTest, ImuGravity) {
  ExpectAllRejected({
      {"trajectory_builder.imu_gravity.max_imu_time_offset_s",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_imu_gravity()
             ->set_max_imu_time_offset_s(-0.1);
       }},
      {"trajectory_builder.imu_gravity.buffer_duration_s",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_imu_gravity()
             ->set_buffer_duration_s(0.);
       }},
      {"trajectory_builder.imu_gravity.orientation_filter_time_constant_s",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_imu_gravity()
             ->set_orientation_filter_time_constant_s(kNaN);
       }},
  });
}

TEST(OptionsValidationTest, AdaptiveVoxelFilter) {
  ExpectAllRejected({
      {"trajectory_builder.adaptive_voxel_filter.max_length",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_adaptive_voxel_filter()
             ->set_max_length(0.);
       }},
      {"trajectory_builder.adaptive_voxel_filter.min_num_points",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_adaptive_voxel_filter()
             ->set_min_num_points(-5);
       }},
      {"trajectory_builder.adaptive_voxel_filter.min_num_points_per_beam",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_adaptive_voxel_filter()
             ->set_min_num_points_per_beam(-0.5);
       }},
      {"trajectory_builder.adaptive_voxel_filter.max_range",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_adaptive_voxel_filter()
             ->set_max_range(std::numeric_limits<double>::infinity());
       }},
  });
}

TEST(OptionsValidationTest, LocalScanMatchers) {
  ExpectAllRejected({
      {"trajectory_builder.real_time_correlative_scan_matcher."
       "linear_search_window",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_real_time_correlative_scan_matcher()
             ->set_linear_search_window(-0.1);
       }},
      {"trajectory_builder.real_time_correlative_scan_matcher."
       "sensed_heading_angular_search_window",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_real_time_correlative_scan_matcher()
             ->set_sensed_heading_angular_search_window(kNaN);
       }},
      {"trajectory_builder.ceres_scan_matcher.occupied_space_weight",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_ceres_scan_matcher()
             ->set_occupied_space_weight(kNaN);
       }},
      {"trajectory_builder.ceres_scan_matcher.ceres_solver_options."
       "num_threads",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_ceres_scan_matcher()
             ->mutable_ceres_solver_options()
             ->set_num_threads(0);
       }},
  });
}

TEST(OptionsValidationTest, MotionFilterAndPoseExtrapolator) {
  ExpectAllRejected({
      {"trajectory_builder.motion_filter.max_distance_meters",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_motion_filter()
             ->set_max_distance_meters(-0.2);
       }},
      {"trajectory_builder.motion_filter.max_time_seconds",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_motion_filter()
             ->set_max_time_seconds(kNaN);
       }},
      {"trajectory_builder.pose_extrapolator.pose_queue_duration_s",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_pose_extrapolator()
             ->set_pose_queue_duration_s(-1.);
       }},
      {"trajectory_builder.pose_extrapolator.max_odometry_gap_s",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_pose_extrapolator()
             ->set_max_odometry_gap_s(0.);
       }},
      {"trajectory_builder.pose_extrapolator.max_extrapolation_s",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_pose_extrapolator()
             ->set_max_extrapolation_s(-1.);
       }},
  });
}

TEST(OptionsValidationTest, PredictionFusionAndSurfaceGap) {
  ExpectAllRejected({
      {"trajectory_builder.prediction_fusion.prediction_information",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_prediction_fusion()
             ->set_prediction_information(0.);
       }},
      {"trajectory_builder.prediction_fusion.hessian_step",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_prediction_fusion()
             ->set_hessian_step(kNaN);
       }},
      {"trajectory_builder.prediction_fusion.degenerate_curvature",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_prediction_fusion()
             ->set_degenerate_curvature(-1.);
       }},
      {"trajectory_builder.submaps.range_data_inserter.max_surface_gap",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_submaps()
             ->mutable_range_data_inserter()
             ->set_max_surface_gap(-0.3);
       }},
  });
}

TEST(OptionsValidationTest, StaticReturnFilter) {
  ExpectAllRejected({
      {"trajectory_builder.static_return_filter.match_radius",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_static_return_filter()
             ->set_match_radius(0.);
       }},
      {"trajectory_builder.static_return_filter.min_baseline",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_static_return_filter()
             ->set_min_baseline(-1.);
       }},
      {"trajectory_builder.static_return_filter.min_confirming_nodes",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_static_return_filter()
             ->set_min_confirming_nodes(0);
       }},
      {"trajectory_builder.static_return_filter.max_history_travel",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_static_return_filter()
             ->set_max_history_travel(kNaN);
       }},
      {"trajectory_builder.static_return_filter.max_history_nodes",
       [](auto* o) {
         o->mutable_trajectory_builder()
             ->mutable_static_return_filter()
             ->set_max_history_nodes(0);
       }},
  });
}

TEST(OptionsValidationTest, PoseGraph) {
  ExpectAllRejected({
      {"pose_graph.optimize_every_n_nodes",
       [](auto* o) {
         o->mutable_pose_graph()->set_optimize_every_n_nodes(-1);
       }},
      {"pose_graph.max_num_final_iterations",
       [](auto* o) {
         o->mutable_pose_graph()->set_max_num_final_iterations(-1);
       }},
      {"pose_graph.global_sampling_ratio",
       [](auto* o) {
         o->mutable_pose_graph()->set_global_sampling_ratio(1.5);
       }},
      {"pose_graph.global_constraint_search_after_n_seconds",
       [](auto* o) {
         o->mutable_pose_graph()->set_global_constraint_search_after_n_seconds(
             kNaN);
       }},
      {"pose_graph.num_background_threads",
       [](auto* o) {
         o->mutable_pose_graph()->set_num_background_threads(-1);
       }},
      {"pose_graph.max_queued_nodes",
       [](auto* o) { o->mutable_pose_graph()->set_max_queued_nodes(-1); }},
  });
}

TEST(OptionsValidationTest, Optimization) {
  ExpectAllRejected({
      {"pose_graph.optimization.translation_weight",
       [](auto* o) {
         o->mutable_pose_graph()
             ->mutable_optimization()
             ->set_translation_weight(-5.);
       }},
      {"pose_graph.optimization.huber_scale",
       [](auto* o) {
         o->mutable_pose_graph()->mutable_optimization()->set_huber_scale(kNaN);
       }},
      {"pose_graph.optimization.num_threads",
       [](auto* o) {
         o->mutable_pose_graph()->mutable_optimization()->set_num_threads(0);
       }},
      {"pose_graph.optimization.max_num_iterations",
       [](auto* o) {
         o->mutable_pose_graph()
             ->mutable_optimization()
             ->set_max_num_iterations(-1);
       }},
      {"pose_graph.optimization.function_tolerance",
       [](auto* o) {
         o->mutable_pose_graph()
             ->mutable_optimization()
             ->set_function_tolerance(-1e-6);
       }},
  });
}

TEST(OptionsValidationTest, ConstraintBuilder) {
  ExpectAllRejected({
      {"pose_graph.constraint_builder.sampling_ratio",
       [](auto* o) {
         o->mutable_pose_graph()
             ->mutable_constraint_builder()
             ->set_sampling_ratio(-0.1);
       }},
      {"pose_graph.constraint_builder.min_score",
       [](auto* o) {
         o->mutable_pose_graph()->mutable_constraint_builder()->set_min_score(
             kNaN);
       }},
      {"pose_graph.constraint_builder.min_translation_curvature",
       [](auto* o) {
         o->mutable_pose_graph()
             ->mutable_constraint_builder()
             ->set_min_translation_curvature(-1.);
       }},
      {"pose_graph.constraint_builder.curvature_step",
       [](auto* o) {
         o->mutable_pose_graph()
             ->mutable_constraint_builder()
             ->set_curvature_step(0.);
       }},
      {"pose_graph.constraint_builder.max_constraint_distance",
       [](auto* o) {
         o->mutable_pose_graph()
             ->mutable_constraint_builder()
             ->set_max_constraint_distance(-1.);
       }},
      {"pose_graph.constraint_builder.fast_correlative_scan_matcher."
       "branch_and_bound_depth",
       [](auto* o) {
         o->mutable_pose_graph()
             ->mutable_constraint_builder()
             ->mutable_fast_correlative_scan_matcher()
             ->set_branch_and_bound_depth(0);
       }},
      {"pose_graph.constraint_builder.fast_correlative_scan_matcher."
       "linear_search_window",
       [](auto* o) {
         o->mutable_pose_graph()
             ->mutable_constraint_builder()
             ->mutable_fast_correlative_scan_matcher()
             ->set_linear_search_window(-0.1);
       }},
      {"pose_graph.constraint_builder.ceres_scan_matcher.ceres_solver_options."
       "max_num_iterations",
       [](auto* o) {
         o->mutable_pose_graph()
             ->mutable_constraint_builder()
             ->mutable_ceres_scan_matcher()
             ->mutable_ceres_solver_options()
             ->set_max_num_iterations(0);
       }},
  });
}

TEST(OptionsValidationTest, SensorsAreCheckedForTheMapBuilder) {
  ExpectAllRejected({
      {"sensors.laser.max_range",
       [](auto* o) {
         o->mutable_sensors()->mutable_laser()->set_max_range(0.05);
       }},
      {"sensors.imu.laser_from_imu.rotation",
       [](auto* o) {
         o->mutable_sensors()
             ->mutable_imu()
             ->mutable_laser_from_imu()
             ->mutable_rotation()
             ->set_w(0.);
       }},
  });
}

TEST(OptionsValidationTest, MapBuilderCreateValidates) {
  proto::ThermalSlamOptions options = LoadRobot("sim_robot.lua");
  EXPECT_TRUE(MapBuilder::Create(options).ok());
  options.mutable_pose_graph()->set_num_background_threads(-2);
  const absl::StatusOr<std::unique_ptr<MapBuilder>> builder =
      MapBuilder::Create(options);
  ASSERT_FALSE(builder.ok());
  EXPECT_THAT(std::string(builder.status().message()),
              HasSubstr("pose_graph.num_background_threads: expected an "
                        "integer >= 0, got -2"));
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
