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
#include "common/testing/shared_data.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/tum_trajectory.h"
#include "tests/testing/run_program.h"
#include "thermal_slam/evaluation/trajectory_metrics.h"

namespace thermal_slam {
namespace {

using common::testing::DataFileExists;
using ::testing::HasSubstr;

// The Radish log NAME-corrected.log.gz of the shared data.
std::string RadishLog(const std::string& name) {
  return common::testing::SharedDataPath("radish-corrected/" + name +
                                         "-corrected.log.gz");
}

// Copies 'num_lines' lines of the Radish log NAME-corrected.log.gz, from line
// 'first_line' (1-based), to DIR/head.log and maps them with the shipped
// carmen_flaser.lua into DIR/out.
testing::ProgramResult MapPartOfRadishLog(const std::string& name,
                                          const int first_line,
                                          const int num_lines,
                                          const std::string& dir) {
  const std::string log = dir + "/head.log";
  const testing::ProgramResult copied =
      testing::RunCommand("zcat '" + RadishLog(name) + "' | tail -n +" +
                          std::to_string(first_line) + " | head -n " +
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
  ASSERT_TRUE(DataFileExists(RadishLog("infinite-corridor")));
  const std::string dir = testing::MakeTemporaryDirectory("carmen_run");
  const testing::ProgramResult result = MapPartOfRadishLog(
      "infinite-corridor", /*first_line=*/1, kHeadLines, dir);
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

// Maps part of the Radish log NAME (see MapPartOfRadishLog) and compares the
// trajectory with the corrected path. Fails the test if the run or the
// comparison fails.
void MapAndCompareWithCorrectedPath(const std::string& name,
                                    const int first_line, const int num_lines,
                                    std::string* output, PathErrors* errors) {
  ASSERT_TRUE(DataFileExists(RadishLog(name)));
  const std::string dir = testing::MakeTemporaryDirectory("carmen_run");
  const testing::ProgramResult result =
      MapPartOfRadishLog(name, first_line, num_lines, dir);
  *output = result.output;
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const absl::StatusOr<PathErrors> compared = CompareWithCorrectedPath(dir);
  ASSERT_TRUE(compared.ok()) << compared.status();
  *errors = *compared;
}

// The number matched by the one group of 'pattern' (a regex) in a run's
// output, or -1 if the pattern is not there.
int NumberInOutput(const std::string& output, const std::string& pattern) {
  std::smatch match;
  if (!std::regex_search(output, match, std::regex(pattern))) return -1;
  return std::stoi(match[1]);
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
  std::string output;
  PathErrors errors;
  ASSERT_NO_FATAL_FAILURE(MapAndCompareWithCorrectedPath(
      "intel", /*first_line=*/1, kIntelHeadLines, &output, &errors));
  EXPECT_THAT(output, HasSubstr("searched wide"));
  EXPECT_EQ(errors.num_poses, kIntelHeadScans);
  EXPECT_LE(errors.num_wrong_steps, kMaxWrongIntelSteps);
}

// All of seattle (240 scans, ~1 m apart), laser only. With submaps of 90
// scans, the newer half of a submap spanned ~90 m of path before the older one
// finished, and loop closure found nothing to close against: 0 closures, ATE
// 0.83 m against the corrected path. submaps.max_travel_distance = 30 m gives
// 26 closures and 0.42 m.
constexpr int kMinSeattleLoopClosures = 10;
constexpr double kMaxSeattleAteRmseM = 0.6;

TEST(CarmenRunTest, SparseScansCloseLoopsWithinSubmapsOfBoundedTravel) {
  std::string output;
  PathErrors errors;
  ASSERT_NO_FATAL_FAILURE(MapAndCompareWithCorrectedPath(
      "seattle", /*first_line=*/1, /*num_lines=*/1000000, &output, &errors));
  EXPECT_GE(NumberInOutput(output, "\\(([0-9]+) loop closures\\)"),
            kMinSeattleLoopClosures)
      << output;
  EXPECT_LE(errors.ate_rmse_m, kMaxSeattleAteRmseM);
}

// All of fhw (487 scans), laser only. Where the submap holds an earlier wrong
// step, the new match on it from the wide search's pose pulled good poses off
// (a straight corridor matched 18 degrees turned at scan 423): 20 wrong steps,
// ATE 10.2 m. Keeping the search's pose when that match scores more than
// scan_to_scans_matcher.max_rematch_score_loss below it: 12 wrong, 4.4 m.
constexpr int kMaxWrongFhwSteps = 16;
constexpr double kMaxFhwAteRmseM = 7.;

TEST(CarmenRunTest, SearchPoseIsKeptWhereTheSubmapPullsItOff) {
  std::string output;
  PathErrors errors;
  ASSERT_NO_FATAL_FAILURE(MapAndCompareWithCorrectedPath(
      "fhw", /*first_line=*/1, /*num_lines=*/1000000, &output, &errors));
  EXPECT_THAT(output, HasSubstr("kept there, not matched on the submap"));
  EXPECT_LE(errors.num_wrong_steps, kMaxWrongFhwSteps);
  EXPECT_LE(errors.ate_rmse_m, kMaxFhwAteRmseM);
}

// freiburg-campus, outdoors, scans 880-1039 (lines 10134-11766). At scans
// 921-923 and 1022-1024 the last 3 scans overlap the new one too little:
// the search's best scored 0.05-0.19, below min_search_score, and local SLAM's
// own match turned the scans by up to 18 degrees (on all of campus the
// heading was 25 and then 37 degrees off from there on: ATE 44 m). Searching
// again against the last 8 scans (num_fallback_reference_scans) finds them.
// Here: 22 wrong steps, ATE 2.15 m without; 11 and 0.19 m with it.
constexpr int kCampusSliceFirstLine = 10134;
constexpr int kCampusSliceLines = 1633;
constexpr int kCampusSliceScans = 160;
constexpr int kMaxWrongCampusSliceSteps = 16;
constexpr double kMaxCampusSliceAteRmseM = 0.6;

TEST(CarmenRunTest, OutdoorsTheSearchFallsBackOnOlderScans) {
  std::string output;
  PathErrors errors;
  ASSERT_NO_FATAL_FAILURE(
      MapAndCompareWithCorrectedPath("freiburg-campus", kCampusSliceFirstLine,
                                     kCampusSliceLines, &output, &errors));
  EXPECT_GE(
      NumberInOutput(output, "num_fallback_reference_scans\\): ([0-9]+) "), 1)
      << output;
  EXPECT_EQ(errors.num_poses, kCampusSliceScans);
  EXPECT_LE(errors.num_wrong_steps, kMaxWrongCampusSliceSteps);
  EXPECT_LE(errors.ate_rmse_m, kMaxCampusSliceAteRmseM);
}

}  // namespace
}  // namespace thermal_slam
