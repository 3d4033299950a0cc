// The simulator writes the same recording as a ROS 1 bag, an MCAP file and a
// rosbag2 bag, and all three map to the same bytes. The readers give messages
// with equal stamps in different orders (librosbag's View by the state of its
// merge heap: at t = 0 camera_info, image, scan, IMU; MCAP and rosbag2 in the
// order they were written); the collator puts equal stamps in one order.
#include <string>

#include "absl/strings/str_cat.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testing/run_program.h"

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
      reference_trajectory = trajectory;
      reference_map = map;
      reference_truth = truth;
      continue;
    }
    EXPECT_TRUE(truth == reference_truth) << format.name;
    EXPECT_TRUE(trajectory == reference_trajectory)
        << format.name << ": trajectory.tum differs from the ROS 1 bag's";
    EXPECT_TRUE(map == reference_map)
        << format.name << ": map.pgm differs from the ROS 1 bag's";
  }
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
