#include "thermal_slam/calibration/calibration_output.h"

#include <fstream>
#include <limits>
#include <string>

#include "common/lua_configuration.h"
#include "common/transform_proto.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proto/thermal_slam_options.pb.h"

namespace thermal_slam {
namespace calibration {
namespace {

using ::testing::HasSubstr;

CameraCalibrationResult SomeResult() {
  CameraCalibrationResult result;
  result.correction.rotation = {0.01, -0.02, 0.03};
  result.correction.translation = {0.04, -0.05, 0.06};
  result.correction.time_offset = {-0.04};
  result.laser_from_camera =
      common::Rigid3d(Eigen::Vector3d(0.09, -0.05, 0.16),
                      Eigen::Quaterniond(0.5, -0.49, 0.51, -0.5).normalized());
  result.time_offset = -0.04;
  result.uncertainty.stddev.fill(1e-4);
  result.uncertainty.constrained.fill(true);
  result.pixel_units.fill(0.01);
  result.max_stddev_pixels = 1.;
  return result;
}

TEST(CalibrationOutputTest, ARobotFileIncludingTheOutputLoadsIt) {
  const CameraCalibrationResult result = SomeResult();
  const std::string folder = ::testing::TempDir();
  {
    std::ofstream(folder + "/camera_calibration.lua")
        << CalibrationLua(result, {"sim_robot.lua", {"site.bag"}});
    std::ofstream(folder + "/calibrated_robot.lua")
        << "include \"sim_robot.lua\"\ninclude \"camera_calibration.lua\"\n"
           "return options\n";
  }
  proto::ThermalSlamOptions options;
  const absl::Status status = common::LoadLuaConfiguration(
      common::MakeConfigurationFileResolver(folder), "calibrated_robot.lua",
      &options);
  ASSERT_TRUE(status.ok()) << status;
  const proto::ThermalCameraOptions& camera =
      options.sensors().thermal_camera();
  EXPECT_NEAR(camera.time_offset(), -0.04, 1e-9);
  const common::Rigid3d loaded = common::ToRigid3(camera.laser_from_camera());
  EXPECT_TRUE(loaded.translation().isApprox(
      result.laser_from_camera.translation(), 1e-6));
  EXPECT_NEAR(
      loaded.rotation().angularDistance(result.laser_from_camera.rotation()),
      0., 1e-8);
}

TEST(CalibrationOutputTest, IncludedBeforeTheOptionsTableItSaysWhy) {
  const std::string folder = ::testing::TempDir();
  {
    std::ofstream(folder + "/early_calibration.lua")
        << CalibrationLua(SomeResult(), {"sim_robot.lua", {"site.bag"}});
    std::ofstream(folder + "/early_robot.lua")
        << "include \"early_calibration.lua\"\ninclude \"sim_robot.lua\"\n"
           "return options\n";
  }
  proto::ThermalSlamOptions options;
  const absl::Status status = common::LoadLuaConfiguration(
      common::MakeConfigurationFileResolver(folder), "early_robot.lua",
      &options);
  EXPECT_THAT(std::string(status.message()),
              HasSubstr("include this file after the robot file's options "
                        "table"));
}

TEST(CalibrationOutputTest, SummaryGivesEachParameterOrWhyItWasKept) {
  CameraCalibrationResult result = SomeResult();
  result.uncertainty.constrained[kTranslationY] = false;
  result.uncertainty.stddev[kTranslationY] =
      std::numeric_limits<double>::infinity();
  const std::string summary = CalibrationSummary(result);
  EXPECT_THAT(summary, HasSubstr("time_offset -40.0 ms +- 0.1 ms"));
  EXPECT_THAT(summary, HasSubstr("y           not constrained by the data "
                                 "(std infinite cm, more than 1 cm"));
  EXPECT_THAT(summary, HasSubstr("kept as stated (the data do not constrain "
                                 "them): y"));
}

}  // namespace
}  // namespace calibration
}  // namespace thermal_slam
