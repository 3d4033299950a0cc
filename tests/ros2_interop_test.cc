// Interoperability with independent MCAP and CDR implementations: Node with
// @mcap/core, @foxglove/rosmsg and @foxglove/rosmsg2-serialization
// (tests/interop, installed by scripts/install_dependencies.sh).
//  (a) an MCAP file they write is read by ThermalSLAM's sources;
//  (b) the MCAP files ThermalSLAM writes (the simulator's, export's) are read
//      by them, with the same topics, types, counts and field values.
#include "tests/testing/ros2_interop.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/builtin_sources.h"
#include "io/mcap_reader.h"
#include "io/ros2_messages.h"
#include "sensor/sensor_source.h"
#include "tests/testing/run_program.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;

proto::ThermalSlamOptions Options() {
  proto::ThermalSlamOptions options;
  auto* sensors = options.mutable_sensors();
  sensors->mutable_laser()->set_topic("/scan");
  sensors->mutable_laser()->set_min_range(0.1);
  sensors->mutable_laser()->set_max_range(30.);
  sensors->mutable_imu()->set_topic("/imu");
  sensors->mutable_odometry()->set_topic("/odom");
  sensors->mutable_thermal_camera()->set_image_topic("/thermal/image_raw");
  sensors->mutable_thermal_camera()->set_camera_info_topic(
      "/thermal/camera_info");
  options.mutable_source()->set_type("mcap");
  options.mutable_source()->mutable_rosbag()->set_ignore_unknown_topics(false);
  options.mutable_source()->mutable_rosbag()->set_orientation_norm_tolerance(
      0.01);
  return options;
}

TEST(Ros2InteropTest, ReadsAnMcapWrittenByTheNodeLibraries) {
  ASSERT_TRUE(testing::NodeInteropInstalled()) << testing::kNodeInteropMissing;
  const std::string path =
      testing::MakeTemporaryDirectory("interop_node") + "/node.mcap";
  const testing::ProgramResult written =
      testing::RunCommand(testing::NodeScript("write_mcap.mjs") + " " + path);
  ASSERT_EQ(written.exit_code, 0) << written.output;

  // The container: topics, types, counts, in time order.
  auto reader = io::McapReader::Open(path);
  ASSERT_TRUE(reader.ok()) << reader.status();
  EXPECT_TRUE((*reader)->used_summary());
  EXPECT_EQ((*reader)->total_messages(), 20 + 5 + 3 + 3 + 4 + 1);
  std::map<std::string, std::pair<std::string, int>> topics;
  uint64_t last_time = 0;
  for (;;) {
    auto next = (*reader)->Next();
    ASSERT_TRUE(next.ok()) << next.status();
    if (!next->has_value()) break;
    EXPECT_LE(last_time, (*next)->log_time);
    last_time = (*next)->log_time;
    EXPECT_EQ((*next)->message_encoding, "cdr");
    auto& [type, count] = topics[(*next)->topic];
    type = (*next)->schema_name;
    ++count;
  }
  const std::map<std::string, std::pair<std::string, int>> expected = {
      {"/imu", {"sensor_msgs/msg/Imu", 20}},
      {"/scan", {"sensor_msgs/msg/LaserScan", 5}},
      {"/thermal/image_raw", {"sensor_msgs/msg/Image", 3}},
      {"/thermal/camera_info", {"sensor_msgs/msg/CameraInfo", 3}},
      {"/odom", {"nav_msgs/msg/Odometry", 4}},
      {"/chatter", {"std_msgs/msg/String", 1}}};
  EXPECT_EQ(topics, expected);

  // The decoded values, through the source.
  io::RegisterBuiltinSources();
  auto source = sensor::CreateSensorSource(Options(), {path});
  ASSERT_TRUE(source.ok()) << source.status();
  std::map<std::string, std::vector<sensor::SensorMessage>> messages;
  for (;;) {
    auto next = (*source)->Next();
    ASSERT_TRUE(next.ok()) << next.status();
    if (!next->has_value()) break;
    messages[(*next)->sensor_id].push_back(std::move(**next));
  }
  ASSERT_EQ(messages["/imu"].size(), 20u);
  ASSERT_EQ(messages["/scan"].size(), 5u);
  ASSERT_EQ(messages["/thermal/image_raw"].size(), 3u);
  ASSERT_EQ(messages["/thermal/camera_info"].size(), 3u);
  ASSERT_EQ(messages["/odom"].size(), 4u);
  const auto& report = (*source)->report();
  EXPECT_EQ(report.topics.at("/chatter").rejected, 1);
  EXPECT_EQ(report.topics.at("/scan").dropped_beams.at("NaN"), 5);

  const auto& imu = std::get<sensor::ImuData>(messages["/imu"][7].data);
  EXPECT_EQ(common::ToNanoseconds(imu.time), 1000'350'000'000);
  EXPECT_EQ(imu.frame_id, "imu_link");
  EXPECT_DOUBLE_EQ(imu.linear_acceleration.z(), 9.8 + 0.001 * 7);
  EXPECT_DOUBLE_EQ(imu.linear_acceleration.y(), -0.2);
  EXPECT_DOUBLE_EQ(imu.angular_velocity.z(), 0.02 * 7);
  ASSERT_TRUE(imu.orientation.has_value());
  EXPECT_NEAR(imu.orientation->z(), std::sin(0.035), 1e-12);
  const auto& scan = std::get<sensor::LaserScan>(messages["/scan"][2].data);
  EXPECT_EQ(common::ToNanoseconds(scan.time), 1000'410'000'000);
  ASSERT_EQ(scan.beams.size(), 6u);
  EXPECT_EQ(scan.beams[0].range, 3.f);
  EXPECT_FLOAT_EQ(scan.beams[0].angle, -1.5f);
  EXPECT_FLOAT_EQ(scan.beams[5].angle, 1.5f);
  const auto& image =
      std::get<sensor::ThermalImage>(messages["/thermal/image_raw"][1].data);
  ASSERT_EQ(image.pixels.rows, 2);
  ASSERT_EQ(image.pixels.cols, 3);
  EXPECT_EQ(image.pixels.at<uint16_t>(1, 2), 30105);
  EXPECT_EQ(image.encoding, "16UC1");
  const auto& info = std::get<sensor::CameraCalibration>(
      messages["/thermal/camera_info"][0].data);
  EXPECT_EQ(info.K(0, 2), 80.);
  EXPECT_EQ(info.K(1, 2), 60.);
  EXPECT_EQ(info.width, 160);
  EXPECT_EQ(info.distortion_coefficients[0], 0.1);
  const auto& odometry =
      std::get<sensor::OdometryData>(messages["/odom"][3].data);
  EXPECT_EQ(odometry.pose.translation().x(), 1.5);
  EXPECT_EQ(odometry.pose.translation().y(), -0.75);
}

TEST(Ros2InteropTest, TheNodeLibrariesReadTheSimulatorsMcap) {
  ASSERT_TRUE(testing::NodeInteropInstalled()) << testing::kNodeInteropMissing;
  const std::string data = testing::MakeTemporaryDirectory("interop_sim");
  const testing::ProgramResult simulated = testing::RunThermalSlam(
      "simulate --scenario=site_floor --seed=1 --duration_s=3 --format=mcap "
      "--output_dir=" +
      data);
  ASSERT_EQ(simulated.exit_code, 0) << simulated.output;
  const std::string path = data + "/site_floor.mcap";
  const testing::McapSummary node = testing::ReadWithNode(path);
  ASSERT_TRUE(node.error.empty()) << node.error;
  const testing::McapSummary ours = testing::ReadWithThermalSlam(path);
  ASSERT_TRUE(ours.error.empty()) << ours.error;
  EXPECT_EQ(node.topics, ours.topics);
  EXPECT_THAT(node.topics,
              ::testing::Contains(::testing::Pair(
                  "/scan", "sensor_msgs/msg/LaserScan ros2msg cdr 60")));
  testing::ExpectSameFields(node, ours);
}

TEST(Ros2InteropTest, TheNodeLibrariesReadTheExportedMcap) {
  ASSERT_TRUE(testing::NodeInteropInstalled()) << testing::kNodeInteropMissing;
  const std::string data = testing::MakeTemporaryDirectory("interop_export");
  testing::ProgramResult result = testing::RunThermalSlam(
      "simulate --scenario=site_floor --seed=1 --duration_s=10 --output_dir=" +
      data);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  result = testing::RunThermalSlam(
      "run --configuration_basename=sim_robot.lua --input=" + data +
      "/site_floor.bag --output_dir=" + data + "/run");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::string out = data + "/export";
  result = testing::RunThermalSlam("export --state=" + data +
                                   "/run/state.pbstream --format=mcap "
                                   "--output_dir=" +
                                   out);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  // The usual outputs are still the run's, byte for byte.
  EXPECT_EQ(testing::ReadFileOrEmpty(out + "/trajectory.tum"),
            testing::ReadFileOrEmpty(data + "/run/trajectory.tum"));

  const std::string path = out + "/outputs.mcap";
  const testing::McapSummary node = testing::ReadWithNode(path);
  ASSERT_TRUE(node.error.empty()) << node.error;
  const testing::McapSummary ours = testing::ReadWithThermalSlam(path);
  ASSERT_TRUE(ours.error.empty()) << ours.error;
  EXPECT_EQ(node.topics, ours.topics);
  testing::ExpectSameFields(node, ours);

  // One pose per line of trajectory.tum, its first line's pose first.
  const std::string tum = testing::ReadFileOrEmpty(out + "/trajectory.tum");
  const std::vector<std::string> lines =
      absl::StrSplit(tum, '\n', absl::SkipEmpty());
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(
      node.topics.at("/trajectory"),
      absl::StrCat("geometry_msgs/msg/PoseStamped ros2msg cdr ", lines.size()));
  const std::vector<std::string> first = absl::StrSplit(lines[0], ' ');
  double x, node_x;
  ASSERT_TRUE(absl::SimpleAtod(first[1], &x));
  ASSERT_TRUE(absl::SimpleAtod(
      node.fields.at("/trajectory first pose.position.x"), &node_x));
  EXPECT_NEAR(node_x, x, 1e-6);  // TUM prints 6+ decimals
  EXPECT_EQ(node.fields.at("/trajectory first header.frame_id"), "map");
  EXPECT_EQ(node.topics.at("/map"), "nav_msgs/msg/OccupancyGrid ros2msg cdr 1");
  EXPECT_EQ(node.topics.at("/thermal_map"),
            "sensor_msgs/msg/PointCloud2 ros2msg cdr 1");
  EXPECT_EQ(node.fields.at("/thermal_map first fields.3.name"), "temperature");
  EXPECT_EQ(node.fields.at("/thermal_map first point_step"), "16");
  double points;
  ASSERT_TRUE(
      absl::SimpleAtod(node.fields.at("/thermal_map first width"), &points));
  EXPECT_GT(points, 1000.);
  // The map's size is map.pgm's.
  const std::string pgm = testing::ReadFileOrEmpty(out + "/map.pgm");
  const std::vector<std::string> pgm_header =
      absl::StrSplit(pgm.substr(0, 32), absl::ByAnyChar(" \n"));
  ASSERT_GE(pgm_header.size(), 3u);
  EXPECT_EQ(node.fields.at("/map first info.width"), pgm_header[1]);
  EXPECT_EQ(node.fields.at("/map first info.height"), pgm_header[2]);
}

}  // namespace
}  // namespace thermal_slam
