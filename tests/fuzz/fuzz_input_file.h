#ifndef THERMAL_SLAM_TESTS_FUZZ_FUZZ_INPUT_FILE_H_
#define THERMAL_SLAM_TESTS_FUZZ_FUZZ_INPUT_FILE_H_

// Shared helpers of the fuzz targets (tests/fuzz/*_fuzzer.cc).

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace thermal_slam {
namespace fuzz {

// The readers under test take a path, so each input is written to a file of
// its own process's scratch directory (several fuzzers may run at once) and
// overwritten by the next input.
class FuzzInputFile {
 public:
  explicit FuzzInputFile(const std::string& name) {
    const std::filesystem::path directory =
        std::filesystem::temp_directory_path() /
        ("thermal_slam_fuzz_" + std::to_string(getpid()));
    std::filesystem::create_directories(directory);
    path_ = (directory / name).string();
  }

  // Writes 'data' to path() and returns path().
  const std::string& Write(const uint8_t* data, size_t size) {
    std::ofstream file(path_, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data),
               static_cast<std::streamsize>(size));
    return path_;
  }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace fuzz
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_TESTS_FUZZ_FUZZ_INPUT_FILE_H_
