#ifndef THERMAL_SLAM_COMMON_TESTING_SHARED_DATA_H_
#define THERMAL_SLAM_COMMON_TESTING_SHARED_DATA_H_

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include "gtest/gtest.h"

#ifndef THERMAL_SLAM_SHARED_DIR
#error "THERMAL_SLAM_SHARED_DIR is defined for test binaries only"
#endif

namespace thermal_slam {
namespace common {
namespace testing {

// The shared folder with the public test data (../shared beside the checkout,
// compiled in). The environment variable THERMAL_SLAM_SHARED_DIR overrides it
// when set, e.g. to check that the tests fail cleanly without the data.
inline std::string SharedDirectory() {
  const char* from_environment = std::getenv("THERMAL_SLAM_SHARED_DIR");
  return from_environment != nullptr && *from_environment != '\0'
             ? std::string(from_environment)
             : std::string(THERMAL_SLAM_SHARED_DIR);
}

// SHARED/data/'relative'.
inline std::string SharedDataPath(const std::string& relative) {
  return SharedDirectory() + "/data/" + relative;
}

// Success when 'path' (a file or folder) exists. Tests that read shared data
// start with ASSERT_TRUE(DataFileExists(path)), so that without the data they
// fail with its name instead of crashing on an empty read.
inline ::testing::AssertionResult DataFileExists(const std::string& path) {
  std::error_code error;
  if (std::filesystem::exists(path, error)) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "missing data file " << path
         << " (the public test data in ../shared/data beside the checkout; "
            "the environment variable THERMAL_SLAM_SHARED_DIR names another "
            "shared folder)";
}

}  // namespace testing
}  // namespace common
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_COMMON_TESTING_SHARED_DATA_H_
