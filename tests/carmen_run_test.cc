// `thermal_slam run` with the shipped carmen_flaser.lua on the heads of real
// Radish logs.

#include <cmath>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "common/math.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/tum_trajectory.h"
#include "tests/testing/run_program.h"
#include "thermal_slam/evaluation/trajectory_metrics.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;

// Copies the first 'num_lines' lines of the Radish log NAME-corrected.log.gz
// to DIR/head.log and maps them with the shipped carmen_flaser.lua into
// DIR/out.
testing::ProgramResult MapHeadOfRadishLog(const std::string& name,
                                          const int num_lines,
                                          const std::string& dir) {
  const std::string log = dir + "/head.log";
  const testing::ProgramResult copied = testing::RunCommand(
      std::string("zcat '") + THERMAL_SLAM_SHARED_DIR +
      "/data/radish-corrected/" + name + "-corrected.log.gz' | head -n " +
      std::to_string(num_lines) + " > '" + log + "'");
  if (copied.exit_code != 0) return copied;
  return testing::RunThermalSlam(
      std::string("run --configuration_directory=") + THERMAL_SLAM_SOURCE_DIR +
      "/configuration_files --configuration_basename=carmen_flaser.lua "
      "--progress=false --input=" +
      log + " --output_dir=" + dir + "/out");
}

// infinite-corridor-corrected.log.gz has four negative stamps, then
// 4294967295 s on every later line. The clock once jumped there and the pose
// extrapolator carried the velocity over the jump, putting the fifth scan
// 1e11 m away; casting its cells to int was undefined and the correlative scan
// matcher read outside the grid (SIGSEGV).
// The first 1200 lines hold 109 scans, about 100 m of corridor.
constexpr int kHeadLines = 1200;
constexpr int kHeadScans = 109;
// Generous: the robot drives about 1 m between scans.
constexpr double kMaxDistanceFromStartM = 200.;

TEST(CarmenRunTest, GarbageStampsInARealLogMapWithoutCrashing) {
  const std::string dir = testing::MakeTemporaryDirectory("carmen_run");
  const testing::ProgramResult result =
      MapHeadOfRadishLog("infinite-corridor", kHeadLines, dir);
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

// The corrected poses of a CARMEN log's FLASER lines (the three fields after
// the ranges).
std::vector<common::Rigid2d> FlaserPoses(const std::string& path) {
  std::vector<common::Rigid2d> poses;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string tag;
    int num_ranges = 0;
    if (!(fields >> tag) || tag != "FLASER" || !(fields >> num_ranges)) {
      continue;
    }
    double value = 0.;
    for (int i = 0; i < num_ranges; ++i) fields >> value;
    double x = 0., y = 0., theta = 0.;
    fields >> x >> y >> theta;
    poses.push_back(common::Rigid2d({x, y}, theta));
  }
  return poses;
}

// A step is wrong when it differs from the corrected path's by more than this.
constexpr double kWrongStepM = 0.2;
constexpr double kWrongStepDeg = 3.;

// How DIR/out/trajectory.tum compares with the corrected path of DIR/head.log
// (both hold one pose per FLASER line, in order, so they pair by index).
struct PathErrors {
  int num_poses = 0;  // in the trajectory; the corrected path must match
  int num_wrong_steps = 0;
  double ate_rmse_m = 0.;  // after rigid alignment
};

absl::StatusOr<PathErrors> CompareWithCorrectedPath(const std::string& dir) {
  const auto estimate = io::ReadTumTrajectory(dir + "/out/trajectory.tum");
  if (!estimate.ok()) return estimate.status();
  const std::vector<common::Rigid2d> corrected = FlaserPoses(dir + "/head.log");
  if (corrected.size() != estimate->size()) {
    return absl::InvalidArgumentError(absl::StrCat(
        estimate->size(), " poses for ", corrected.size(), " FLASER lines"));
  }
  PathErrors errors;
  errors.num_poses = static_cast<int>(estimate->size());
  // The corrected path at the estimate's stamps: equal stamps pair each pose
  // with its own corrected pose, however far apart the scans are.
  std::vector<io::TimedPose> truth;
  for (size_t i = 0; i < corrected.size(); ++i) {
    truth.push_back(
        {(*estimate)[i].time, common::Rigid3d::FromRigid2(corrected[i])});
    if (i == 0) continue;
    const common::Rigid2d estimated_step =
        (*estimate)[i - 1].pose.ToRigid2().inverse() *
        (*estimate)[i].pose.ToRigid2();
    const common::Rigid2d difference =
        (corrected[i - 1].inverse() * corrected[i]).inverse() * estimated_step;
    if (difference.translation().norm() > kWrongStepM ||
        std::abs(difference.normalized_angle()) >
            common::DegToRad(kWrongStepDeg)) {
      ++errors.num_wrong_steps;
    }
  }
  const auto ate = evaluation::ComputeAbsoluteTrajectoryError(
      *estimate, truth,
      /*max_interpolation_gap_s=*/std::numeric_limits<double>::infinity());
  if (!ate.ok()) return ate.status();
  if (ate->translation.count != errors.num_poses) {
    return absl::InternalError(absl::StrCat("ATE paired ",
                                            ate->translation.count, " of ",
                                            errors.num_poses, " poses"));
  }
  errors.ate_rmse_m = ate->translation.rmse;
  return errors;
}

