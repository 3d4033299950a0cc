#include "thermal_slam/calibration/camera_calibrator.h"

#include <cmath>

#include "common/math.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "thermal_slam/calibration/calibration_output.h"
#include "thermal_slam/calibration/synthetic_scene_for_testing.h"

namespace thermal_slam {
namespace calibration {
namespace {

using ::testing::HasSubstr;

// Windows that cover the errors below, and a budget that keeps each test to
// seconds.
CameraCalibratorOptions SmallOptions() {
  CameraCalibratorOptions options;
  options.max_rotation_error = common::DegToRad(3.);
  options.max_translation_error = 0.1;
  options.max_time_offset_error = 0.1;
  options.max_points = 2000;
  options.max_views_per_point = 10;
  options.max_edges_per_view = 12;
  options.num_threads = 2;
  return options;
}

CameraCorrection SomeMountingError() {
  CameraCorrection error;
  error.rotation = {common::DegToRad(1.5), common::DegToRad(-1.),
                    common::DegToRad(2.)};
  error.translation = {0.04, -0.03, 0.05};
  error.time_offset = {-0.03};
  return error;
}

TEST(CameraCalibratorTest, RecoversAKnownExtrinsicAndTimeOffset) {
  testing::SyntheticSceneOptions scene;
  scene.true_correction = SomeMountingError();
  const CalibrationData data = testing::MakeSyntheticData(scene);
  const absl::StatusOr<CameraCalibrationResult> result =
      CalibrateCamera(data, SmallOptions());
  ASSERT_TRUE(result.ok()) << result.status();
  for (int i = 0; i < kNumParameters; ++i) {
    EXPECT_TRUE(result->uncertainty.constrained[i]) << ParameterName(i);
    EXPECT_GT(result->uncertainty.stddev[i], 0.) << ParameterName(i);
  }
  const CameraCorrection& found = result->correction;
  const CameraCorrection& truth = scene.true_correction;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(found.rotation[i], truth.rotation[i], common::DegToRad(0.3))
        << i;
    EXPECT_NEAR(found.translation[i], truth.translation[i], 0.02) << i;
  }
  EXPECT_NEAR(found.time_offset[0], truth.time_offset[0], 0.005);
  EXPECT_NEAR(result->time_offset, -0.03, 0.005);
  EXPECT_LT(result->consistency_sigma_calibrated,
            0.7 * result->consistency_sigma_stated);
}

TEST(CameraCalibratorTest, AStandingRobotDoesNotConstrainTheTimeOffset) {
  testing::SyntheticSceneOptions scene;
  scene.standing_still = true;
  scene.true_correction = SomeMountingError();
  const CalibrationData data = testing::MakeSyntheticData(scene);
  const absl::StatusOr<CameraCalibrationResult> result =
      CalibrateCamera(data, SmallOptions());
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_FALSE(result->uncertainty.constrained[kTimeOffset]);
  EXPECT_TRUE(std::isinf(result->uncertainty.stddev[kTimeOffset]));
  // Kept as stated, not moved by a search that sees no difference.
  EXPECT_EQ(result->correction.time_offset[0], 0.);
  EXPECT_EQ(result->time_offset, data.stated_time_offset);
  const std::string summary = CalibrationSummary(*result);
  EXPECT_THAT(summary, HasSubstr("time_offset not constrained by the data"));
  EXPECT_THAT(summary, HasSubstr("kept as stated (the data do not constrain "
                                 "them): "));
  EXPECT_THAT(
      CalibrationLua(*result, {"robot.lua", {"in.bag"}}),
      HasSubstr("-- Kept as stated (the data do not constrain them): "));
}

TEST(CameraCalibratorTest, AFlatTemperatureSiteConstrainsNothing) {
  testing::SyntheticSceneOptions scene;
  scene.flat_temperature = true;
  scene.true_correction = SomeMountingError();
  const CalibrationData data = testing::MakeSyntheticData(scene);
  const absl::StatusOr<CameraCalibrationResult> result =
      CalibrateCamera(data, SmallOptions());
  ASSERT_TRUE(result.ok()) << result.status();
  for (int i = 0; i < kNumParameters; ++i) {
    EXPECT_FALSE(result->uncertainty.constrained[i]) << ParameterName(i);
    EXPECT_EQ(ParameterValue(i, result->correction), 0.) << ParameterName(i);
  }
  EXPECT_TRUE(result->laser_from_camera.translation().isApprox(
      data.stated_laser_from_camera.translation()));
  EXPECT_TRUE(result->laser_from_camera.rotation().isApprox(
      data.stated_laser_from_camera.rotation()));
}

TEST(CameraCalibratorTest, ErrorsOnMissingData) {
  CalibrationData data;
  EXPECT_THAT(std::string(CalibrateCamera(data, {}).status().message()),
              HasSubstr("no camera intrinsics"));
  testing::SyntheticSceneOptions scene;
  data = testing::MakeSyntheticData(scene);
  data.images.clear();
  EXPECT_THAT(std::string(CalibrateCamera(data, {}).status().message()),
              HasSubstr("no thermal images"));
}

}  // namespace
}  // namespace calibration
}  // namespace thermal_slam
