#include "tests/testing/run_program.h"

#include <fcntl.h>
#include <spawn.h>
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

pid_t StartThermalSlam(const std::vector<std::string>& arguments,
                       const std::string& output_path) {
  std::vector<std::string> words = {THERMAL_SLAM_PROGRAM};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, output_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int error =
      posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return error == 0 ? pid : -1;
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
