#include "tests/testing/simulated_run.h"

#include <fstream>

#include "io/tum_trajectory.h"
#include "thermal_slam/evaluation/trajectory_metrics.h"

namespace thermal_slam {
namespace testing {

SimulatedRun SimulateAndRun(const std::string& scenario,
                            const std::string& name,
                            const std::string& duration_s,
                            const std::string& overrides) {
  SimulatedRun run;
  run.data = MakeTemporaryDirectory(name + "_sim");
  run.out = MakeTemporaryDirectory(name + "_out");
  run.result = RunThermalSlam("simulate --scenario=" + scenario +
                              " --seed=2 --duration_s=" + duration_s +
                              " --output_dir=" + run.data);
  if (run.result.exit_code != 0) return run;
  const std::string config = MakeTemporaryDirectory(name + "_config");
  {
    std::ofstream file(config + "/robot.lua");
    file << "include \"sim_robot.lua\"\n" << overrides << "return options\n";
  }
  run.result = RunThermalSlam(
      "run --configuration_directory=" + config +
      " --configuration_basename=robot.lua --progress=false --input=" +
      run.data + "/" + scenario + ".bag --output_dir=" + run.out);
  return run;
}

double AteRmse(const SimulatedRun& run) {
  const auto estimate = io::ReadTumTrajectory(run.out + "/trajectory.tum");
  const auto ground_truth =
      io::ReadTumTrajectory(run.data + "/ground_truth.tum");
  if (!estimate.ok() || !ground_truth.ok()) return -1.;
  const auto ate = evaluation::ComputeAbsoluteTrajectoryError(
      *estimate, *ground_truth, /*max_interpolation_gap_s=*/0.1);
  return ate.ok() ? ate->translation.rmse : -1.;
}

}  // namespace testing
}  // namespace thermal_slam
