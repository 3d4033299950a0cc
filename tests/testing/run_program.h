#ifndef THERMAL_SLAM_TESTS_TESTING_RUN_PROGRAM_H_
#define THERMAL_SLAM_TESTS_TESTING_RUN_PROGRAM_H_

#include <sys/types.h>

#include <string>
#include <vector>

namespace thermal_slam {
namespace testing {

struct ProgramResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs the built `thermal_slam` program with 'arguments' (a shell-quoted
// string) and returns its exit code and output.
ProgramResult RunThermalSlam(const std::string& arguments);

// Starts the program with 'arguments' (one per element, no shell) in the
// background, stdout and stderr to 'output_path'; returns its pid (-1 when it
// cannot be started). The caller waits for it (waitpid) or kills it.
pid_t StartThermalSlam(const std::vector<std::string>& arguments,
                       const std::string& output_path);

// Runs any shell command line the same way.
ProgramResult RunCommand(const std::string& command_line);

// A fresh empty directory under the test temporary directory, one per 'name'
// and process (calling it again empties it). Removed when the process exits if
// every test passed, unless THERMAL_SLAM_KEEP_TEST_OUTPUT is set.
std::string MakeTemporaryDirectory(const std::string& name);

// Reads a whole file ("" if it cannot be read).
std::string ReadFileOrEmpty(const std::string& path);

}  // namespace testing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_TESTS_TESTING_RUN_PROGRAM_H_
