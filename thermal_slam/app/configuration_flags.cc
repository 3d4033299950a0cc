#include "thermal_slam/app/configuration_flags.h"

#include "common/lua_configuration.h"

DEFINE_string(
    configuration_directory, "",
    "Directory searched first for Lua configuration files (and their "
    "includes); the shipped configuration_files/ are searched after it.");
DEFINE_string(
    configuration_basename, "",
    "Basename of the robot's Lua configuration file, e.g. sim_robot.lua.");

namespace thermal_slam {
namespace app {

absl::StatusOr<proto::ThermalSlamOptions> LoadOptionsFromFlags() {
  if (FLAGS_configuration_basename.empty()) {
    return absl::InvalidArgumentError(
        "--configuration_basename is required (e.g. sim_robot.lua)");
  }
  const common::ConfigurationFileResolver resolver =
      common::MakeConfigurationFileResolver(FLAGS_configuration_directory);
  proto::ThermalSlamOptions options;
  const absl::Status status = common::LoadLuaConfiguration(
      resolver, FLAGS_configuration_basename, &options);
  if (!status.ok()) return status;
  return options;
}

}  // namespace app
}  // namespace thermal_slam
