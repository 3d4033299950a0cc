#include "sensor/simulation/trajectory.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_format.h"
#include "common/math.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {
namespace {

// Arc-length step of the speed profile (m).
constexpr double kProfileStep = 0.02;
// A turn sharper than this (radians from straight on) is a reversal that no
// arc can round.
constexpr double kMaxTurnAngle = common::DegToRad(175.);

}  // namespace

absl::StatusOr<Trajectory> Trajectory::Create(
    const proto::SimTrajectoryOptions& options, const Floor* floor,
    double laser_height_above_floor) {
  if (options.start_waypoint() < 0 ||
      options.start_waypoint() > options.waypoints_size() - 2) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "trajectory.start_waypoint: expected 0 to %d (two waypoints must "
        "remain), got %d",
        std::max(0, options.waypoints_size() - 2), options.start_waypoint()));
  }
  std::vector<Eigen::Vector2d> points;
  for (int i = options.start_waypoint(); i < options.waypoints_size(); ++i) {
    points.emplace_back(options.waypoints(i).x(), options.waypoints(i).y());
  }
  const int n = static_cast<int>(points.size());
  if (n < 2) {
    return absl::InvalidArgumentError("trajectory.waypoints: need >= 2 points");
  }
  std::vector<Eigen::Vector2d> directions;
  std::vector<double> lengths;
  for (int i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d delta = points[i + 1] - points[i];
    if (delta.norm() < 1e-6) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "trajectory.waypoints[%d] and [%d] coincide at (%g, %g)", i + 1,
          i + 2, points[i].x(), points[i].y()));
    }
    directions.push_back(delta.normalized());
    lengths.push_back(delta.norm());
  }
  // Signed turn angles and tangent lengths of the arcs at interior waypoints.
  std::vector<double> turn(n, 0.), tangent(n, 0.), radius(n, 0.);
  for (int i = 1; i + 1 < n; ++i) {
    const Eigen::Vector2d& a = directions[i - 1];
    const Eigen::Vector2d& b = directions[i];
    turn[i] = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    if (std::abs(turn[i]) > kMaxTurnAngle) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "trajectory.waypoints[%d] at (%g, %g): the path turns back by %.1f "
          "degrees; add waypoints that round the turn",
          i + 1, points[i].x(), points[i].y(),
          common::RadToDeg(std::abs(turn[i]))));
    }
    if (std::abs(turn[i]) < 1e-9 || options.corner_radius() <= 0.) {
      turn[i] = 0.;
      continue;
    }
    const double half_tan = std::tan(0.5 * std::abs(turn[i]));
    tangent[i] = std::min(options.corner_radius() * half_tan,
                          0.5 * std::min(lengths[i - 1], lengths[i]));
    radius[i] = tangent[i] / half_tan;
  }
  Trajectory trajectory;
  trajectory.floor_ = floor;
  trajectory.laser_height_ = laser_height_above_floor;
  trajectory.standstill_ = options.initial_standstill_s();
  double s = 0.;
  for (int i = 0; i + 1 < n; ++i) {
    const double heading = std::atan2(directions[i].y(), directions[i].x());
    const double line = lengths[i] - tangent[i] - tangent[i + 1];
    if (line > 0.) {
      trajectory.elements_.push_back(
          {points[i] + tangent[i] * directions[i], heading, 0., s, line});
      s += line;
    }
    if (turn[i + 1] != 0.) {
      const double arc = radius[i + 1] * std::abs(turn[i + 1]);
      trajectory.elements_.push_back(
          {points[i + 1] - tangent[i + 1] * directions[i], heading,
           (turn[i + 1] > 0. ? 1. : -1.) / radius[i + 1], s, arc});
      s += arc;
    }
  }
  trajectory.length_ = s;

  // Speed limits on a grid, then the acceleration limit forwards and
  // backwards (v_{i+1}^2 <= v_i^2 + 2 a ds), starting and ending at rest.
  const int samples =
      std::max(2, static_cast<int>(std::ceil(s / kProfileStep)) + 1);
  trajectory.profile_step_ = s / (samples - 1);
  std::vector<double>& v = trajectory.profile_speed_;
  v.resize(samples);
  for (int i = 0; i < samples; ++i) {
    Eigen::Vector2d position;
    double heading, curvature;
    trajectory.Evaluate(i * trajectory.profile_step_, &position, &heading,
                        &curvature);
    double limit = options.max_speed();
    if (curvature != 0.) {
      limit = common::Clamp(
          std::sqrt(options.max_lateral_acceleration() / std::abs(curvature)),
          options.min_speed(), options.max_speed());
    }
    v[i] = limit;
  }
  // The speed between two grid points lies between theirs: each point takes
  // the lower limit of its neighbours too, so no arc is entered too fast.
  const std::vector<double> limits = v;
  for (int i = 0; i < samples; ++i) {
    if (i > 0) v[i] = std::min(v[i], limits[i - 1]);
    if (i + 1 < samples) v[i] = std::min(v[i], limits[i + 1]);
  }
  const double two_a_ds =
      2. * options.max_acceleration() * trajectory.profile_step_;
  v.front() = 0.;
  v.back() = 0.;
  for (int i = 1; i < samples; ++i) {
    v[i] = std::min(v[i], std::sqrt(v[i - 1] * v[i - 1] + two_a_ds));
  }
  for (int i = samples - 2; i >= 0; --i) {
    v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + two_a_ds));
  }
  // Constant acceleration within a step: ds = (v_i + v_{i+1}) / 2 * dt.
  std::vector<double>& t = trajectory.profile_time_;
  t.assign(samples, 0.);
  for (int i = 1; i < samples; ++i) {
    t[i] = t[i - 1] + 2. * trajectory.profile_step_ / (v[i - 1] + v[i]);
  }
  return trajectory;
}

