// The simulator writes the same recording as a ROS 1 bag, an MCAP file and a
// rosbag2 bag. The MCAP and rosbag2 readers give messages with equal stamps in
// the order they were written, so the two map to the same bytes. The ROS 1
// reader (librosbag's View) orders equal stamps by the state of its merge
// heap (at t = 0: camera_info, image, scan, IMU; later IMU before scan), which
// is another order: the ROS 1 trajectory has the same stamps and stays within
// millimetres (0.6 mm RMSE on this run), but is not the same bytes.
#include <string>

#include "absl/strings/str_cat.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testing/run_program.h"
#include "tests/testing/trajectory_comparison.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;

TEST(Ros2FormatsRunTest, EveryFormatMapsToTheSameTrajectory) {
  const std::string data = testing::MakeTemporaryDirectory("formats_data");
  struct Format {
    std::string name;
    std::string input;  // relative to its data folder
  };
  const Format formats[] = {{"ros1", "site_floor.bag"},
                            {"mcap", "site_floor.mcap"},
                            {"db3", "site_floor"}};
  std::string reference_trajectory, reference_map, reference_truth;
  std::string ros1_trajectory_path, mcap_trajectory_path;
  for (const Format& format : formats) {
    const std::string folder = data + "/" + format.name;
    auto result = testing::RunThermalSlam(
        "simulate --scenario=site_floor --seed=2 --duration_s=12 --format=" +
        format.name + " --output_dir=" + folder);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const std::string out =
        testing::MakeTemporaryDirectory("formats_out_" + format.name);
    // The shipped robot file (source.type "rosbag") picks the reader by the
    // input's name.
    result = testing::RunThermalSlam(
        "run --configuration_basename=sim_robot.lua --input=" + folder + "/" +
        format.input + " --output_dir=" + out);
    ASSERT_EQ(result.exit_code, 0) << format.name << ": " << result.output;
    EXPECT_THAT(result.output, HasSubstr("/scan"));
    const std::string trajectory =
        testing::ReadFileOrEmpty(out + "/trajectory.tum");
    const std::string map = testing::ReadFileOrEmpty(out + "/map.pgm");
    const std::string truth =
        testing::ReadFileOrEmpty(folder + "/ground_truth.tum");
    ASSERT_GT(trajectory.size(), 1000u) << format.name;
    ASSERT_GT(map.size(), 1000u) << format.name;
    if (format.name == "ros1") {
      ros1_trajectory_path = out + "/trajectory.tum";
      reference_truth = truth;
      continue;
    }
    EXPECT_TRUE(truth == reference_truth) << format.name;
    if (format.name == "mcap") {
      mcap_trajectory_path = out + "/trajectory.tum";
      reference_trajectory = trajectory;
      reference_map = map;
      continue;
    }
    // rosbag2 and MCAP: byte for byte.
    EXPECT_TRUE(trajectory == reference_trajectory)
        << format.name << ": trajectory.tum differs from the MCAP file's";
    EXPECT_TRUE(map == reference_map)
        << format.name << ": map.pgm differs from the MCAP file's";
  }
  EXPECT_LT(
      testing::MaxPositionDistance(ros1_trajectory_path, mcap_trajectory_path),
      0.01);
}

TEST(Ros2FormatsRunTest, UnknownFormatIsAnError) {
  const auto result = testing::RunThermalSlam(
      "simulate --scenario=site_floor --format=bag2 --output_dir=" +
      testing::MakeTemporaryDirectory("formats_bad"));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr("expected ros1, mcap or db3"));
}

}  // namespace
}  // namespace thermal_slam
