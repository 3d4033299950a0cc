#include "thermal_slam/live/live_slam.h"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "common/lua_configuration.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;

proto::ThermalSlamOptions SimRobot() {
  const common::ConfigurationFileResolver resolver(
      {std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files"});
  proto::ThermalSlamOptions options;
  const absl::Status status =
      common::LoadLuaConfiguration(resolver, "sim_robot.lua", &options);
  EXPECT_TRUE(status.ok()) << status;
  return options;
}

// A scan of a circular room of radius 'radius' around the laser.
sensor::SensorMessage Scan(const double seconds, const float radius = 5.f) {
  sensor::LaserScan scan;
  scan.time = common::TimeFromSeconds(seconds);
  for (int i = 0; i < 360; ++i) {
    scan.beams.push_back(sensor::LaserBeam{static_cast<float>(i * M_PI / 180.),
                                           radius, 0.f, 0.f});
  }
  return sensor::SensorMessage{"/scan", scan};
}

sensor::SensorMessage Imu(const double seconds) {
  sensor::ImuData imu;
  imu.time = common::TimeFromSeconds(seconds);
  imu.linear_acceleration = Eigen::Vector3d(0., 0., 9.81);
  return sensor::SensorMessage{"/imu", imu};
}

sensor::SensorMessage Calibration(const double seconds, const int width,
                                  const int height) {
  sensor::CameraCalibration calibration;
  calibration.time = common::TimeFromSeconds(seconds);
  calibration.width = width;
  calibration.height = height;
  return sensor::SensorMessage{"/thermal/camera_info", calibration};
}

sensor::SensorMessage Image(const double seconds, const int width,
                            const int height) {
  sensor::ThermalImage image;
  image.time = common::TimeFromSeconds(seconds);
  image.encoding = "16UC1";
  image.pixels = cv::Mat(height, width, CV_16UC1, cv::Scalar(29315));
  return sensor::SensorMessage{"/thermal/image_raw", image};
}

class LiveSlamTest : public ::testing::Test {
 protected:
  void SetUp() override {
    LiveSlamOptions live_options;
    live_options.pose_callback = [this](const LivePose& pose) {
      poses_.push_back(pose);
    };
    absl::StatusOr<std::unique_ptr<LiveSlam>> slam =
        LiveSlam::Create(SimRobot(), live_options);
    ASSERT_TRUE(slam.ok()) << slam.status();
    slam_ = std::move(*slam);
  }

  void ExpectError(const sensor::SensorMessage& message,
                   const absl::StatusCode code, const std::string& text) {
    const absl::Status status = slam_->Push(message);
    EXPECT_EQ(status.code(), code) << status;
    EXPECT_THAT(std::string(status.message()), HasSubstr(text));
  }

  std::unique_ptr<LiveSlam> slam_;
  std::vector<LivePose> poses_;
};

TEST_F(LiveSlamTest, ScanPoseComesOutOnceTheImuCaughtUp) {
  ASSERT_TRUE(slam_->Push(Imu(0.99)).ok());
  ASSERT_TRUE(slam_->Push(Scan(1.0)).ok());
  // The IMU is waited for: nothing at or after the scan yet.
  EXPECT_TRUE(poses_.empty());
  EXPECT_EQ(slam_->num_queued(), 1);
  ASSERT_TRUE(slam_->Push(Imu(1.005)).ok());
  ASSERT_EQ(poses_.size(), 1u);
  EXPECT_EQ(poses_[0].time, common::TimeFromSeconds(1.0));
  EXPECT_GE(poses_[0].latency_s, 0.);
  EXPECT_TRUE(poses_[0].node_id.has_value());
  // Map frame: the laser 0.40 m above the floor (sim_robot.lua).
  EXPECT_NEAR(poses_[0].global_pose.translation().z(), 0.40, 1e-9);
  EXPECT_NEAR(poses_[0].local_pose.translation().z(), 0., 1e-9);
}

TEST_F(LiveSlamTest, LateMessagesWithinTheToleranceAreTakenInStampOrder) {
  // The IMU's messages arrive 0.3 s late: the scans wait for them.
  ASSERT_TRUE(slam_->Push(Imu(0.9)).ok());
  ASSERT_TRUE(slam_->Push(Scan(1.0)).ok());
  ASSERT_TRUE(slam_->Push(Scan(1.05)).ok());
  ASSERT_TRUE(slam_->Push(Scan(1.1)).ok());
  EXPECT_TRUE(poses_.empty());
  for (double t = 0.95; t < 1.2; t += 0.05) {
    ASSERT_TRUE(slam_->Push(Imu(t)).ok()) << t;
  }
  ASSERT_EQ(poses_.size(), 3u);
  EXPECT_EQ(poses_[2].time, common::TimeFromSeconds(1.1));
}

TEST_F(LiveSlamTest, MessagesBeyondTheToleranceAreOutOfRange) {
  ASSERT_TRUE(slam_->Push(Imu(0.99)).ok());
  ASSERT_TRUE(slam_->Push(Scan(1.0)).ok());
  ASSERT_TRUE(slam_->Push(Imu(1.01)).ok());
  ASSERT_EQ(poses_.size(), 1u);
  // Older than the processed scan: too late.
  ExpectError(Calibration(0.5, 160, 120), absl::StatusCode::kOutOfRange,
              "older than a message already processed");
  // Older than the IMU's previous message (which is still queued).
  ASSERT_TRUE(slam_->Push(Scan(1.05)).ok());
  ASSERT_TRUE(slam_->Push(Imu(1.2)).ok());
  ExpectError(Imu(1.1), absl::StatusCode::kOutOfRange,
              "older than the previous message of that sensor");
  // SLAM goes on.
  ASSERT_TRUE(slam_->Push(Scan(1.25)).ok());
  ASSERT_TRUE(slam_->Push(Imu(1.3)).ok());
  EXPECT_EQ(poses_.size(), 3u);
}

TEST_F(LiveSlamTest, BadMessagesAreInvalidArguments) {
  ExpectError(sensor::SensorMessage{"/odom", sensor::OdometryData{}},
              absl::StatusCode::kInvalidArgument,
              "unknown sensor id (the sensor setup has '/scan', '/imu', "
              "'/thermal/image_raw', '/thermal/camera_info')");
  sensor::SensorMessage imu_on_scan = Imu(1.);
  imu_on_scan.sensor_id = "/scan";
  ExpectError(imu_on_scan, absl::StatusCode::kInvalidArgument,
              "expected sensor::LaserScan, got sensor::ImuData");
  sensor::SensorMessage scan = Scan(1.);
  std::get<sensor::LaserScan>(scan.data).beams[7].range = NAN;
  ExpectError(scan, absl::StatusCode::kInvalidArgument, "beam 7 of 360");
  std::get<sensor::LaserScan>(scan.data).beams[7].range = -1.f;
  ExpectError(scan, absl::StatusCode::kInvalidArgument, "range -1");
  sensor::SensorMessage imu = Imu(1.);
  std::get<sensor::ImuData>(imu.data).angular_velocity.x() = INFINITY;
  ExpectError(imu, absl::StatusCode::kInvalidArgument, "non-finite IMU");
  ExpectError(Image(1., 0, 0), absl::StatusCode::kInvalidArgument,
              "empty image");
  ExpectError(Calibration(1., 0, 120), absl::StatusCode::kInvalidArgument,
              "camera calibration of 0x120 pixels");
  ASSERT_TRUE(slam_->Push(Calibration(1., 160, 120)).ok());
  ExpectError(Image(1.1, 80, 60), absl::StatusCode::kInvalidArgument,
              "the image is 80x60 pixels but the camera calibration is "
              "160x120");
  EXPECT_TRUE(slam_->Push(Image(1.1, 160, 120)).ok());
}

TEST(LiveSlamCreateTest, BadOptionsAreInvalidArguments) {
  proto::ThermalSlamOptions options = SimRobot();
  options.mutable_trajectory_builder()->mutable_submaps()->set_num_range_data(
      0);
  EXPECT_EQ(LiveSlam::Create(options).status().code(),
            absl::StatusCode::kInvalidArgument);
  LiveSlamOptions live_options;
  live_options.max_lag_seconds = 0.;
  const absl::Status status =
      LiveSlam::Create(SimRobot(), live_options).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(status.message()), HasSubstr("max_lag_seconds"));
}

}  // namespace
}  // namespace thermal_slam