// The head of intel, laser only: the scans are about 1 m and up to 35 degrees
// apart, seconds apart in time, and the robot first turns in place eleven
// times. Local SLAM's 0.1 m correlative window around a constant-velocity
// guess got 127 of these 141 scan-to-scan steps wrong; the scan-to-scans
// matcher's wide search gets 12 wrong.
constexpr int kIntelHeadLines = 3000;
constexpr int kIntelHeadScans = 142;
constexpr int kMaxWrongIntelSteps = 20;

TEST(CarmenRunTest, SparseScansFollowTheCorrectedPathLaserOnly) {
  const std::string dir = testing::MakeTemporaryDirectory("carmen_run");
  const testing::ProgramResult result =
      MapHeadOfRadishLog("intel", kIntelHeadLines, dir);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("searched wide"));
  const absl::StatusOr<PathErrors> errors = CompareWithCorrectedPath(dir);
  ASSERT_TRUE(errors.ok()) << errors.status();
  EXPECT_EQ(errors->num_poses, kIntelHeadScans);
  EXPECT_LE(errors->num_wrong_steps, kMaxWrongIntelSteps);
}

// All of seattle (240 scans, ~1 m apart), laser only. With submaps of 90
// scans, the newer half of a submap spanned ~90 m of path before the older one
// finished, and loop closure found nothing to close against: 0 closures, ATE
// 0.83 m against the corrected path. submaps.max_travel_distance = 30 m gives
// 26 closures and 0.42 m.
constexpr int kMinSeattleLoopClosures = 10;
constexpr double kMaxSeattleAteRmseM = 0.6;

TEST(CarmenRunTest, SparseScansCloseLoopsWithinSubmapsOfBoundedTravel) {
  const std::string dir = testing::MakeTemporaryDirectory("carmen_run");
  const testing::ProgramResult result =
      MapHeadOfRadishLog("seattle", /*num_lines=*/1000000, dir);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  std::smatch closures;
  ASSERT_TRUE(std::regex_search(result.output, closures,
                                std::regex("\\(([0-9]+) loop closures\\)")))
      << result.output;
  EXPECT_GE(std::stoi(closures[1]), kMinSeattleLoopClosures);
  const absl::StatusOr<PathErrors> errors = CompareWithCorrectedPath(dir);
  ASSERT_TRUE(errors.ok()) << errors.status();
  EXPECT_LE(errors->ate_rmse_m, kMaxSeattleAteRmseM);
}

// All of fhw (487 scans), laser only. Where the submap holds an earlier wrong
// step, the new match on it from the wide search's pose pulled good poses off
// (a straight corridor matched 18 degrees turned at scan 423): 20 wrong steps,
// ATE 10.2 m. Keeping the search's pose when that match scores more than
// scan_to_scans_matcher.max_rematch_score_loss below it: 12 wrong, 4.4 m.
constexpr int kMaxWrongFhwSteps = 16;
constexpr double kMaxFhwAteRmseM = 7.;

TEST(CarmenRunTest, SearchPoseIsKeptWhereTheSubmapPullsItOff) {
  const std::string dir = testing::MakeTemporaryDirectory("carmen_run");
  const testing::ProgramResult result =
      MapHeadOfRadishLog("fhw", /*num_lines=*/1000000, dir);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output,
              HasSubstr("kept there, not matched on the submap"));
  const absl::StatusOr<PathErrors> errors = CompareWithCorrectedPath(dir);
  ASSERT_TRUE(errors.ok()) << errors.status();
  EXPECT_LE(errors->num_wrong_steps, kMaxWrongFhwSteps);
  EXPECT_LE(errors->ate_rmse_m, kMaxFhwAteRmseM);
}

}  // namespace
}  // namespace thermal_slam
