#ifndef THERMAL_SLAM_COMMON_MATH_H_
#define THERMAL_SLAM_COMMON_MATH_H_

#include <cmath>

#include "Eigen/Core"

namespace thermal_slam {
namespace common {

constexpr double kPi = 3.14159265358979323846;

template <typename T>
constexpr T Pow2(T a) {
  return a * a;
}

constexpr double DegToRad(double deg) { return kPi * deg / 180.; }
constexpr double RadToDeg(double rad) { return 180. * rad / kPi; }

// Brings 'angle' into the range [-pi, pi]. Works for Ceres Jets too.
template <typename T>
T NormalizeAngleDifference(T angle) {
  using std::atan2;
  using std::cos;
  using std::sin;
  return atan2(sin(angle), cos(angle));
}

// Clamps 'value' to [min, max].
template <typename T>
T Clamp(const T value, const T min, const T max) {
  if (value > max) return max;
  if (value < min) return min;
  return value;
}

}  // namespace common
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_COMMON_MATH_H_
