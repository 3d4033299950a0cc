// sensors.thermal_camera.time_offset: the plugin places the camera at an
// image's stamp plus the offset.

#include <memory>
#include <string>
#include <vector>

#include "common/lua_configuration.h"
#include "gtest/gtest.h"
#include "thermal_slam/thermal/thermal_plugin.h"

namespace thermal_slam {
namespace thermal {
namespace {

constexpr char kImageTopic[] = "/thermal/image_raw";
constexpr char kInfoTopic[] = "/thermal/camera_info";

proto::ThermalSlamOptions Options(const double time_offset) {
  proto::ThermalSlamOptions options;
  const absl::Status status = common::LoadLuaConfiguration(
      common::MakeConfigurationFileResolver(""), "sim_robot.lua", &options);
  EXPECT_TRUE(status.ok()) << status;
  options.mutable_thermal()->set_num_cloud_threads(0);
  options.mutable_sensors()->mutable_thermal_camera()->set_time_offset(
      time_offset);
  return options;
}

sensor::CameraCalibration Calibration() {
  sensor::CameraCalibration calibration;
  calibration.width = 160;
  calibration.height = 120;
  calibration.K << 147., 0., 79.5, 0., 147., 59.5, 0., 0., 1.;
  return calibration;
}

// A frame whose temperature grows across the image.
sensor::ThermalImage Image(const common::Time stamp) {
  sensor::ThermalImage image;
  image.time = stamp;
  image.encoding = "32FC1";
  image.pixels = cv::Mat(120, 160, CV_32FC1);
  for (int v = 0; v < 120; ++v) {
    for (int u = 0; u < 160; ++u) {
      image.pixels.at<float>(v, u) = 20.f + 0.1f * u + 0.05f * v;
    }
  }
  return image;
}

// The clouds of a robot driving at 0.5 m/s towards a wall 3 m ahead, nodes
// every 0.1 s, one frame stamped 'stamp'.
std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>> Clouds(
    const double time_offset, const common::Time stamp,
    const common::Time start) {
  absl::StatusOr<std::unique_ptr<ThermalPlugin>> plugin =
      ThermalPlugin::Create(Options(time_offset));
  EXPECT_TRUE(plugin.ok()) << plugin.status();
  sensor::CameraCalibration calibration = Calibration();
  calibration.time = start;
  (*plugin)->OnSensorData(0, {kInfoTopic, calibration});
  for (int i = 0; i < 10; ++i) {
    const common::Time time = start + common::FromSeconds(0.1 * i);
    if (time >= stamp - common::FromSeconds(0.05) &&
        time < stamp + common::FromSeconds(0.05)) {
      (*plugin)->OnSensorData(0, {kImageTopic, Image(stamp)});
    }
    mapping::TrajectoryNode::Data node;
    node.time = time;
    node.local_pose =
        common::Rigid3d::Translation(Eigen::Vector3d(0.05 * i, 0., 0.));
    for (double y = -2.; y <= 2.; y += 0.02) {
      node.gravity_aligned_returns.push_back(
          Eigen::Vector3f(3.f - 0.05f * i, static_cast<float>(y), 0.f));
    }
    (*plugin)->OnNode(mapping::NodeId{0, i}, node);
  }
  (*plugin)->Flush();
  return (*plugin)->clouds();
}

TEST(ThermalPluginTimeOffsetTest, TheCameraIsPlacedAtTheExposure) {
  const common::Time start = common::TimeFromSeconds(1000.);
  const common::Time exposure = start + common::FromSeconds(0.42);
  // Stamped at the exposure, and stamped 40 ms late with time_offset -0.04.
  const auto on_time = Clouds(0., exposure, start);
  const auto late = Clouds(-0.04, exposure + common::FromSeconds(0.04), start);
  ASSERT_FALSE(on_time.empty());
  ASSERT_EQ(on_time.size(), late.size());
  for (const auto& [id, cloud] : on_time) {
    const ThermalCloud& other = *late.at(id);
    EXPECT_EQ(cloud->image_time, exposure);
    EXPECT_EQ(other.image_time, exposure);
    ASSERT_EQ(cloud->points.size(), other.points.size());
    for (size_t k = 0; k < cloud->points.size(); ++k) {
      EXPECT_EQ(cloud->points[k].temperature, other.points[k].temperature);
    }
  }
  // Without the offset, the late stamp places the camera 2 cm off.
  const auto uncorrected =
      Clouds(0., exposure + common::FromSeconds(0.04), start);
  const ThermalCloud& a = *on_time.begin()->second;
  const ThermalCloud& b = *uncorrected.at(on_time.begin()->first);
  ASSERT_FALSE(a.points.empty());
  EXPECT_NE(a.camera_position.x(), b.camera_position.x());
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
