#ifndef THERMAL_SLAM_COMMON_VERSION_H_
#define THERMAL_SLAM_COMMON_VERSION_H_

namespace thermal_slam {
namespace common {

// The software version (semantic versioning). The packaging reads this line
// from CMake with a regular expression: keep it on one line in this form.
inline constexpr char kThermalSlamVersion[] = "0.2.0";

}  // namespace common
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_COMMON_VERSION_H_
