#include "thermal_slam/app/run_summary.h"

#include <algorithm>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace app {
namespace {

TEST(RunSummaryTest, LocalSlamWithoutStaticReturnFilter) {
  mapping::LocalTrajectoryBuilder2D::Statistics statistics;
  statistics.num_scans = 200;
  statistics.num_scans_without_imu = 3;
  statistics.num_scans_too_few_points = 1;
  statistics.num_nodes = 50;
  statistics.num_nodes_beyond_max_submap_side = 2;
  EXPECT_EQ(LocalSlamSummary(statistics),
            "local SLAM: 200 scans, 50 nodes\n"
            "  scans without an IMU reading (taken as level): 3 (1.5%)\n"
            "  scans skipped, too few points: 1 (0.5%)\n"
            "  nodes left out of a submap, grid beyond "
            "submaps.max_grid_side_length: 2 (4.0%)\n"
            "  static return filter: off\n");
}

TEST(RunSummaryTest, LocalSlamWithStaticReturnFilter) {
  mapping::LocalTrajectoryBuilder2D::Statistics statistics;
  statistics.num_scans = 10;
  statistics.num_nodes = 4;
  statistics.num_matching_points = 1000;
  statistics.num_matching_points_unconfirmed = 250;
  statistics.num_inserted_returns = 400;
  statistics.num_inserted_returns_unconfirmed = 40;
  EXPECT_EQ(LocalSlamSummary(statistics),
            "local SLAM: 10 scans, 4 nodes\n"
            "  scans without an IMU reading (taken as level): 0 (0.0%)\n"
            "  scans skipped, too few points: 0 (0.0%)\n"
            "  nodes left out of a submap, grid beyond "
            "submaps.max_grid_side_length: 0 (0.0%)\n"
            "  static return filter, unconfirmed (dropped): matching points "
            "250 (25.0%) of 1000, inserted returns 40 (10.0%) of 400\n");
}

TEST(RunSummaryTest, StaticReturnFilterForMatchingOnly) {
  mapping::LocalTrajectoryBuilder2D::Statistics statistics;
  statistics.num_scans = 10;
  statistics.num_nodes = 4;
  statistics.num_matching_points = 1000;
  statistics.num_matching_points_unconfirmed = 5;
  statistics.num_low_returns = 200;
  statistics.num_low_returns_off_structures = 150;
  EXPECT_EQ(LocalSlamSummary(statistics),
            "local SLAM: 10 scans, 4 nodes\n"
            "  scans without an IMU reading (taken as level): 0 (0.0%)\n"
            "  scans skipped, too few points: 0 (0.0%)\n"
            "  nodes left out of a submap, grid beyond "
            "submaps.max_grid_side_length: 0 (0.0%)\n"
            "  returns low enough to be the floor (imu_gravity.floor_margin): "
            "200, not matched, off structures: 150 (75.0%)\n"
            "  static return filter, unconfirmed (dropped): matching points "
            "5 (0.5%) of 1000\n");
}

TEST(RunSummaryTest, PredictionOnlyScansWhenFusionIsOn) {
  mapping::LocalTrajectoryBuilder2D::Statistics statistics;
  statistics.num_scans = 400;
  statistics.num_nodes = 100;
  statistics.num_scans_fused = 399;
  statistics.num_scans_prediction_only = 133;
  statistics.longest_prediction_only_seconds = 61.24;
  EXPECT_EQ(LocalSlamSummary(statistics),
            "local SLAM: 400 scans, 100 nodes\n"
            "  scans without an IMU reading (taken as level): 0 (0.0%)\n"
            "  scans skipped, too few points: 0 (0.0%)\n"
            "  nodes left out of a submap, grid beyond "
            "submaps.max_grid_side_length: 0 (0.0%)\n"
            "  scans whose match fixed one direction only, the motion "
            "prediction the other (prediction_fusion.degenerate_curvature): "
            "133 (33.3%) of 399 fused, longest run 61.2 s\n"
            "  static return filter: off\n");
}

TEST(RunSummaryTest, SaysHowManyScansThermalOdometryFixed) {
  mapping::LocalTrajectoryBuilder2D::Statistics statistics;
  statistics.num_scans = 400;
  statistics.num_scans_fused = 399;
  statistics.num_scans_prediction_only = 100;
  statistics.num_scans_refined = 33;
  EXPECT_THAT(LocalSlamSummary(statistics),
              ::testing::HasSubstr(
                  "  scans whose match fixed one direction only, the walls' "
                  "thermal texture the other (thermal.odometry): 33 (8.3%) of "
                  "399 fused\n"));
}

TEST(RunSummaryTest, ThermalOdometrySaysWhenTheWallsWereFlat) {
  thermal::ThermalPlugin::Statistics statistics;
  EXPECT_EQ(ThermalOdometrySummary(statistics), "");
  statistics.num_odometry_requests = 100;
  statistics.num_odometry_fixed = 60;
  statistics.num_odometry_flat = 30;
  statistics.num_odometry_without_frame = 10;
  statistics.odometry_seconds = 4.24;
  const std::string textured =
      "  thermal odometry: asked along 100 scans' unfixed direction: 60 "
      "fixed, 30 on thermally flat walls (too little texture along the "
      "direction), 10 without a new frame; 4.2 s in thermal odometry\n";
  EXPECT_EQ(ThermalOdometrySummary(statistics), textured);
  statistics.num_odometry_fixed = 40;
  statistics.num_odometry_flat = 50;
  EXPECT_THAT(ThermalOdometrySummary(statistics),
              ::testing::HasSubstr("the walls were thermally flat"));
  statistics.num_odometry_fixed = 46;
  statistics.num_odometry_flat = 44;
  EXPECT_THAT(ThermalOdometrySummary(statistics),
              ::testing::Not(::testing::HasSubstr("the walls were")));
}

TEST(RunSummaryTest, WideSearchesWhenTheScanToScansMatcherIsOn) {
  mapping::LocalTrajectoryBuilder2D::Statistics statistics;
  statistics.num_scans = 910;
  statistics.num_nodes = 909;
  statistics.num_scan_to_scans_searches = 481;
  statistics.num_scan_to_scans_fallback_searches = 20;
  statistics.num_scan_to_scans_corrections = 451;
  statistics.num_scan_to_scans_rematches_rejected = 91;
  EXPECT_EQ(LocalSlamSummary(statistics),
            "local SLAM: 910 scans, 909 nodes\n"
            "  scans without an IMU reading (taken as level): 0 (0.0%)\n"
            "  scans skipped, too few points: 0 (0.0%)\n"
            "  nodes left out of a submap, grid beyond "
            "submaps.max_grid_side_length: 0 (0.0%)\n"
            "  scans matched poorly against the last scans, searched wide "
            "(scan_to_scans_matcher.trigger_score): 481 (52.9%), again "
            "against more scans "
            "(scan_to_scans_matcher.num_fallback_reference_scans): 20 (2.2%), "
            "moved by a search: 451 (49.6%), kept there, not matched on the "
            "submap (scan_to_scans_matcher.max_rematch_score_loss): 91 "
            "(10.0%)\n"
            "  static return filter: off\n");
}

TEST(RunSummaryTest, NoScans) {
  EXPECT_EQ(LocalSlamSummary({}),
            "local SLAM: 0 scans, 0 nodes\n"
            "  scans without an IMU reading (taken as level): 0 (0.0%)\n"
            "  scans skipped, too few points: 0 (0.0%)\n"
            "  nodes left out of a submap, grid beyond "
            "submaps.max_grid_side_length: 0 (0.0%)\n"
            "  static return filter: off\n");
}

TEST(RunSummaryTest, GlobalSlamTimings) {
  mapping::PoseGraph2D::Statistics statistics;
  statistics.num_optimizations = 19;
  statistics.total_optimization_seconds = 6.24;
  statistics.max_optimization_seconds = 1.86;
  statistics.total_wait_seconds = 3.04;
  statistics.total_queue_wait_seconds = 0.44;
  statistics.max_queue_length = 37;
  EXPECT_EQ(GlobalSlamSummary(statistics),
            "global SLAM: 19 optimisations, 6.2 s solving (longest 1.9 s), "
            "3.0 s waiting for constraint searches\n"
            "  local SLAM waited 0.4 s for global SLAM (queue up to 37 "
            "nodes)\n");
}

// A robot with the thermal plugin on and a camera on /thermal/image_raw.
proto::ThermalSlamOptions ThermalRobot() {
  proto::ThermalSlamOptions options;
  options.mutable_thermal()->set_enabled(true);
  options.mutable_thermal()->mutable_projection()->set_max_image_time_offset_s(
      0.1);
  auto* camera = options.mutable_sensors()->mutable_thermal_camera();
  camera->set_image_topic("/thermal/image_raw");
  camera->set_camera_info_topic("/thermal/camera_info");
  return options;
}

constexpr char kRgb8[] =
    "unsupported encoding 'rgb8' (expected 16UC1, mono16, 32FC1, mono8 or "
    "8UC1)";

TEST(MissingThermalCameraWarningTest, NoneWhenAnImageWasUsedOrThePluginIsOff) {
  thermal::ThermalPlugin::Statistics used;
  used.num_images = 40;
  used.num_images_decoded = 1;
  used.num_nodes = 30;
  EXPECT_EQ(MissingThermalCameraWarning(ThermalRobot(), {}, used), "");
  // thermal.enabled = false: nothing is expected of a camera.
  proto::ThermalSlamOptions off = ThermalRobot();
  off.mutable_thermal()->set_enabled(false);
  EXPECT_EQ(MissingThermalCameraWarning(off, {}, {}), "");
  // Images delivered but no node to colour: the laser's story, not the
  // camera's.
  thermal::ThermalPlugin::Statistics no_nodes;
  no_nodes.num_images = 3;
  EXPECT_EQ(MissingThermalCameraWarning(ThermalRobot(), {}, no_nodes), "");
}

TEST(MissingThermalCameraWarningTest, EveryImageOfAnUnsupportedEncoding) {
  sensor::SourceReport report;
  report.CountRejected("/thermal/image_raw", kRgb8);
  report.CountRejected("/thermal/image_raw", kRgb8);
  EXPECT_EQ(
      MissingThermalCameraWarning(ThermalRobot(), report, {}),
      "warning: thermal camera: 2 images arrived on /thermal/image_raw, none "
      "usable (2 unsupported encoding 'rgb8' (expected 16UC1, mono16, 32FC1, "
      "mono8 or 8UC1)), so there is no thermal map. Record the camera's "
      "radiometric image (16UC1/mono16 centikelvin, 32FC1 degrees Celsius, or "
      "mono8/8UC1 counts scaled by sensors.thermal_camera.encoding), not a "
      "colour rendering; or set thermal.enabled = false for a robot without a "
      "thermal camera. --allow_missing_thermal lets such a run exit 0.\n");
}

TEST(MissingThermalCameraWarningTest, NoMessageOnTheTopic) {
  // Also with no node at all: the camera sent nothing.
  EXPECT_EQ(
      MissingThermalCameraWarning(ThermalRobot(), {}, {}),
      "warning: thermal camera: no message arrived on "
      "/thermal/image_raw, so there is no thermal map. Set "
      "sensors.thermal_camera.image_topic to the topic of the camera's "
      "images; or set thermal.enabled = false for a robot without a "
      "thermal camera. --allow_missing_thermal lets such a run exit 0.\n");
}

TEST(MissingThermalCameraWarningTest, OtherRejectionsSayWhatWasWrong) {
  sensor::SourceReport report;
  report.CountRejected("/thermal/image_raw", "header stamp zero");
  const std::string warning =
      MissingThermalCameraWarning(ThermalRobot(), report, {});
  EXPECT_THAT(warning, ::testing::HasSubstr(
                           "1 images arrived on /thermal/image_raw, none "
                           "usable (1 header stamp zero)"));
  EXPECT_THAT(warning, ::testing::HasSubstr("Check that /thermal/image_raw "
                                            "carries the thermal camera's "
                                            "sensor_msgs/Image"));
}

TEST(MissingThermalCameraWarningTest, DeliveredButNotUsed) {
  sensor::SourceReport report;
  for (int i = 0; i < 5; ++i) report.CountMessage("/thermal/image_raw");
  thermal::ThermalPlugin::Statistics statistics;
  statistics.num_images = 5;
  statistics.num_nodes = 8;
  // No frame within the time offset of any node.
  statistics.num_nodes_without_image = 8;
  EXPECT_THAT(MissingThermalCameraWarning(ThermalRobot(), report, statistics),
              ::testing::HasSubstr(
                  "5 images arrived on /thermal/image_raw, none within "
                  "thermal.projection.max_image_time_offset_s (0.1 s) of a "
                  "node, so there is no thermal map. Check the camera's clock "
                  "against the laser's"));
  // No calibration: the camera info was rejected.
  statistics.num_nodes_without_image = 0;
  statistics.num_nodes_without_calibration = 8;
  report.CountRejected("/thermal/camera_info",
                       "unsupported distortion model 'fisheye'");
  EXPECT_THAT(MissingThermalCameraWarning(ThermalRobot(), report, statistics),
              ::testing::HasSubstr(
                  "none used: no usable camera calibration arrived on "
                  "/thermal/camera_info (1 unsupported distortion model "
                  "'fisheye'), so there is no thermal map. Set "
                  "sensors.thermal_camera.camera_info_topic"));
  // Frames that do not decode.
  statistics.num_decode_errors = 5;
  statistics.first_error =
      absl::InvalidArgumentError("image on /thermal/image_raw is 4x3 but ...");
  EXPECT_THAT(MissingThermalCameraWarning(ThermalRobot(), report, statistics),
              ::testing::HasSubstr(
                  "none decoded (first error: image on /thermal/image_raw is "
                  "4x3 but ...), so there is no thermal map. Check "
                  "sensors.thermal_camera.encoding"));
}

TEST(DamagedInputSummaryTest, NothingWithoutDamage) {
  EXPECT_EQ(DamagedInputSummary({}), "");
}

TEST(DamagedInputSummaryTest, OneLinePerPart) {
  sensor::SourceReport report;
  report.damaged_parts.push_back(
      {"/data/a.bag", 4117, 788533, 278, "damaged bz2 chunk at byte 4117"});
  report.damaged_parts.push_back(
      {"/data/a.bag", 1029025, 0, 0, "no index section: truncated"});
  report.damaged_parts.push_back({"/data/b.bag", -1, 812, 1,
                                  "message #7 (topic /scan, bag time 3.2): "
                                  "damaged message: does not decode"});
  report.damaged_parts.push_back(
      {"/data/c.bag", 900000, 131557, -1, "truncated: ..."});
  EXPECT_EQ(DamagedInputSummary(report),
            "damaged input: 4 parts skipped, 920902 bytes, 279 messages lost "
            "(and an unknown number where no intact index counts them):\n"
            "  /data/a.bag: byte 4117, 788533 bytes, 278 messages lost: "
            "damaged bz2 chunk at byte 4117\n"
            "  /data/a.bag: byte 1029025, 0 bytes, 0 messages lost: no index "
            "section: truncated\n"
            "  /data/b.bag: 812 bytes, 1 messages lost: message #7 (topic "
            "/scan, bag time 3.2): damaged message: does not decode\n"
            "  /data/c.bag: byte 900000, 131557 bytes, unknown messages lost: "
            "truncated: ...\n");
}

TEST(DamagedInputSummaryTest, LongListsAreCut) {
  sensor::SourceReport report;
  for (int i = 0; i < kMaxDamagedPartLines + 5; ++i) {
    report.damaged_parts.push_back({"/a.bag", 1000 * i, 10, 2, "damaged"});
  }
  const std::string summary = DamagedInputSummary(report);
  EXPECT_THAT(summary, ::testing::StartsWith(
                           "damaged input: 25 parts skipped, 250 bytes, 50 "
                           "messages lost:\n"));
  EXPECT_THAT(summary, ::testing::EndsWith("  ... and 5 more\n"));
  EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'),
            kMaxDamagedPartLines + 2);
}

}  // namespace
}  // namespace app
}  // namespace thermal_slam
