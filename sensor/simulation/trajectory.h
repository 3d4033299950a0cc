#ifndef THERMAL_SLAM_SENSOR_SIMULATION_TRAJECTORY_H_
#define THERMAL_SLAM_SENSOR_SIMULATION_TRAJECTORY_H_

#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "common/rigid_transform.h"
#include "proto/simulation_options.pb.h"
#include "sensor/simulation/floor.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {

// The robot's motion: a planar path of straight lines joined by circular arcs
// through the waypoints, driven with a speed profile that respects the speed,
// lateral and longitudinal acceleration limits (forward/backward passes over
// v^2, so acceleration is piecewise constant along the path). The robot's z
// axis follows the floor normal, so floor slopes give it roll and pitch.
class Trajectory {
 public:
  // InvalidArgument for coinciding waypoints or a path that reverses.
  static absl::StatusOr<Trajectory> Create(
      const proto::SimTrajectoryOptions& options, const Floor* floor,
      double laser_height_above_floor);

  struct PlanarState {
    Eigen::Vector2d position;
    double heading;  // radians
    double speed;    // m/s along the path
    double curvature;
  };
  // The state 't' seconds after the start of the run (standing still during
  // the initial standstill and after the end of the path).
  PlanarState PlanarAt(double t) const;

  // Pose of the laser frame in the world 't' seconds after the start.
  common::Rigid3d WorldFromLaser(double t) const;

  double length() const { return length_; }
  // Standstill plus the time to drive the whole path.
  double duration() const;

 private:
  struct Element {
    Eigen::Vector2d start;
    double heading;
    double curvature;  // 0 for a line
    double s_begin;
    double length;
  };
  Trajectory() = default;
  // Position, heading and curvature at arc length s.
  void Evaluate(double s, Eigen::Vector2d* position, double* heading,
                double* curvature) const;
  double ArcLengthAt(double motion_time, double* speed) const;

  const Floor* floor_ = nullptr;
  double laser_height_ = 0.;
  double standstill_ = 0.;
  std::vector<Element> elements_;
  double length_ = 0.;
  // The speed profile on a uniform grid of arc length.
  double profile_step_ = 0.;
  std::vector<double> profile_speed_;
  std::vector<double> profile_time_;  // time since motion began
};

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_SIMULATION_TRAJECTORY_H_
