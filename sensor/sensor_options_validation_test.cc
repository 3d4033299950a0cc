#include "sensor/sensor_options_validation.h"

#include <cmath>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace sensor {
namespace {

using ::testing::HasSubstr;

proto::SensorSetupOptions ValidSetup() {
  proto::SensorSetupOptions options;
  options.mutable_laser()->set_topic("/scan");
  options.mutable_laser()->set_min_range(0.1);
  options.mutable_laser()->set_max_range(30.);
  options.mutable_imu()->mutable_laser_from_imu()->mutable_rotation()->set_w(
      1.);
  options.mutable_thermal_camera()
      ->mutable_laser_from_camera()
      ->mutable_rotation()
      ->set_w(1.);
  options.set_laser_height_above_floor(0.4);
  options.set_floor_to_ceiling_height(3.);
  return options;
}

std::string Message(const proto::SensorSetupOptions& options) {
  return std::string(ValidateSensorSetupOptions(options).message());
}

TEST(SensorOptionsValidationTest, AcceptsAValidSetup) {
  EXPECT_TRUE(ValidateSensorSetupOptions(ValidSetup()).ok());
  proto::SensorSetupOptions options = ValidSetup();
  options.set_laser_height_above_floor(0.);  // unknown heights
  options.set_floor_to_ceiling_height(0.);
  EXPECT_TRUE(ValidateSensorSetupOptions(options).ok());
}

TEST(SensorOptionsValidationTest, LaserRangesAndHeights) {
  proto::SensorSetupOptions options = ValidSetup();
  options.mutable_laser()->set_min_range(-1.);
  EXPECT_THAT(Message(options),
              HasSubstr("sensors.laser.min_range: expected a finite number >= "
                        "0, got -1"));
  options = ValidSetup();
  options.mutable_laser()->set_max_range(0.1);
  EXPECT_THAT(Message(options), HasSubstr("sensors.laser.max_range: expected"));
  options = ValidSetup();
  options.mutable_laser()->add_no_return_codes(32.767);
  options.mutable_laser()->add_no_return_codes(std::nan(""));
  EXPECT_THAT(Message(options),
              HasSubstr("sensors.laser.no_return_codes[2]: expected a finite "
                        "range in metres > 0, got nan"));
  options = ValidSetup();
  options.mutable_laser()->set_no_return_code_tolerance(-0.001);
  EXPECT_THAT(
      Message(options),
      HasSubstr("sensors.laser.no_return_code_tolerance: expected a finite "
                "number >= 0, got -0.001"));
  options = ValidSetup();
  options.set_laser_height_above_floor(std::nan(""));
  EXPECT_THAT(Message(options),
              HasSubstr("sensors.laser_height_above_floor: expected"));
  options = ValidSetup();
  options.set_floor_to_ceiling_height(0.3);  // below the laser
  EXPECT_THAT(Message(options),
              HasSubstr("sensors.floor_to_ceiling_height: expected"));
}

TEST(SensorOptionsValidationTest, Extrinsics) {
  proto::SensorSetupOptions options = ValidSetup();
  options.mutable_thermal_camera()
      ->mutable_laser_from_camera()
      ->mutable_rotation()
      ->set_x(0.5);  // norm 1.118
  EXPECT_THAT(
      Message(options),
      HasSubstr("sensors.thermal_camera.laser_from_camera.rotation: expected "
                "a unit quaternion"));
  options = ValidSetup();
  options.mutable_imu()->mutable_laser_from_imu()->mutable_translation()->set_z(
      std::nan(""));
  EXPECT_THAT(Message(options),
              HasSubstr("sensors.imu.laser_from_imu.translation: expected"));
}

TEST(SensorOptionsValidationTest, CameraTimeOffset) {
  proto::SensorSetupOptions options = ValidSetup();
  options.mutable_thermal_camera()->set_time_offset(-0.04);
  EXPECT_TRUE(ValidateSensorSetupOptions(options).ok());
  options.mutable_thermal_camera()->set_time_offset(-40.);  // milliseconds
  EXPECT_THAT(Message(options),
              HasSubstr("sensors.thermal_camera.time_offset: expected seconds "
                        "within [-1, 1] (added to the image stamps), got -40"));
  options.mutable_thermal_camera()->set_time_offset(std::nan(""));
  EXPECT_THAT(Message(options),
              HasSubstr("sensors.thermal_camera.time_offset: expected"));
}

TEST(SensorOptionsValidationTest, ThermalCameraOnlyWhenThereIsOne) {
  proto::SensorSetupOptions options = ValidSetup();
  options.mutable_thermal_camera()->mutable_encoding()->set_kind(
      proto::ThermalEncodingOptions::LINEAR);  // linear_scale 0
  options.mutable_thermal_camera()->mutable_encoding()->set_emissivity(1.);
  EXPECT_TRUE(ValidateSensorSetupOptions(options).ok());  // no image topic
  options.mutable_thermal_camera()->set_image_topic("/thermal");
  EXPECT_THAT(Message(options),
              HasSubstr("sensors.thermal_camera.encoding: thermal encoding "
                        "LINEAR needs a finite non-zero linear_scale"));
  options.mutable_thermal_camera()->mutable_encoding()->set_linear_scale(0.01);
  EXPECT_TRUE(ValidateSensorSetupOptions(options).ok());
  proto::CameraIntrinsicsOptions* intrinsics =
      options.mutable_thermal_camera()->mutable_intrinsics();
  intrinsics->set_width(160);
  intrinsics->set_height(120);
  intrinsics->set_fx(-100.);
  intrinsics->set_fy(100.);
  EXPECT_THAT(Message(options), HasSubstr("sensors.thermal_camera.intrinsics"));
}

}  // namespace
}  // namespace sensor
}  // namespace thermal_slam
