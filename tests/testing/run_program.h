#ifndef THERMAL_SLAM_TESTS_TESTING_RUN_PROGRAM_H_
#define THERMAL_SLAM_TESTS_TESTING_RUN_PROGRAM_H_

#include <string>

namespace thermal_slam {
namespace testing {

struct ProgramResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs the built `thermal_slam` program with 'arguments' (a shell-quoted
// string) and returns its exit code and output.
ProgramResult RunThermalSlam(const std::string& arguments);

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
