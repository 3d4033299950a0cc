#include "sensor/simulation/floor.h"

#include <algorithm>
#include <cmath>

#include "common/math.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {
namespace {

// Smallest step of the ray march (m): finer than any floor undulation's
// detail, so it only ends grazing approaches without a crossing.
constexpr double kMinStep = 0.01;
// A crossing is located to within this (m) by at most this many refinements.
constexpr double kTolerance = 1e-7;
constexpr int kRefinementSteps = 60;

}  // namespace

Floor::Floor(const proto::SimFloorOptions& options)
    : nominal_height_(options.height()) {
  double total_amplitude = 0.;
  for (const auto& undulation : options.undulations()) {
    const double angle = common::DegToRad(undulation.direction_degrees());
    undulations_.push_back({undulation.amplitude(),
                            2. * common::kPi / undulation.wavelength(),
                            Eigen::Vector2d(std::cos(angle), std::sin(angle)),
                            common::DegToRad(undulation.phase_degrees())});
    total_amplitude += std::abs(undulation.amplitude());
  }
  min_height_ = nominal_height_ - total_amplitude;
  max_height_ = nominal_height_ + total_amplitude;
}

double Floor::Height(const Eigen::Vector2d& xy) const {
  double height = nominal_height_;
  for (const Undulation& u : undulations_) {
    height +=
        u.amplitude * std::sin(u.wavenumber * u.direction.dot(xy) + u.phase);
  }
  return height;
}

Eigen::Vector3d Floor::Normal(const Eigen::Vector2d& xy) const {
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
  for (const Undulation& u : undulations_) {
    gradient += u.amplitude * u.wavenumber *
                std::cos(u.wavenumber * u.direction.dot(xy) + u.phase) *
                u.direction;
  }
  return Eigen::Vector3d(-gradient.x(), -gradient.y(), 1.).normalized();
}

std::optional<double> Floor::Intersect(const Eigen::Vector3d& origin,
                                       const Eigen::Vector3d& direction,
                                       double max_distance) const {
  // Only the stretch of the ray between the floor's lowest and highest points
  // can cross it.
  double t_begin = 0.;
  double t_end = max_distance;
  if (direction.z() < 0.) {
    t_begin = std::max(0., (max_height_ - origin.z()) / direction.z());
    t_end = std::min(t_end, (min_height_ - origin.z()) / direction.z());
  } else if (origin.z() > max_height_) {
    return std::nullopt;
  } else if (direction.z() > 0.) {
    t_end = std::min(t_end, (max_height_ - origin.z()) / direction.z());
  }
  if (t_begin > t_end) return std::nullopt;
  const auto above = [&](double t) {
    const Eigen::Vector3d p = origin + t * direction;
    return p.z() - Height(p.head<2>());
  };
  if (undulations_.empty()) {
    // A flat floor: the crossing is where z reaches the nominal height.
    if (direction.z() >= 0.) return std::nullopt;
    const double t = (nominal_height_ - origin.z()) / direction.z();
    if (t <= 0. || t > max_distance) return std::nullopt;
    return t;
  }
  // Sphere tracing: the height of the ray above the floor, g(t), changes no
  // faster than lipschitz, so a step of g / lipschitz never jumps over a
  // crossing. Once a step lands below the floor, regula falsi (Illinois
  // variant) refines the bracket.
  double max_gradient = 0.;
  for (const Undulation& u : undulations_) {
    max_gradient += std::abs(u.amplitude) * u.wavenumber;
  }
  const double lipschitz =
      std::abs(direction.z()) + max_gradient * direction.head<2>().norm();
  double t0 = t_begin;
  double g0 = above(t0);
  if (g0 <= 0.) {
    return t_begin > 0. ? std::optional<double>(t_begin) : std::nullopt;
  }
  while (t0 < t_end) {
    const double t1 = std::min(t_end, t0 + std::max(g0 / lipschitz, kMinStep));
    const double g1 = above(t1);
    if (g1 <= 0.) {
      double lo = t0, g_lo = g0, hi = t1, g_hi = g1;
      int side = 0;
      for (int i = 0; i < kRefinementSteps && hi - lo > kTolerance; ++i) {
        const double t = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
        const double g = above(t);
        if (g > 0.) {
          lo = t;
          g_lo = g;
          if (side == 1) g_hi *= 0.5;
          side = 1;
        } else {
          hi = t;
          g_hi = g;
          if (side == -1) g_lo *= 0.5;
          side = -1;
        }
        if (std::abs(g) < kTolerance) return t;
      }
      return hi;
    }
    t0 = t1;
    g0 = g1;
  }
  return std::nullopt;
}

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam
