#ifndef THERMAL_SLAM_THERMAL_SLAM_APP_SIMULATE_COMMAND_H_
#define THERMAL_SLAM_THERMAL_SLAM_APP_SIMULATE_COMMAND_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "proto/simulation_options.pb.h"

namespace thermal_slam {
namespace app {

// The container of the simulated recording: a ROS 1 bag (NAME.bag), an MCAP
// file of ROS 2 messages with zstd chunks (NAME.mcap) or a rosbag2 bag folder
// with one SQLite file (NAME/NAME_0.db3 + NAME/metadata.yaml). The same
// messages at the same stamps in each.
enum class SimulationFormat { kRos1, kMcap, kDb3 };

// "ros1", "mcap", "db3"; InvalidArgument naming them otherwise.
absl::StatusOr<SimulationFormat> ParseSimulationFormat(const std::string& name);

struct SimulationSummary {
  std::string bag_path;  // the .bag, the .mcap or the rosbag2 folder
  std::string ground_truth_path;
  std::string wall_truth_path;
  int64_t laser_scans = 0;
  int64_t imu_readings = 0;
  int64_t thermal_images = 0;
  int64_t ground_truth_poses = 0;
  int64_t wall_truth_points = 0;
  double duration_s = 0.;
  double path_length_m = 0.;
  double path_duration_s = 0.;  // standstill plus driving the whole path
  double wall_time_s = 0.;
};

// Runs a scenario and writes the recording (DIR/NAME.bag by default),
// DIR/ground_truth.tum, DIR/wall_truth.ply (x, y, z, temperature, age_hours
// of the concrete) and DIR/scenario.pbtxt (the resolved options, text proto),
// casting rays on 'num_threads' worker threads.
absl::StatusOr<SimulationSummary> Simulate(
    const proto::SimulationOptions& options, uint64_t seed,
    const std::string& output_dir, int num_threads,
    SimulationFormat format = SimulationFormat::kRos1);

// `thermal_slam simulate --scenario=NAME --seed=N --output_dir=DIR
// [--duration_s=S] [--hours_since_pour=H]`.
int RunSimulateCommand(const std::vector<std::string>& arguments);

}  // namespace app
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_APP_SIMULATE_COMMAND_H_
