#include "sensor/simulation/trajectory.h"

#include "common/math.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {
namespace {

proto::SimTrajectoryOptions Square() {
  proto::SimTrajectoryOptions options;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{
           {0., 0.}, {10., 0.}, {10., 6.}, {0., 6.}, {0., 0.}}) {
    auto* waypoint = options.add_waypoints();
    waypoint->set_x(x);
    waypoint->set_y(y);
  }
  options.set_corner_radius(1.);
  options.set_min_speed(0.3);
  options.set_max_speed(0.8);
  options.set_max_lateral_acceleration(0.2);
  options.set_max_acceleration(0.3);
  options.set_initial_standstill_s(1.);
  return options;
}

proto::SimFloorOptions SlopedFloor() {
  proto::SimFloorOptions floor;
  auto* undulation = floor.add_undulations();
  undulation->set_amplitude(0.15);
  undulation->set_wavelength(20.);
  undulation->set_direction_degrees(30.);
  return floor;
}

TEST(TrajectoryTest, SmoothWithinTheSpeedLimits) {
  const Floor floor(SlopedFloor());
  const auto trajectory = Trajectory::Create(Square(), &floor, 0.4);
  ASSERT_TRUE(trajectory.ok()) << trajectory.status();
  // Corners of radius 1 m shorten each of the 3 turns by (2 - pi / 2) m.
  EXPECT_NEAR(trajectory->length(), 32. - 3. * (2. - common::kPi / 2.), 1e-9);
  EXPECT_GT(trajectory->duration(), 1. + trajectory->length() / 0.8);
  double max_speed = 0.;
  Eigen::Vector2d previous = trajectory->PlanarAt(0.).position;
  double max_tilt = 0.;
  const double dt = 0.01;
  for (double t = dt; t < trajectory->duration(); t += dt) {
    const Trajectory::PlanarState state = trajectory->PlanarAt(t);
    // Positions change continuously at the speed the profile says.
    EXPECT_NEAR((state.position - previous).norm() / dt, state.speed, 0.02)
        << t;
    previous = state.position;
    max_speed = std::max(max_speed, state.speed);
    EXPECT_LE(state.speed, 0.8 + 1e-9);
    EXPECT_LE(state.speed * state.speed * std::abs(state.curvature),
              0.2 + 1e-6);
    const common::Rigid3d pose = trajectory->WorldFromLaser(t);
    const Eigen::Vector3d z = pose.rotation() * Eigen::Vector3d::UnitZ();
    max_tilt = std::max(max_tilt, std::acos(z.z()));
    // The laser is 0.40 m above the floor under it.
    EXPECT_NEAR(pose.translation().z(),
                floor.Height(state.position) + 0.4 * z.z(), 0.01);
  }
  EXPECT_NEAR(max_speed, 0.8, 1e-6);
  // Slope 2 pi 0.15 / 20 = 2.7 degrees.
  EXPECT_GT(common::RadToDeg(max_tilt), 2.);
  EXPECT_LT(common::RadToDeg(max_tilt), 2.8);
  // Standing still at the start and after the end.
  EXPECT_EQ(trajectory->PlanarAt(0.5).speed, 0.);
  EXPECT_NEAR(trajectory->PlanarAt(trajectory->duration() + 5.).position.norm(),
              0., 1e-9);
}

TEST(TrajectoryTest, RejectsReversalsAndDuplicates) {
  const Floor floor(proto::SimFloorOptions{});
  proto::SimTrajectoryOptions back = Square();
  back.clear_waypoints();
  for (double x : {0., 5., 0.}) {
    auto* w = back.add_waypoints();
    w->set_x(x);
    w->set_y(0.);
  }
  EXPECT_FALSE(Trajectory::Create(back, &floor, 0.4).ok());
  proto::SimTrajectoryOptions twice = Square();
  *twice.add_waypoints() = twice.waypoints(4);
  const auto status = Trajectory::Create(twice, &floor, 0.4).status();
  EXPECT_NE(status.message().find("coincide"), std::string::npos) << status;
}

TEST(TrajectoryTest, StartsAtTheGivenWaypoint) {
  const Floor floor(SlopedFloor());
  proto::SimTrajectoryOptions options = Square();
  options.set_start_waypoint(2);
  const auto trajectory = Trajectory::Create(options, &floor, 0.4);
  ASSERT_TRUE(trajectory.ok()) << trajectory.status();
  // From (10, 6) west to (0, 6), then south to (0, 0): one corner.
  EXPECT_NEAR(trajectory->length(), 16. - (2. - common::kPi / 2.), 1e-9);
  const Trajectory::PlanarState start = trajectory->PlanarAt(0.);
  EXPECT_NEAR(start.position.x(), 10., 1e-9);
  EXPECT_NEAR(start.position.y(), 6., 1e-9);
  EXPECT_NEAR(std::abs(start.heading), common::kPi, 1e-9);
  options.set_start_waypoint(4);  // only one waypoint would remain
  const auto refused = Trajectory::Create(options, &floor, 0.4);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("trajectory.start_waypoint"),
            std::string::npos);
}

}  // namespace
}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam
