// `thermal_slam run` with the shipped carmen_flaser.lua on the head of a real
// Radish log whose stamps are garbage: infinite-corridor-corrected.log.gz has
// four negative stamps, then 4294967295 s on every later line. The clock once
// jumped there and the pose extrapolator carried the velocity over the jump,
// putting the fifth scan 1e11 m away; casting its cells to int was undefined
// and the correlative scan matcher read outside the grid (SIGSEGV).

#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/tum_trajectory.h"
#include "tests/testing/run_program.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;

// The first 1200 lines hold 109 scans, about 100 m of corridor.
constexpr int kHeadLines = 1200;
constexpr int kHeadScans = 109;
// Generous: the robot drives about 1 m between scans.
constexpr double kMaxDistanceFromStartM = 200.;

TEST(CarmenRunTest, GarbageStampsInARealLogMapWithoutCrashing) {
  const std::string dir = testing::MakeTemporaryDirectory("carmen_run");
  const std::string log = dir + "/infinite_corridor_head.log";
  auto result = testing::RunCommand(
      std::string("zcat '") + THERMAL_SLAM_SHARED_DIR +
      "/data/radish-corrected/infinite-corridor-corrected.log.gz' | head -n " +
      std::to_string(kHeadLines) + " > '" + log + "'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  result = testing::RunThermalSlam(
      std::string("run --configuration_directory=") + THERMAL_SLAM_SOURCE_DIR +
      "/configuration_files --configuration_basename=carmen_flaser.lua "
      "--progress=false --input=" +
      log + " --output_dir=" + dir + "/out");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr(std::to_string(kHeadScans) + " scans"));
  const auto trajectory = io::ReadTumTrajectory(dir + "/out/trajectory.tum");
  ASSERT_TRUE(trajectory.ok()) << trajectory.status();
  ASSERT_EQ(trajectory->size(), static_cast<size_t>(kHeadScans));
  const auto start = trajectory->front().pose.translation();
  for (const io::TimedPose& pose : *trajectory) {
    EXPECT_LT((pose.pose.translation() - start).norm(), kMaxDistanceFromStartM);
  }
}

}  // namespace
}  // namespace thermal_slam
