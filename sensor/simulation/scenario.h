#ifndef THERMAL_SLAM_SENSOR_SIMULATION_SCENARIO_H_
#define THERMAL_SLAM_SENSOR_SIMULATION_SCENARIO_H_

#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/lua_configuration.h"
#include "proto/simulation_options.pb.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {

// The Lua file a scenario name stands for: a name like "site_floor" becomes
// "scenarios/site_floor.lua" (resolved through 'resolver'); anything with a
// '/' or ending in ".lua" is taken as a path (relative paths as given, and if
// that does not exist, through the resolver).
absl::StatusOr<std::string> ResolveScenarioPath(
    const common::ConfigurationFileResolver& resolver,
    const std::string& name_or_path);

// Loads and validates a scenario (see ResolveScenarioPath). Includes inside the
// file resolve through 'resolver' plus the file's own directory.
absl::StatusOr<proto::SimulationOptions> LoadScenario(
    const common::ConfigurationFileResolver& resolver,
    const std::string& name_or_path);

// Checks what the Lua loader cannot: positive rates and sizes, openings inside
// their wall and apart from each other, at least two waypoints, probabilities
// in [0, 1]. Errors name the scenario and the offending key.
absl::Status ValidateScenario(const proto::SimulationOptions& options);

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_SIMULATION_SCENARIO_H_
