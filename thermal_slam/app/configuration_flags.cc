#include "thermal_slam/app/configuration_flags.h"

#include "absl/strings/str_cat.h"
#include "common/lua_configuration.h"
#include "thermal_slam/app/options_validation.h"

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
  // Values out of range are found here, before anything is built, and named
  // by file and key path (the loader checked keys and types only).
  const absl::Status valid = ValidateThermalSlamOptions(options);
  if (!valid.ok()) {
    const absl::StatusOr<std::string> path =
        resolver.Resolve(FLAGS_configuration_basename);
    return absl::Status(
        valid.code(),
        absl::StrCat(path.ok() ? *path : FLAGS_configuration_basename,
                     ": invalid value: ", valid.message()));
  }
  return options;
}

}  // namespace app
}  // namespace thermal_slam
