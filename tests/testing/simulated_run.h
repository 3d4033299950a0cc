#ifndef THERMAL_SLAM_TESTS_TESTING_SIMULATED_RUN_H_
#define THERMAL_SLAM_TESTS_TESTING_SIMULATED_RUN_H_

#include <string>

#include "tests/testing/run_program.h"

namespace thermal_slam {
namespace testing {

// A `thermal_slam simulate` followed by `thermal_slam run`.
struct SimulatedRun {
  ProgramResult result;  // of the last command run
  std::string data;      // the simulated site
  std::string out;       // run's outputs
};

// Simulates 'scenario' (seed 2, 'duration_s') and runs it with sim_robot.lua
// plus 'overrides' (Lua lines); 'name' names the temporary directories.
SimulatedRun SimulateAndRun(
    const std::string& scenario, const std::string& name,
    const std::string& duration_s = "30",
    const std::string& overrides = "options.thermal.enabled = false\n");

// ATE RMSE (m) of the run's trajectory.tum against the simulator's truth; -1
// if either cannot be read.
double AteRmse(const SimulatedRun& run);

}  // namespace testing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_TESTS_TESTING_SIMULATED_RUN_H_
