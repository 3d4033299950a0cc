#include "thermal_slam/thermal/thermal_options_validation.h"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "common/lua_configuration.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace thermal {
namespace {

using ::testing::HasSubstr;

proto::ThermalOptions ShippedDefaults() {
  const common::ConfigurationFileResolver resolver(
      {std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files"});
  proto::ThermalOptions options;
  const absl::Status status = common::LoadLuaConfigurationFromString(
      resolver, "include \"thermal.lua\"\nreturn THERMAL", "test.lua",
      &options);
  EXPECT_TRUE(status.ok()) << status;
  return options;
}

TEST(ThermalOptionsValidationTest, ShippedDefaultsAreValid) {
  const absl::Status status = ValidateThermalOptions(ShippedDefaults());
  EXPECT_TRUE(status.ok()) << status;
}

TEST(ThermalOptionsValidationTest, NamesTheKeyOfEveryGroup) {
  const double nan = std::nan("");
  const std::vector<
      std::pair<std::string, std::function<void(proto::ThermalOptions*)>>>
      cases = {
          {"thermal.extrusion.vertical_spacing",
           [](auto* o) { o->mutable_extrusion()->set_vertical_spacing(0.); }},
          {"thermal.extrusion.max_range",
           [](auto* o) { o->mutable_extrusion()->set_max_range(0.2); }},
          {"thermal.projection.max_incidence_angle",
           [](auto* o) {
             o->mutable_projection()->set_max_incidence_angle(2.);
           }},
          {"thermal.projection.max_image_time_offset_s",
           [nan](auto* o) {
             o->mutable_projection()->set_max_image_time_offset_s(nan);
           }},
          {"thermal.projection.normal_estimation_half_window",
           [](auto* o) {
             o->mutable_projection()->set_normal_estimation_half_window(0);
           }},
          {"thermal.projection.column_continuity.min_resume_points",
           [](auto* o) {
             o->mutable_projection()
                 ->mutable_column_continuity()
                 ->set_min_resume_points(0);
           }},
          {"thermal.non_wall_filter.max_inconsistent_fraction",
           [](auto* o) {
             o->mutable_non_wall_filter()->set_max_inconsistent_fraction(1.5);
           }},
          {"thermal.non_wall_filter.segment_connection_distance",
           [](auto* o) {
             o->mutable_non_wall_filter()->set_segment_connection_distance(0.);
           }},
          {"thermal.map.voxel_size",
           [](auto* o) { o->mutable_map()->set_voxel_size(-0.05); }},
          {"thermal.map.min_views",
           [](auto* o) { o->mutable_map()->set_min_views(0); }},
          {"thermal.residuals.max_pairs_per_node",
           [](auto* o) { o->mutable_residuals()->set_max_pairs_per_node(-1); }},
          {"thermal.residuals.huber_scale",
           [](auto* o) { o->mutable_residuals()->set_huber_scale(0.); }},
          {"thermal.residuals.normal_weight",
           [nan](auto* o) { o->mutable_residuals()->set_normal_weight(nan); }},
          {"thermal.residuals.correspondence_reuse_max_rotation",
           [](auto* o) {
             o->mutable_residuals()->set_correspondence_reuse_max_rotation(
                 -0.01);
           }},
          {"thermal.residuals.max_point_range",
           [](auto* o) { o->mutable_residuals()->set_max_point_range(-1.); }},
          {"thermal.residuals.num_search_threads",
           [](auto* o) { o->mutable_residuals()->set_num_search_threads(0); }},
          {"thermal.output.colour_scale_max",
           [](auto* o) { o->mutable_output()->set_colour_scale_max(5.); }},
          {"thermal.output.top_view_resolution",
           [](auto* o) { o->mutable_output()->set_top_view_resolution(0.); }},
          {"thermal.num_cloud_threads",
           [](auto* o) { o->set_num_cloud_threads(-1); }},
      };
  for (const auto& [key, mutate] : cases) {
    proto::ThermalOptions options = ShippedDefaults();
    mutate(&options);
    const absl::Status status = ValidateThermalOptions(options);
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << key;
    EXPECT_THAT(std::string(status.message()), HasSubstr(key + ": expected"));
  }
}

TEST(ThermalOptionsValidationTest, MessageHasTheValue) {
  proto::ThermalOptions options = ShippedDefaults();
  options.mutable_extrusion()->set_vertical_spacing(-0.05);
  EXPECT_EQ(ValidateThermalOptions(options).message(),
            "thermal.extrusion.vertical_spacing: expected a finite number > "
            "0, got -0.05");
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
