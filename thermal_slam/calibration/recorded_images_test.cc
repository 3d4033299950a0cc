#include "thermal_slam/calibration/recorded_images.h"

#include <fstream>
#include <string>

#include "common/lua_configuration.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace calibration {
namespace {

using ::testing::HasSubstr;

proto::ThermalSlamOptions SimRobot() {
  proto::ThermalSlamOptions options;
  const absl::Status status = common::LoadLuaConfiguration(
      common::MakeConfigurationFileResolver(""), "sim_robot.lua", &options);
  EXPECT_TRUE(status.ok()) << status;
  return options;
}

std::string Message(const absl::StatusOr<RecordedImages>& images) {
  return std::string(images.status().message());
}

TEST(ReadThermalImagesTest, AMissingRecordingIsNamed) {
  const absl::StatusOr<RecordedImages> images =
      ReadThermalImages(SimRobot(), {"/no/such/folder/site.bag"}, 10);
  EXPECT_EQ(images.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(Message(images),
              HasSubstr("input /no/such/folder/site.bag: no such file"));
}

TEST(ReadThermalImagesTest, ARobotWithoutCameraTopicNamesTheKey) {
  proto::ThermalSlamOptions options = SimRobot();
  options.mutable_sensors()->mutable_thermal_camera()->set_image_topic("");
  EXPECT_THAT(Message(ReadThermalImages(options, {"site.bag"}, 10)),
              HasSubstr("sensors.thermal_camera.image_topic is empty"));
}

TEST(ReadThermalImagesTest, ARecordingWithoutImagesIsNamed) {
  // A CARMEN log: laser scans only.
  const std::string path = ::testing::TempDir() + "/laser_only.clf";
  {
    std::ofstream log(path);
    for (int line = 0; line < 3; ++line) {
      log << "FLASER 181";
      for (int beam = 0; beam < 181; ++beam) log << " 2.0";
      log << " 0 0 0 0 0 0 " << 100 + line << " host " << 100 + line << "\n";
    }
  }
  proto::ThermalSlamOptions options = SimRobot();
  options.mutable_source()->set_type("carmen");
  options.mutable_sensors()->mutable_laser()->set_topic("FLASER");
  const absl::StatusOr<RecordedImages> images =
      ReadThermalImages(options, {path}, 10);
  EXPECT_EQ(images.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(Message(images),
              HasSubstr(path + ": no image on the thermal camera's topic "
                               "/thermal/image_raw "
                               "(sensors.thermal_camera.image_topic)"));
}

}  // namespace
}  // namespace calibration
}  // namespace thermal_slam
