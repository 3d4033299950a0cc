#ifndef THERMAL_SLAM_TESTS_TESTING_TRAJECTORY_COMPARISON_H_
#define THERMAL_SLAM_TESTS_TESTING_TRAJECTORY_COMPARISON_H_

#include <string>

namespace thermal_slam {
namespace testing {

// The largest distance (m) between the positions of two TUM files that must
// have the same stamps, pose by pose. A GoogleTest failure (and infinity) if
// a file cannot be read or the stamps differ.
double MaxPositionDistance(const std::string& tum_a, const std::string& tum_b);

}  // namespace testing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_TESTS_TESTING_TRAJECTORY_COMPARISON_H_
