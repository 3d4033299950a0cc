#include "tests/testing/run_program.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace testing {

ProgramResult RunCommand(const std::string& command_line) {
  ProgramResult result;
  FILE* pipe = popen((command_line + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0)
    result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

ProgramResult RunThermalSlam(const std::string& arguments) {
  return RunCommand(std::string(THERMAL_SLAM_PROGRAM) + " " + arguments);
}

namespace {

// The directories MakeTemporaryDirectory made in this process.
std::vector<std::filesystem::path>& TemporaryDirectories() {
  static auto* directories = new std::vector<std::filesystem::path>();
  return *directories;
}

// At exit: removes them if every test passed (kept for a look otherwise, and
// with THERMAL_SLAM_KEEP_TEST_OUTPUT set). Simulated sites take ~15 MB each.
void RemoveTemporaryDirectories() {
  if (std::getenv("THERMAL_SLAM_KEEP_TEST_OUTPUT") != nullptr) return;
  if (!::testing::UnitTest::GetInstance()->Passed()) return;
  for (const std::filesystem::path& path : TemporaryDirectories()) {
    std::error_code error;
    std::filesystem::remove_all(path, error);
  }
}

}  // namespace

std::string MakeTemporaryDirectory(const std::string& name) {
  // CTest runs each test of a binary in its own process, in parallel: the
  // process id keeps their directories apart.
  const std::filesystem::path path =
      std::filesystem::path(::testing::TempDir()) /
      ("thermal_slam_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
  if (TemporaryDirectories().empty()) std::atexit(RemoveTemporaryDirectories);
  TemporaryDirectories().push_back(path);
  return path.string();
}

std::string ReadFileOrEmpty(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  std::stringstream buffer;
  buffer << stream.rdbuf();
  return buffer.str();
}

}  // namespace testing
}  // namespace thermal_slam