void Trajectory::Evaluate(double s, Eigen::Vector2d* position, double* heading,
                          double* curvature) const {
  s = common::Clamp(s, 0., length_);
  auto it = std::upper_bound(
      elements_.begin(), elements_.end(), s,
      [](double value, const Element& e) { return value < e.s_begin; });
  const Element& e = *(it == elements_.begin() ? it : it - 1);
  const double ds = std::min(s - e.s_begin, e.length);
  *curvature = e.curvature;
  if (e.curvature == 0.) {
    *heading = e.heading;
    *position = e.start +
                ds * Eigen::Vector2d(std::cos(e.heading), std::sin(e.heading));
    return;
  }
  const double k = e.curvature;
  *heading = e.heading + k * ds;
  *position = e.start +
              Eigen::Vector2d((std::sin(*heading) - std::sin(e.heading)) / k,
                              -(std::cos(*heading) - std::cos(e.heading)) / k);
}

double Trajectory::ArcLengthAt(double motion_time, double* speed) const {
  if (motion_time <= 0.) {
    *speed = 0.;
    return 0.;
  }
  if (motion_time >= profile_time_.back()) {
    *speed = 0.;
    return length_;
  }
  const size_t i = std::upper_bound(profile_time_.begin(), profile_time_.end(),
                                    motion_time) -
                   profile_time_.begin() - 1;
  const double v0 = profile_speed_[i];
  const double v1 = profile_speed_[i + 1];
  const double acceleration = (v1 * v1 - v0 * v0) / (2. * profile_step_);
  const double tau = motion_time - profile_time_[i];
  *speed = v0 + acceleration * tau;
  return i * profile_step_ + v0 * tau + 0.5 * acceleration * tau * tau;
}

double Trajectory::duration() const {
  return standstill_ + profile_time_.back();
}

Trajectory::PlanarState Trajectory::PlanarAt(double t) const {
  PlanarState state;
  const double s = ArcLengthAt(t - standstill_, &state.speed);
  Evaluate(s, &state.position, &state.heading, &state.curvature);
  return state;
}

common::Rigid3d Trajectory::WorldFromLaser(double t) const {
  const PlanarState state = PlanarAt(t);
  const Eigen::Vector3d up = floor_->Normal(state.position);
  const Eigen::Vector3d heading(std::cos(state.heading),
                                std::sin(state.heading), 0.);
  const Eigen::Vector3d x_axis = (heading - heading.dot(up) * up).normalized();
  const Eigen::Vector3d y_axis = up.cross(x_axis);
  Eigen::Matrix3d rotation;
  rotation << x_axis, y_axis, up;
  const Eigen::Vector3d on_floor(state.position.x(), state.position.y(),
                                 floor_->Height(state.position));
  return common::Rigid3d(on_floor + laser_height_ * up,
                         Eigen::Quaterniond(rotation).normalized());
}

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam
