// The shipped defaults of global SLAM load into the options proto.

#include "common/lua_configuration.h"
#include "gtest/gtest.h"
#include "proto/pose_graph_options.pb.h"

namespace thermal_slam {
namespace mapping {
namespace {

TEST(PoseGraphOptionsTest, ShippedDefaultsLoad) {
  const common::ConfigurationFileResolver resolver(
      {std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files"});
  proto::PoseGraphOptions options;
  const absl::Status status = common::LoadLuaConfigurationFromString(
      resolver, "include \"pose_graph.lua\"\nreturn POSE_GRAPH", "test.lua",
      &options);
  ASSERT_TRUE(status.ok()) << status;
  // The method's weights.
  EXPECT_EQ(options.optimization().translation_weight(), 5.);
  EXPECT_EQ(options.optimization().rotation_weight(), 400.);
  EXPECT_GT(options.constraint_builder()
                .fast_correlative_scan_matcher()
                .branch_and_bound_depth(),
            0);
  // Overriding the loop closure refinement leaves local SLAM's table alone.
  proto::CeresScanMatcherOptions2D local;
  ASSERT_TRUE(common::LoadLuaConfigurationFromString(
                  resolver,
                  "include \"pose_graph.lua\"\nreturn CERES_SCAN_MATCHER_2D",
                  "test.lua", &local)
                  .ok());
  EXPECT_NE(local.occupied_space_weight(), options.constraint_builder()
                                               .ceres_scan_matcher()
                                               .occupied_space_weight());
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
