#include <iostream>

#include "absl/strings/str_format.h"
#include "gflags/gflags.h"
#include "thermal_slam/app/command.h"
#include "thermal_slam/app/config_command.h"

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
