#ifndef THERMAL_SLAM_THERMAL_SLAM_APP_COMMAND_H_
#define THERMAL_SLAM_THERMAL_SLAM_APP_COMMAND_H_

#include <string>
#include <vector>

namespace thermal_slam {
namespace app {

// One subcommand of the `thermal_slam` program.
struct Command {
  std::string name;
  std::string summary;  // one line for `thermal_slam help`
  std::string usage;    // e.g. "thermal_slam config --configuration_basename=F"
  std::vector<std::string> flags;  // gflags this command reads, for `help NAME`
  // Runs the command after flags were parsed; 'arguments' are the positional
  // arguments left. Returns the process exit code.
  int (*run)(const std::vector<std::string>& arguments);
};

// Every command, in the order `help` lists them.
const std::vector<Command>& AllCommands();

// The command named 'name', or nullptr.
const Command* FindCommand(const std::string& name);

// Prints the command list (no name) or one command's usage and flags.
int PrintHelp(const std::string& name);

}  // namespace app
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_APP_COMMAND_H_
