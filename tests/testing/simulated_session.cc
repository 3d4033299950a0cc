#include "tests/testing/simulated_session.h"

#include "gtest/gtest.h"
#include "tests/testing/run_program.h"

namespace thermal_slam {
namespace testing {

std::string SimulateAndMap(const std::string& scenario, int seed,
                           double hours_since_pour) {
  const std::string name = "monitor_" + scenario + "_" + std::to_string(seed);
  const std::string data = MakeTemporaryDirectory(name + "_sim");
  const std::string out = MakeTemporaryDirectory(name + "_out");
  auto result = RunThermalSlam(
      "simulate --scenario=" + scenario + " --seed=" + std::to_string(seed) +
      " --duration_s=15 --hours_since_pour=" +
      std::to_string(hours_since_pour) + " --output_dir=" + data);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  result = RunThermalSlam(
      "run --configuration_basename=sim_robot.lua --input=" + data + "/" +
      scenario + ".bag --output_dir=" + out +
      " --hours_since_pour=" + std::to_string(hours_since_pour));
  EXPECT_EQ(result.exit_code, 0) << result.output;
  return out + "/state.pbstream";
}

}  // namespace testing
}  // namespace thermal_slam
