#ifndef THERMAL_SLAM_COMMON_TESTING_SCRATCH_DIRECTORY_H_
#define THERMAL_SLAM_COMMON_TESTING_SCRATCH_DIRECTORY_H_

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace thermal_slam {
namespace common {
namespace testing {

// A directory of this test process's own, TMPDIR/<prefix>_<pid>, created on
// the first call and removed with everything in it when the process exits
// normally (CTest runs every test in a process of its own, so without this
// each one left a directory behind). Children that end with _exit() keep it.
// One prefix per process: later calls return the first call's directory.
inline std::filesystem::path ScratchDirectory(const std::string& prefix) {
  struct Directory {
    explicit Directory(const std::string& prefix)
        : path(std::filesystem::temp_directory_path() /
               (prefix + "_" + std::to_string(::getpid()))) {
      std::filesystem::create_directories(path);
    }
    ~Directory() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
    const std::filesystem::path path;
  };
  static const Directory directory(prefix);
  return directory.path;
}

}  // namespace testing
}  // namespace common
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_COMMON_TESTING_SCRATCH_DIRECTORY_H_
