#ifndef THERMAL_SLAM_TESTS_TESTING_SIMULATED_SESSION_H_
#define THERMAL_SLAM_TESTS_TESTING_SIMULATED_SESSION_H_

#include <string>

namespace thermal_slam {
namespace testing {

// Simulates 15 s of 'scenario' with 'seed' and maps it with the program (a
// short curing-monitor session); returns the state file. Failures of the
// program are test failures (EXPECT).
std::string SimulateAndMap(const std::string& scenario, int seed,
                           double hours_since_pour);

}  // namespace testing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_TESTS_TESTING_SIMULATED_SESSION_H_
