#include <iostream>

#include "absl/strings/str_format.h"
#include "gflags/gflags.h"
#include "thermal_slam/app/calibrate_camera_command.h"
#include "thermal_slam/app/command.h"
#include "thermal_slam/app/config_command.h"
#include "thermal_slam/app/evaluate_command.h"
#include "thermal_slam/app/evaluate_thermal_command.h"
#include "thermal_slam/app/export_command.h"
#include "thermal_slam/app/info_command.h"
#include "thermal_slam/app/monitor_command.h"
#include "thermal_slam/app/run_command.h"
#include "thermal_slam/app/simulate_command.h"

namespace thermal_slam {
namespace app {

const std::vector<Command>& AllCommands() {
  static const auto* commands = new std::vector<Command>{
      {"help",
       "List the commands, or show one command's flags: help [COMMAND].",
       "thermal_slam help [COMMAND]",
       {},
       nullptr},
      {"config",
       "Resolve a robot's Lua configuration and print it (exit 1 on any "
       "error).",
       "thermal_slam config [--configuration_directory=DIR] "
       "--configuration_basename=ROBOT.lua [--as_lua]",
       {"configuration_directory", "configuration_basename", "as_lua"},
       &RunConfigCommand},
      {"simulate",
       "Simulate a construction-site scenario: a recording (ROS 1 bag, MCAP "
       "or rosbag2), its ground truth trajectory and the true wall "
       "temperatures.",
       "thermal_slam simulate --scenario=NAME --seed=N --output_dir=DIR "
       "[--format=ros1|mcap|db3] [--duration_s=S] [--hours_since_pour=H] "
       "[--start_waypoint=K] [--configuration_directory=DIR]",
       {"scenario", "seed", "output_dir", "format", "duration_s",
        "hours_since_pour", "start_waypoint", "simulation_threads",
        "configuration_directory"},
       &RunSimulateCommand},
      {"run",
       "Run SLAM over recorded inputs; writes state.pbstream, trajectory.tum "
       "and map.png/pgm/yaml (--load_state continues a saved map).",
       "thermal_slam run [--configuration_directory=DIR] "
       "--configuration_basename=ROBOT.lua --input=FILE [--input=FILE2 ...] "
       "--output_dir=OUT [--load_state=FILE [--localize_only]] "
       "[--site_name=NAME] [--hours_since_pour=H] [--allow_missing_thermal] "
       "[--reference_temperatures=FILE.csv [--reference_max_distance=M] "
       "[--reference_stddev=C]]",
       {"configuration_directory", "configuration_basename", "input",
        "output_dir", "progress", "load_state", "localize_only", "site_name",
        "hours_since_pour", "allow_missing_thermal", "reference_temperatures",
        "reference_max_distance", "reference_stddev"},
       &RunRunCommand},
      {"export",
       "Write the outputs `run` wrote (trajectory, maps, thermal map) from a "
       "state file, byte for byte.",
       "thermal_slam export --state=FILE --output_dir=DIR [--format=mcap] "
       "[--reference_temperatures=FILE.csv [--reference_max_distance=M] "
       "[--reference_stddev=C]] "
       "(mcap: also DIR/outputs.mcap with /trajectory, /map, /thermal_map as "
       "ROS 2 messages)",
       {"state", "output_dir", "format", "reference_temperatures",
        "reference_max_distance", "reference_stddev"},
       &RunExportCommand},
      {"info",
       "Summarise a state file: versions, session, trajectories, "
       "constraints, thermal data (exit 1 if it is damaged).",
       "thermal_slam info --state=FILE",
       {"state"},
       &RunInfoCommand},
      {"calibrate_camera",
       "Estimate the thermal camera's extrinsic and time offset from an "
       "ordinary recording (SLAM, then cross-view thermal consistency and "
       "wall edges); writes a Lua file the robot file includes.",
       "thermal_slam calibrate_camera [--configuration_directory=DIR] "
       "--configuration_basename=ROBOT.lua --input=BAG --output=FILE.lua "
       "[--state=OUT/state.pbstream] [--max_rotation_error_degrees=D] "
       "[--max_translation_error=M] [--max_time_offset_error=S]",
       {"configuration_directory", "configuration_basename", "input", "output",
        "state", "progress", "max_rotation_error_degrees",
        "max_translation_error", "max_time_offset_error", "calibration_images",
        "calibration_threads", "slam_output_dir"},
       &RunCalibrateCameraCommand},
      {"evaluate",
       "Accuracy of a TUM trajectory: ATE against ground truth, relations "
       "metric.",
       "thermal_slam evaluate relations --estimate=OUT/trajectory.tum "
       "--relations=FILE.relations | thermal_slam evaluate ate "
       "--estimate=OUT/trajectory.tum --ground_truth=GT.tum (older form: "
       "--trajectory=FILE with either or both)",
       {"estimate", "trajectory", "ground_truth", "relations",
        "max_time_difference_s", "max_interpolation_gap_s"},
       &RunEvaluateCommand},
      {"evaluate_thermal",
       "Accuracy of a thermal map against the true wall temperatures of a "
       "simulated run: error, coverage, points off the walls.",
       "thermal_slam evaluate_thermal --thermal_map=OUT/thermal_map.ply "
       "--wall_truth=DIR/wall_truth.ply [--trajectory=OUT/trajectory.tum "
       "--ground_truth=DIR/ground_truth.tum] [--scenario=NAME]",
       {"thermal_map", "wall_truth", "thermal_max_distance", "trajectory",
        "ground_truth", "max_interpolation_gap_s", "scenario",
        "configuration_directory"},
       &RunEvaluateThermalCommand},
      {"monitor",
       "Curing monitor: add a session's state file to a site database "
       "(registered to the site), print the site's status, or write the "
       "curing report.",
       "thermal_slam monitor add --site=SITE_DB --state=FILE "
       "[--time=ISO8601] [--reference_temperatures=PROBES.csv "
       "[--reference_max_distance=M] [--reference_stddev=C]] | monitor status "
       "--site=SITE_DB | "
       "monitor report "
       "--site=SITE_DB --output_dir=DIR [--pdf] [--forecast_csv=FILE] "
       "[--configuration_directory=DIR] "
       "[--configuration_basename=monitor.lua]",
       {"site", "state", "time", "reference_temperatures",
        "reference_max_distance", "reference_stddev", "output_dir", "pdf",
        "forecast_csv", "configuration_directory", "configuration_basename"},
       &RunMonitorCommand},
  };
  return *commands;
}

const Command* FindCommand(const std::string& name) {
  for (const Command& command : AllCommands()) {
    if (command.name == name) return &command;
  }
  return nullptr;
}

int PrintHelp(const std::string& name) {
  if (name.empty()) {
    std::cout
        << "ThermalSLAM: 2D laser SLAM with thermal mapping for concrete "
           "curing.\n\nUsage: thermal_slam COMMAND [--flags]\n\nCommands:\n";
    for (const Command& command : AllCommands()) {
      std::cout << absl::StrFormat("  %-10s %s\n", command.name,
                                   command.summary);
    }
    std::cout << "\n'thermal_slam help COMMAND' shows a command's flags.\n";
    return 0;
  }
  const Command* command = FindCommand(name);
  if (command == nullptr) {
    std::cerr << "unknown command '" << name
              << "'; 'thermal_slam help' lists them\n";
    return 1;
  }
  std::cout << command->summary << "\n\nUsage: " << command->usage << "\n";
  if (!command->flags.empty()) std::cout << "\nFlags:\n";
  for (const std::string& flag : command->flags) {
    gflags::CommandLineFlagInfo info;
    if (!gflags::GetCommandLineFlagInfo(flag.c_str(), &info)) continue;
    std::cout << absl::StrFormat("  --%s (%s, default \"%s\")\n      %s\n",
                                 info.name, info.type, info.default_value,
                                 info.description);
  }
  return 0;
}

}  // namespace app
}  // namespace thermal_slam
