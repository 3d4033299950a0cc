// The `thermal_slam` program: one binary with subcommands (`thermal_slam
// help`).

#include <malloc.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "gflags/gflags.h"
#include "glog/logging.h"
#include "thermal_slam/app/command.h"
#include "thermal_slam/app/repeated_flags.h"

int main(int argc, char** argv) {
  // One glibc heap for all threads. By default each thread that allocates
  // (local SLAM, the pose graph's, the searches', the thermal clouds', the
  // state writer) gets an arena of its own, and memory freed in one cannot
  // serve another: site_floor with the plugin peaked at 580 MB instead of
  // 460 MB (measured with MALLOC_ARENA_MAX=1; no clear change in speed).
  // A MALLOC_ARENA_MAX in the environment wins.
  if (std::getenv("MALLOC_ARENA_MAX") == nullptr) mallopt(M_ARENA_MAX, 1);
  google::InitGoogleLogging(argv[0]);
  FLAGS_logtostderr = true;
  if (argc < 2) {
    thermal_slam::app::PrintHelp("");
    return 1;
  }
  const std::string name = argv[1];
  if (name == "help" || name == "--help" || name == "-h") {
    return thermal_slam::app::PrintHelp(argc > 2 ? argv[2] : "");
  }
  const thermal_slam::app::Command* command =
      thermal_slam::app::FindCommand(name);
  if (command == nullptr || command->run == nullptr) {
    std::cerr << "unknown command '" << name
              << "'; 'thermal_slam help' lists them\n";
    return 1;
  }
  // Parse the flags that follow the command name.
  std::vector<std::string> flags(argv + 2, argv + argc);
  thermal_slam::app::InputFlagValues() =
      thermal_slam::app::TakeRepeatedFlag("input", &flags);
  std::vector<char*> args;
  args.push_back(argv[0]);
  for (std::string& flag : flags) args.push_back(flag.data());
  int args_count = static_cast<int>(args.size());
  char** args_pointer = args.data();
  gflags::SetUsageMessage(
      "thermal_slam COMMAND [--flags]; see 'thermal_slam help'");
  gflags::ParseCommandLineFlags(&args_count, &args_pointer,
                                /*remove_flags=*/true);
  std::vector<std::string> positional(args_pointer + 1,
                                      args_pointer + args_count);
  return command->run(positional);
}
