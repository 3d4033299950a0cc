#include "thermal_slam/app/config_command.h"

#include <iostream>

#include "common/lua_configuration.h"
#include "google/protobuf/text_format.h"
#include "thermal_slam/app/configuration_flags.h"

DEFINE_bool(
    as_lua, false,
    "config: print the resolved options as a Lua configuration file instead "
    "of text proto.");

namespace thermal_slam {
namespace app {

int RunConfigCommand(const std::vector<std::string>& arguments) {
  if (!arguments.empty()) {
    std::cerr << "config takes no positional arguments\n";
    return 1;
  }
  const absl::StatusOr<proto::ThermalSlamOptions> options =
      LoadOptionsFromFlags();
  if (!options.ok()) {
    std::cerr << options.status().message() << "\n";
    return 1;
  }
  if (FLAGS_as_lua) {
    std::cout << common::ToLuaConfiguration(*options);
    return 0;
  }
  std::string text;
  google::protobuf::TextFormat::PrintToString(*options, &text);
  std::cout << text;
  return 0;
}

}  // namespace app
}  // namespace thermal_slam
