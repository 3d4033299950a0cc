#include "mapping/local_trajectory_builder_2d.h"

#include <cmath>
#include <random>
#include <vector>

#include "common/math.h"
#include "common/time.h"
#include "gtest/gtest.h"
#include "mapping/pose_graph/pose_graph_options_for_testing.h"
#include "mapping/testing/synthetic_room.h"
#include "proto/sensor_options.pb.h"
#include "proto/trajectory_builder_options.pb.h"

namespace thermal_slam {
namespace mapping {
namespace {

// A corridor along x: no curvature along it, much across it.
TEST(FuseWithPredictionTest, KeepsThePredictionAlongTheUnconstrainedAxis) {
  const common::Rigid2d predicted({1.0, 2.0}, 0.1);
  const common::Rigid2d matched({0.7, 2.03}, 0.12);
  Eigen::Matrix2d hessian;
  hessian << 0.5, 0., 0., 400.;
  const common::Rigid2d fused =
      FuseWithPrediction(predicted, matched, hessian, 1., /*degenerate=*/0.);
  // x: (0.5 * 0.7 + 1 * 1.0) / 1.5; y: (400 * 2.03 + 2.0) / 401.
  EXPECT_NEAR(fused.translation().x(), 0.9, 1e-9);
  EXPECT_NEAR(fused.translation().y(), (400. * 2.03 + 2.) / 401., 1e-9);
  EXPECT_DOUBLE_EQ(fused.rotation().angle(), 0.12);
  // Below the degenerate curvature the prediction wins outright.
  const common::Rigid2d remapped =
      FuseWithPrediction(predicted, matched, hessian, 1., /*degenerate=*/8.);
  EXPECT_NEAR(remapped.translation().x(), 1.0, 1e-9);
}

// The same corridor turned by 30 degrees: the fusion works per eigenvector,
// not per axis; negative curvature counts as none.
TEST(FuseWithPredictionTest,
     WorksAlongEigenvectorsAndIgnoresNegativeCurvature) {
  const Eigen::Rotation2Dd rotation(0.5236);
  const Eigen::Vector2d along = rotation * Eigen::Vector2d::UnitX();
  const Eigen::Vector2d across = rotation * Eigen::Vector2d::UnitY();
  const Eigen::Matrix2d hessian =
      -3. * along * along.transpose() + 1e4 * across * across.transpose();
  const common::Rigid2d matched(Eigen::Vector2d(2., 1.), 0.);
  const common::Rigid2d predicted(
      Eigen::Vector2d(2., 1.) + 0.4 * along + 0.2 * across, 0.);
  const common::Rigid2d fused =
      FuseWithPrediction(predicted, matched, hessian, 10., 0.);
  const Eigen::Vector2d moved = fused.translation() - matched.translation();
  EXPECT_NEAR(moved.dot(along), 0.4, 1e-9);
  EXPECT_NEAR(moved.dot(across), 0.2 * 10. / (1e4 + 10.), 1e-9);
}

// Where the scan constrains everything the match is kept (up to the weight
// of the prediction).
TEST(FuseWithPredictionTest, WellConstrainedMatchBarelyMoves) {
  const common::Rigid2d predicted({0., 0.}, 0.);
  const common::Rigid2d matched({0.05, -0.02}, 0.);
  const common::Rigid2d fused = FuseWithPrediction(
      predicted, matched, Eigen::Matrix2d::Identity() * 200., 1., 8.);
  EXPECT_LT((fused.translation() - matched.translation()).norm(), 3e-4);
}

TEST(FuseWithPredictionTest, SaysWhenThePredictionAloneSetADirection) {
  const common::Rigid2d predicted({1.0, 2.0}, 0.);
  const common::Rigid2d matched({0.7, 2.03}, 0.);
  Eigen::Matrix2d corridor;
  corridor << 0.5, 0., 0., 400.;
  Eigen::Vector2d direction;
  FuseWithPrediction(predicted, matched, corridor, 1., 8., &direction);
  EXPECT_NEAR(std::abs(direction.x()), 1., 1e-12);
  EXPECT_NEAR(direction.y(), 0., 1e-12);
  FuseWithPrediction(predicted, matched, Eigen::Matrix2d::Identity() * 200., 1.,
                     8., &direction);
  EXPECT_TRUE(direction.isZero());
  // A degenerate curvature of 0 (off) never remaps.
  FuseWithPrediction(predicted, matched, corridor, 1., 0., &direction);
  EXPECT_TRUE(direction.isZero());
}

// The simulator's kind of scan (1081 beams over 270 degrees, up to 30 m, 1 cm
// range noise) of 'world' from 'pose' at 'seconds'.
sensor::LaserScan SimulatedScan(const std::vector<testing::Segment>& world,
                                const common::Rigid2d& pose,
                                const double seconds, std::mt19937* random) {
  constexpr int kNumBeams = 1081;
  constexpr double kMaxRange = 30.;
  std::normal_distribution<double> range_noise(0., 0.01);
  const double angle_min = common::DegToRad(-135.);
  const double angle_increment = common::DegToRad(270.) / (kNumBeams - 1);
  sensor::LaserScan scan;
  scan.time = common::TimeFromSeconds(seconds);
  scan.frame_id = "laser";
  for (int b = 0; b < kNumBeams; ++b) {
    const double angle = angle_min + b * angle_increment;
    const double range =
        range_noise(*random) +
        testing::RayCast(world, pose.translation(),
                         pose.rotation() *
                             Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    if (!(range < kMaxRange)) continue;
    scan.beams.push_back(sensor::LaserBeam{
        static_cast<float>(angle), static_cast<float>(range), 0.f, 0.f});
  }
  return scan;
}

// Local SLAM as sim_robot.lua sets it up (prediction fusion, static return
// filter, joined surfaces), without its IMU, fed SimulatedScan at 20 Hz from
// a robot driving along +x at 0.5 m/s.
LocalTrajectoryBuilder2D::Statistics DriveThrough(
    const std::vector<testing::Segment>& world, const Eigen::Vector2d& start,
    const double duration_s, LocalPoseRefiner* const refiner = nullptr,
    const double degenerate_curvature = 0.) {
  proto::TrajectoryBuilderOptions options;
  testing::LoadShippedTable("sim_robot.lua", "options.trajectory_builder",
                            &options);
  options.mutable_imu_gravity()->set_use_imu(false);
  options.mutable_pose_extrapolator()->set_use_imu_yaw_rate(false);
  if (degenerate_curvature > 0.) {
    options.mutable_prediction_fusion()->set_degenerate_curvature(
        degenerate_curvature);
  }
  proto::SensorSetupOptions sensors;
  testing::LoadShippedTable("sim_robot.lua", "options.sensors", &sensors);
  LocalTrajectoryBuilder2D builder(options, sensors);
  builder.SetPoseRefiner(refiner, /*trajectory_id=*/3);
  constexpr double kRate = 20.;
  std::mt19937 random(42);
  for (int i = 0; i < static_cast<int>(duration_s * kRate); ++i) {
    const common::Rigid2d pose(start + Eigen::Vector2d(0.5 * i / kRate, 0.),
                               0.);
    builder.AddLaserScan(
        SimulatedScan(world, pose, 1000. + i / kRate, &random));
  }
  return builder.statistics();
}

// With the IMU on, scans that come before its first reading are skipped
// while it may still come (imu_gravity.max_imu_time_offset_s after the first
// scan), not taken as level; later ones without a reading are taken as level.
TEST(LocalTrajectoryBuilder2DTest, ScansBeforeTheImusFirstReadingAreSkipped) {
  proto::TrajectoryBuilderOptions options;
  testing::LoadShippedTable("sim_robot.lua", "options.trajectory_builder",
                            &options);
  options.mutable_pose_extrapolator()->set_use_imu_yaw_rate(false);
  options.mutable_imu_gravity()->set_max_imu_time_offset_s(0.52);
  proto::SensorSetupOptions sensors;
  testing::LoadShippedTable("sim_robot.lua", "options.sensors", &sensors);
  const common::Rigid2d pose({2., 1.5}, 0.);
  std::mt19937 random(42);
  sensor::ImuData level;
  level.linear_acceleration = Eigen::Vector3d(0., 0., 9.81);
  level.angular_velocity = Eigen::Vector3d::Zero();

  // The IMU starts 0.12 s after the laser (scans at 0, 0.05 and 0.10 s).
  LocalTrajectoryBuilder2D late_imu(options, sensors);
  for (int i = 0; i < 10; ++i) {
    const double t = 1000. + 0.05 * i;
    if (t >= 1000.12) {
      level.time = common::TimeFromSeconds(t);
      late_imu.AddImuData(level);
    }
    const auto result = late_imu.AddLaserScan(
        SimulatedScan(testing::RoomWithLShapedObstacle(), pose, t, &random));
    EXPECT_EQ(result == nullptr, i < 3) << i;
  }
  EXPECT_EQ(late_imu.statistics().num_scans_before_imu, 3);
  EXPECT_EQ(late_imu.statistics().num_scans_without_imu, 0);

  // No IMU at all: skipped for the first 0.52 s (11 scans), then level.
  LocalTrajectoryBuilder2D no_imu(options, sensors);
  for (int i = 0; i < 20; ++i) {
    no_imu.AddLaserScan(SimulatedScan(testing::RoomWithLShapedObstacle(), pose,
                                      1000. + 0.05 * i, &random));
  }
  EXPECT_EQ(no_imu.statistics().num_scans_before_imu, 11);
  EXPECT_EQ(no_imu.statistics().num_scans_without_imu, 9);
}

// The static return filter is about a tilted laser plane meeting the floor:
// on by default, it acts only where the robot file gives the laser's height.
TEST(LocalTrajectoryBuilder2DTest, TheStaticReturnFilterNeedsTheLaserHeight) {
  proto::TrajectoryBuilderOptions options;
  testing::LoadShippedTable("sim_robot.lua", "options.trajectory_builder",
                            &options);
  ASSERT_TRUE(options.static_return_filter().enabled());
  options.mutable_imu_gravity()->set_use_imu(false);
  options.mutable_pose_extrapolator()->set_use_imu_yaw_rate(false);
  proto::SensorSetupOptions sensors;
  testing::LoadShippedTable("sim_robot.lua", "options.sensors", &sensors);
  for (const double height : {0.4, 0.}) {
    sensors.set_laser_height_above_floor(height);
    LocalTrajectoryBuilder2D builder(options, sensors);
    std::mt19937 random(42);
    for (int i = 0; i < 5; ++i) {
      builder.AddLaserScan(SimulatedScan(testing::RoomWithLShapedObstacle(),
                                         common::Rigid2d({2., 1.5}, 0.),
                                         1000. + 0.05 * i, &random));
    }
    EXPECT_EQ(builder.statistics().num_matching_points > 0, height > 0.)
        << height;
  }
}

// In a room with an obstacle every direction is seen: each scan after the
// first is fused, none is counted as set by the prediction alone. (The
// corridor's side is checked on the simulator's noisy scans, in
// tests/corridor_run_test.cc: noise-free hits far along a uniform wall are
// dots that repeat exactly from scan to scan, which the grid cost sees as
// curvature along the wall.)
TEST(LocalTrajectoryBuilder2DTest, CountsNoScanInARoom) {
  const LocalTrajectoryBuilder2D::Statistics statistics =
      DriveThrough(testing::RoomWithLShapedObstacle(), {2., 1.5}, 4.);
  EXPECT_EQ(statistics.num_scans_fused, 79);
  EXPECT_EQ(statistics.num_scans_prediction_only, 0);
  EXPECT_EQ(statistics.longest_prediction_only_seconds, 0.);
}

// Knows the truth (DriveThrough's robot at 0.5 m/s along +x from t = 1000 s,
// the local frame starting at its first pose) and answers every request with
// it; records what it was given.
class TruthRefiner : public LocalPoseRefiner {
 public:
  std::optional<double> RefineAlong(const Scan& scan,
                                    const Eigen::Vector2d& direction) override {
    directions.push_back(direction);
    EXPECT_EQ(scan.trajectory_id, 3);
    EXPECT_NE(scan.returns, nullptr);
    if (directions.size() > 10) {
      // The prediction has learnt the motion: 5 cm along +x in 0.1 s.
      const common::Rigid2d later =
          scan.local_pose_at(scan.time + common::FromSeconds(0.1));
      EXPECT_NEAR((later.translation() - scan.local_pose.translation()).x(),
                  0.05, 0.01);
    }
    const double truth = 0.5 * (common::ToSeconds(scan.time) - 1000.);
    return (truth - scan.local_pose.translation().x()) * direction.x();
  }
  void AddScan(const Scan& scan) override {
    added.push_back(scan.local_pose);
    local_map_since.push_back(scan.local_map_since);
  }
  std::vector<Eigen::Vector2d> directions;
  std::vector<common::Rigid2d> added;
  std::vector<common::Time> local_map_since;
};

// Two parallel walls 2.4 m apart, far longer than the laser's reach.
std::vector<testing::Segment> Corridor() {
  return {{{-100., -1.2}, {100., -1.2}}, {{-100., 1.2}, {100., 1.2}}};
}

// In a corridor the laser fixes little along the walls: the refiner is
// asked along them and the scan is counted as refined, not as
// prediction-only; the refiner sees every matched scan. (The synthetic
// scans' hits repeat from scan to scan, which the grid cost sees as some
// curvature along the walls: a high degenerate_curvature makes every scan's
// weakest direction count as unconstrained.)
TEST(LocalTrajectoryBuilder2DTest, ARefinerFixesWhatTheLaserLeftOpen) {
  TruthRefiner refiner;
  const LocalTrajectoryBuilder2D::Statistics statistics = DriveThrough(
      Corridor(), {0., 0.3}, 4., &refiner, /*degenerate_curvature=*/1e9);
  EXPECT_EQ(refiner.added.size(), 80u);
  ASSERT_GT(refiner.directions.size(), 40u);
  for (const Eigen::Vector2d& direction : refiner.directions) {
    EXPECT_GT(std::abs(direction.x()), 0.99) << direction.transpose();
  }
  EXPECT_EQ(statistics.num_scans_refined,
            static_cast<int>(refiner.directions.size()));
  EXPECT_EQ(statistics.num_scans_prediction_only, 0);
  // The refined poses follow the truth along the corridor.
  EXPECT_NEAR(refiner.added.back().translation().x(), 0.5 * 79. / 20., 0.01);
}

// The refiner is told since when the active submaps hold the scans: from the
// first scan until the first submap is dropped, then from the first scan of
// the submap after it (a node every 0.2 m: 90 nodes, 36 s, later).
TEST(LocalTrajectoryBuilder2DTest,
     TheRefinerKnowsSinceWhenTheSubmapsHoldScans) {
  TruthRefiner refiner;
  DriveThrough(Corridor(), {0., 0.3}, 80., &refiner,
               /*degenerate_curvature=*/1e9);
  ASSERT_EQ(refiner.local_map_since.size(), 1600u);
  EXPECT_EQ(refiner.local_map_since.front(), common::Time::min());
  const common::Time start = common::TimeFromSeconds(1000.);
  EXPECT_EQ(refiner.local_map_since[1], start);
  for (size_t i = 1; i < refiner.local_map_since.size(); ++i) {
    EXPECT_GE(refiner.local_map_since[i], refiner.local_map_since[i - 1]);
  }
  const double last_since_s =
      common::ToSeconds(refiner.local_map_since.back()) - 1000.;
  EXPECT_NEAR(last_since_s, 36., 1.);
}

// A CARMEN-style scan (181 beams over the front 180 degrees) of 'world' from
// 'pose'.
sensor::LaserScan FrontScan(const std::vector<testing::Segment>& world,
                            const common::Rigid2d& pose, const double time_s) {
  constexpr int kNumBeams = 181;
  constexpr double kMaxRange = 50.;
  sensor::LaserScan scan;
  scan.time = common::TimeFromSeconds(time_s);
  scan.frame_id = "FLASER";
  for (int b = 0; b < kNumBeams; ++b) {
    const double angle = common::DegToRad(-90. + b);
    const double range = testing::RayCast(
        world, pose.translation(),
        pose.rotation() * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
    if (!(range < kMaxRange)) continue;
    scan.beams.push_back(sensor::LaserBeam{
        static_cast<float>(angle), static_cast<float>(range), 0.f, 0.f});
  }
  return scan;
}

// Local SLAM as carmen_flaser.lua sets it up sees a room, then a scan that
// overlaps hardly anything of it (the robot is inside a round hall: an arc
// fits a straight wall only where it touches it). Every pose scores low
// against the last scans; the wide search's best is noise and must not move
// the scan unless it scores at least min_search_score. (Here: 0.04 where the
// submap put it, the search's best 0.21, 2 m away.)
LocalTrajectoryBuilder2D::Statistics SeeARoomThenARoundHall(
    const double min_search_score) {
  proto::TrajectoryBuilderOptions options;
  testing::LoadShippedTable("carmen_flaser.lua", "options.trajectory_builder",
                            &options);
  options.mutable_scan_to_scans_matcher()->set_min_search_score(
      min_search_score);
  proto::SensorSetupOptions sensors;
  testing::LoadShippedTable("carmen_flaser.lua", "options.sensors", &sensors);
  LocalTrajectoryBuilder2D builder(options, sensors);
  const common::Rigid2d pose({2., 1.5}, 0.3);
  builder.AddLaserScan(FrontScan(testing::RoomWithLShapedObstacle(), pose, 0.));
  std::vector<testing::Segment> hall;
  constexpr int kNumSides = 360;
  constexpr double kHallRadius = 6.;
  for (int i = 0; i < kNumSides; ++i) {
    const auto corner = [&](int k) -> Eigen::Vector2d {
      const double angle = 2. * M_PI * k / kNumSides;
      return pose.translation() +
             kHallRadius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    };
    hall.push_back({corner(i), corner(i + 1)});
  }
  builder.AddLaserScan(FrontScan(hall, pose, 6.));
  return builder.statistics();
}

TEST(LocalTrajectoryBuilder2DTest, WideSearchNeedsMinSearchScore) {
  const LocalTrajectoryBuilder2D::Statistics without_floor =
      SeeARoomThenARoundHall(/*min_search_score=*/0.);
  EXPECT_EQ(without_floor.num_scan_to_scans_searches, 1);
  EXPECT_EQ(without_floor.num_scan_to_scans_corrections, 1);
  const LocalTrajectoryBuilder2D::Statistics with_floor =
      SeeARoomThenARoundHall(/*min_search_score=*/0.25);
  EXPECT_EQ(with_floor.num_scan_to_scans_searches, 1);
  EXPECT_EQ(with_floor.num_scan_to_scans_corrections, 0);
}

// A laser rolled 3 degrees down to its left, 0.27 m above the floor where the
// robot files say 0.40 m: the robot drives in a dip, the floor around lies
// 0.13 m higher than under it, above floor_margin. The plane meets that floor
// along a line 5.15 m to the left (0.27 / tan 3 degrees), parallel to the
// robot's path: it moves with the robot, yet each node sees it where the last
// ones did, so the static return filter confirms it. Scans of a 40 m x 20 m
// hall with a column, from a robot driving along +x at 0.5 m/s.
struct TiltedDrive {
  std::vector<common::Rigid2d> truth;
  std::vector<common::Rigid2d> estimates;
  int num_matched_on_floor_line = 0;  // by nodes after the first second
  LocalTrajectoryBuilder2D::Statistics statistics;
};

TiltedDrive DriveTiltedThroughAHall(const double floor_margin_per_meter) {
  proto::TrajectoryBuilderOptions options;
  testing::LoadShippedTable("sim_robot.lua", "options.trajectory_builder",
                            &options);
  options.mutable_imu_gravity()->set_floor_margin_per_meter(
      floor_margin_per_meter);
  options.mutable_pose_extrapolator()->set_use_imu_yaw_rate(false);
  proto::SensorSetupOptions sensors;
  testing::LoadShippedTable("sim_robot.lua", "options.sensors", &sensors);
  sensors.set_laser_height_above_floor(0.40);
  constexpr double kTrueHeight = 0.27;
  const Eigen::Matrix3d tilt =
      Eigen::AngleAxisd(common::DegToRad(-3.), Eigen::Vector3d::UnitX())
          .toRotationMatrix();
  std::vector<testing::Segment> hall =
      testing::RoomWithLShapedObstacle(40., 20.);
  hall.resize(4);  // the walls only
  for (const auto& [a, b] :
       std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>{
           {{9., 12.}, {9.5, 12.}},
           {{9.5, 12.}, {9.5, 12.5}},
           {{9.5, 12.5}, {9., 12.5}},
           {{9., 12.5}, {9., 12.}}}) {
    hall.push_back({a, b});
  }
  LocalTrajectoryBuilder2D builder(options, sensors);
  sensor::ImuData imu;
  imu.linear_acceleration = tilt.transpose() * Eigen::Vector3d(0., 0., 9.81);
  std::mt19937 random(42);
  std::normal_distribution<double> range_noise(0., 0.01);
  TiltedDrive drive;
  for (int i = 0; i < 60; ++i) {
    const double t = 1000. + 0.05 * i;
    for (int k = 0; k < 10; ++k) {
      imu.time = common::TimeFromSeconds(t - 0.05 + 0.005 * (k + 1));
      builder.AddImuData(imu);
    }
    const common::Rigid2d pose({5. + 0.5 * 0.05 * i, 10.}, 0.);
    sensor::LaserScan scan;
    scan.time = common::TimeFromSeconds(t);
    scan.frame_id = "laser";
    for (int b = 0; b < 1081; ++b) {
      const double angle = common::DegToRad(-135. + 0.25 * b);
      const Eigen::Vector3d direction =
          tilt * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.);
      const double horizontal = direction.head<2>().norm();
      double range = testing::RayCast(hall, pose.translation(),
                                      direction.head<2>() / horizontal) /
                     horizontal;
      if (direction.z() < 0.) {
        range = std::min(range, kTrueHeight / -direction.z());
      }
      range += range_noise(random);
      if (!(range < 30.)) continue;
      scan.beams.push_back(sensor::LaserBeam{
          static_cast<float>(angle), static_cast<float>(range), 0.f, 0.f});
    }
    const auto result = builder.AddLaserScan(scan);
    if (result == nullptr) continue;
    drive.truth.push_back(pose);
    drive.estimates.push_back(result->local_pose);
    if (i < 20 || result->insertion_result == nullptr) continue;
    // The floor line in the nodes' matching clouds (gravity-aligned laser
    // frame, the robot heading along +x, the line to its left).
    for (const Eigen::Vector3f& point :
         result->insertion_result->constant_data
             ->filtered_gravity_aligned_point_cloud) {
      if (std::abs(point.y() - 5.15f) < 0.3f && std::abs(point.x()) < 2.f) {
        ++drive.num_matched_on_floor_line;
      }
    }
  }
  drive.statistics = builder.statistics();
  return drive;
}

TEST(LocalTrajectoryBuilder2DTest,
     DoesNotMatchFloorReturnsAboveTheFloorMargin) {
  // Without the per-metre margin the floor line (0.13 m up) counts as a wall.
  EXPECT_GT(DriveTiltedThroughAHall(0.).num_matched_on_floor_line, 20);
  // With it (0.13 < 0.10 + 0.01 * 5.15) the line is low, and nothing seen
  // higher stands there: not matched.
  const TiltedDrive drive = DriveTiltedThroughAHall(0.01);
  EXPECT_EQ(drive.num_matched_on_floor_line, 0);
  EXPECT_GT(drive.statistics.num_low_returns_off_structures, 40 * 30);
  // The robot is tracked: 1.5 m of travel to within 5 cm.
  ASSERT_FALSE(drive.estimates.empty());
  const Eigen::Vector2d travelled = drive.estimates.back().translation() -
                                    drive.estimates.front().translation();
  const Eigen::Vector2d true_travel =
      drive.truth.back().translation() - drive.truth.front().translation();
  EXPECT_NEAR(travelled.x(), true_travel.x(), 0.05);
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
