// `thermal_slam calibrate_camera` end to end on a minute of simulated
// site_floor whose robot file states the camera's mounting 2 degrees and
// 5 cm off about and along each axis and whose images are stamped 40 ms
// late (scenarios/site_floor_miscalibrated.lua): the estimate, the Lua file
// it writes, a robot file that includes it, and the command's errors.

#include <fstream>
#include <regex>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testing/run_program.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;
using testing::RunThermalSlam;

// The correction the summary prints for 'parameter' ("roll", "x", ...).
double Printed(const std::string& output, const std::string& parameter) {
  const std::regex line("\n  " + parameter + " +([-+][0-9.]+) ");
  std::smatch match;
  EXPECT_TRUE(std::regex_search(output, match, line)) << parameter;
  return match.size() > 1 ? std::stod(match[1]) : 0.;
}

TEST(CalibrateCameraTest, RecoversTheMountingAndTimeOffsetOfAShortRun) {
  const std::string data = testing::MakeTemporaryDirectory("calibrate_sim");
  auto result = RunThermalSlam(
      "simulate --scenario=site_floor_miscalibrated --seed=3 --duration_s=60 "
      "--start_waypoint=1 --output_dir=" +
      data);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::string config =
      testing::MakeTemporaryDirectory("calibrate_config");
  // Windows that cover the errors, few images: about 50 s.
  result = RunThermalSlam(
      "calibrate_camera --configuration_basename=sim_robot.lua --input=" +
      data + "/site_floor_miscalibrated.bag --output=" + config +
      "/camera_calibration.lua --calibration_images=250 "
      "--max_rotation_error_degrees=3 --max_translation_error=0.1 "
      "--max_time_offset_error=0.1 --progress=false");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  // Each better than the stated value by half its error at least, the time
  // offset by a quarter (a minute's drive has few speed changes), x by a
  // fifth: a minute does not pin x either (it moved from 4.5 to 8.0 cm when
  // only the order of equal stamps at the start changed, the trajectories
  // within 0.1 mm RMSE of each other). A minute on the undulating floor does
  // not tell the camera's height from the floor's under the robot well
  // enough: z is not checked.
  EXPECT_NEAR(Printed(result.output, "roll"), 2., 1.) << result.output;
  EXPECT_NEAR(Printed(result.output, "pitch"), -2., 1.) << result.output;
  EXPECT_NEAR(Printed(result.output, "yaw"), 2., 1.) << result.output;
  EXPECT_NEAR(Printed(result.output, "x"), 5., 4.) << result.output;
  EXPECT_NEAR(Printed(result.output, "y"), -5., 2.5) << result.output;
  EXPECT_NEAR(Printed(result.output, "time_offset"), -40., 30.)
      << result.output;

  // A robot file that includes the output.
  std::ofstream(config + "/calibrated_robot.lua")
      << "include \"sim_robot.lua\"\ninclude \"camera_calibration.lua\"\n"
         "return options\n";
  const std::string lua =
      testing::ReadFileOrEmpty(config + "/camera_calibration.lua");
  std::smatch offset;
  ASSERT_TRUE(
      std::regex_search(lua, offset, std::regex("time_offset = (-?[0-9.]+)\n")))
      << lua;
  result = RunThermalSlam("config --configuration_directory=" + config +
                          " --configuration_basename=calibrated_robot.lua");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output,
              HasSubstr("time_offset: " +
                        std::to_string(std::stod(offset[1])).substr(0, 6)));
  std::smatch translation;
  ASSERT_TRUE(std::regex_search(
      lua, translation, std::regex("translation = \\{ x = ([-0-9.]+),")));
  EXPECT_THAT(result.output,
              HasSubstr("x: " + std::string(translation[1]).substr(0, 5)));
}

TEST(CalibrateCameraTest, BadInputsNameTheFileOrTheKey) {
  const std::string config = testing::MakeTemporaryDirectory("calibrate_bad");
  auto result = RunThermalSlam(
      "calibrate_camera --configuration_basename=sim_robot.lua "
      "--input=/no/such/site.bag --output=" +
      config + "/out.lua");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output,
              HasSubstr("input /no/such/site.bag: no such file"));
  std::ofstream(config + "/no_camera.lua")
      << "include \"sim_robot.lua\"\n"
         "options.sensors.thermal_camera.image_topic = \"\"\n"
         "options.thermal.enabled = false\nreturn options\n";
  result =
      RunThermalSlam("calibrate_camera --configuration_directory=" + config +
                     " --configuration_basename=no_camera.lua "
                     "--input=/no/such/site.bag --output=" +
                     config + "/out.lua");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output,
              HasSubstr("sensors.thermal_camera.image_topic is empty"));
  result =
      RunThermalSlam("calibrate_camera --configuration_basename=sim_robot.lua");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr("give --input=BAG and --output="));
}

}  // namespace
}  // namespace thermal_slam
