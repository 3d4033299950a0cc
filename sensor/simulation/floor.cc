#include "sensor/simulation/floor.h"

#include <algorithm>
#include <cmath>

#include "common/math.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {
namespace {

// Coarse step of the ray march (m) relative to the shortest wavelength, and
// the bisection steps that refine a crossing to well below a millimetre.
constexpr double kStepsPerWavelength = 40.;
constexpr int kBisectionSteps = 30;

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
  double shortest_wavelength = 1e300;
  for (const Undulation& u : undulations_) {
    shortest_wavelength =
        std::min(shortest_wavelength, 2. * common::kPi / u.wavenumber);
  }
  const double step = shortest_wavelength / kStepsPerWavelength;
  double t0 = t_begin;
  double g0 = above(t0);
  if (g0 <= 0.)
    return t_begin > 0. ? std::optional<double>(t_begin) : std::nullopt;
  while (t0 < t_end) {
    const double t1 = std::min(t_end, t0 + step);
    const double g1 = above(t1);
    if (g1 <= 0.) {
      double lo = t0, hi = t1;
      for (int i = 0; i < kBisectionSteps; ++i) {
        const double mid = 0.5 * (lo + hi);
        (above(mid) > 0. ? lo : hi) = mid;
      }
      return hi;
    }
    t0 = t1;
  }
  return std::nullopt;
}

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam
