// Live use (thermal_slam/live/live_slam.h) against the offline `thermal_slam
// run` on 25 s of site_floor with the thermal plugin (sim_robot.lua): the
// example program tests/embedding/live_replay.cc gives the offline
// trajectory; pushing the laser 0.3 s late (within the collator's tolerance)
// gives it too; messages beyond the tolerance, of unknown sensors or of a
// wrong size are reported and change nothing. (Required: within 1 mm; so far
// byte for byte the same.)

#include <algorithm>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/lua_configuration.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/builtin_sources.h"
#include "sensor/sensor_source.h"
#include "tests/testing/run_program.h"
#include "tests/testing/trajectory_comparison.h"
#include "thermal_slam/live/live_slam.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;

constexpr double kMaxDistance = 1e-3;  // m, live against offline

class LiveRunTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    data_ = new std::string(testing::MakeTemporaryDirectory("live_data"));
    offline_ = new std::string(testing::MakeTemporaryDirectory("live_offline"));
    auto result = testing::RunThermalSlam(
        "simulate --scenario=site_floor --seed=3 --duration_s=25 "
        "--format=mcap --output_dir=" +
        *data_);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    result = testing::RunThermalSlam(
        "run --progress=false --configuration_basename=sim_robot.lua "
        "--input=" +
        Mcap() + " --output_dir=" + *offline_);
    ASSERT_EQ(result.exit_code, 0) << result.output;
  }
  static void TearDownTestSuite() {
    delete data_;
    delete offline_;
  }
  static std::string Mcap() { return *data_ + "/site_floor.mcap"; }
  static std::string OfflineTrajectory() {
    return *offline_ + "/trajectory.tum";
  }

  static std::string* data_;
  static std::string* offline_;
};

std::string* LiveRunTest::data_ = nullptr;
std::string* LiveRunTest::offline_ = nullptr;

TEST_F(LiveRunTest, ReplayExampleGivesTheOfflineTrajectory) {
  const std::string out = testing::MakeTemporaryDirectory("live_replay");
  const testing::ProgramResult result = testing::RunCommand(
      std::string(THERMAL_SLAM_BINARY_DIR) + "/tests/live_replay " + Mcap() +
      " " + out + " --as_fast_as_possible");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("latency: "));
  EXPECT_THAT(result.output, HasSubstr(" node 0 latency "));
  EXPECT_THAT(result.output, HasSubstr("(0 rejected)"));
  EXPECT_LT(testing::MaxPositionDistance(OfflineTrajectory(),
                                         out + "/trajectory.tum"),
            kMaxDistance);
  // The same path as `run`: the same bytes.
  EXPECT_EQ(testing::ReadFileOrEmpty(out + "/trajectory.tum"),
            testing::ReadFileOrEmpty(OfflineTrajectory()));
}

TEST_F(LiveRunTest, LateLaserWithinToleranceAndBadMessagesBeyondIt) {
  const common::ConfigurationFileResolver resolver(
      {std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files"});
  proto::ThermalSlamOptions options;
  ASSERT_TRUE(
      common::LoadLuaConfiguration(resolver, "sim_robot.lua", &options).ok());
  // Without thermal odometry: with it, frames that arrive ahead of a late
  // laser still move this run's trajectory by up to 3 cm (a known gap of
  // thermal_odometry.h, not of the collator), so both runs here leave it out.
  options.mutable_thermal()->mutable_odometry()->set_enabled(false);
  const std::string offline =
      testing::MakeTemporaryDirectory("live_late_laser_offline");
  {
    std::ofstream robot(offline + "/robot.lua");
    robot << "include \"sim_robot.lua\"\n"
             "options.thermal.odometry.enabled = false\n"
             "return options\n";
  }
  const testing::ProgramResult offline_run = testing::RunThermalSlam(
      "run --progress=false --configuration_directory=" + offline +
      " --configuration_basename=robot.lua --input=" + Mcap() +
      " --output_dir=" + offline);
  ASSERT_EQ(offline_run.exit_code, 0) << offline_run.output;
  const std::string offline_trajectory = offline + "/trajectory.tum";
  io::RegisterBuiltinSources();
  auto source = sensor::CreateSensorSource(options, {Mcap()});
  ASSERT_TRUE(source.ok()) << source.status();
  // Arrival order: the laser 0.3 s late (max_lag_seconds is 1 s), the others
  // on time. (Not the IMU: its readings share stamps with the scans, and a
  // late one would follow the scan of its stamp instead of preceding it,
  // which on this stretch of site_floor alone moves the trajectory by metres:
  // the first scan then has no IMU reading, as in the ROS 1 bag of this run.)
  struct Arrival {
    common::Time time;
    sensor::SensorMessage message;
  };
  std::vector<Arrival> arrivals;
  for (;;) {
    auto message = (*source)->Next();
    ASSERT_TRUE(message.ok()) << message.status();
    if (!message->has_value()) break;
    common::Time time = sensor::GetTime(**message);
    if ((*message)->sensor_id == "/scan") time += common::FromSeconds(0.3);
    arrivals.push_back(Arrival{time, std::move(**message)});
  }
  std::stable_sort(
      arrivals.begin(), arrivals.end(),
      [](const Arrival& a, const Arrival& b) { return a.time < b.time; });

  int num_poses = 0;
  LiveSlamOptions live_options;
  live_options.pose_callback = [&num_poses](const LivePose&) { ++num_poses; };
  auto slam = LiveSlam::Create(options, live_options);
  ASSERT_TRUE(slam.ok()) << slam.status();
  int num_late = 0;
  bool due = false;
  for (size_t i = 0; i < arrivals.size(); ++i) {
    const sensor::SensorMessage& message = arrivals[i].message;
    ASSERT_TRUE((*slam)->Push(message).ok()) << i;
    // Now and then, after an IMU message: a copy 1.5 s late, a message of an
    // unknown sensor, an image of another size. Reported, dropped.
    if (i % 500 == 250) due = true;
    if (!due || message.sensor_id != "/imu") continue;
    due = false;
    sensor::SensorMessage late = message;
    std::get<sensor::ImuData>(late.data).time -= common::FromSeconds(1.5);
    const absl::Status status = (*slam)->Push(late);
    EXPECT_EQ(status.code(), absl::StatusCode::kOutOfRange) << status;
    ++num_late;
    EXPECT_EQ((*slam)->Push(sensor::SensorMessage{"/gps", late.data}).code(),
              absl::StatusCode::kInvalidArgument);
    sensor::ThermalImage image;
    image.time = sensor::GetTime(message);
    image.pixels = cv::Mat(7, 9, CV_16UC1, cv::Scalar(0));
    EXPECT_THAT(
        std::string((*slam)->Push({"/thermal/image_raw", image}).message()),
        HasSubstr("the image is 9x7 pixels"));
  }
  EXPECT_GT(num_late, 0);
  const std::string out = testing::MakeTemporaryDirectory("live_late_laser");
  const absl::StatusOr<SessionResult> result = (*slam)->Finish(out);
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(result->num_scans, num_poses);
  EXPECT_EQ(result->num_rejected_messages, 3 * num_late);
  EXPECT_LT(
      testing::MaxPositionDistance(offline_trajectory, out + "/trajectory.tum"),
      kMaxDistance);
  // The same order of messages as offline: the same bytes.
  EXPECT_EQ(testing::ReadFileOrEmpty(out + "/trajectory.tum"),
            testing::ReadFileOrEmpty(offline_trajectory));
  EXPECT_EQ((*slam)->Push(arrivals.back().message).code(),
            absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ((*slam)->Finish(out).status().code(),
            absl::StatusCode::kFailedPrecondition);
}

}  // namespace
}  // namespace thermal_slam
