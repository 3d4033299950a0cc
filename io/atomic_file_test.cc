#include "io/atomic_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace io {
namespace {

std::string Read(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  std::stringstream buffer;
  buffer << stream.rdbuf();
  return buffer.str();
}

TEST(AtomicFileTest, ReplacesWholeFileAndLeavesNoTemporary) {
  const std::filesystem::path directory =
      std::filesystem::path(::testing::TempDir()) / "atomic_file_test";
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  const std::string path = (directory / "data.bin").string();
  ASSERT_TRUE(WriteFileAtomically(path, "old contents").ok());
  ASSERT_TRUE(WriteFileAtomically(path, std::string("new\0contents", 12)).ok());
  EXPECT_EQ(Read(path), std::string("new\0contents", 12));
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(AtomicFileTest, FailureLeavesOldFile) {
  const std::filesystem::path directory =
      std::filesystem::path(::testing::TempDir()) / "atomic_file_test_failure";
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  const std::string path = (directory / "data.bin").string();
  ASSERT_TRUE(WriteFileAtomically(path, "old").ok());
  // A path whose folder does not exist cannot be written; the old file stays.
  EXPECT_FALSE(
      WriteFileAtomically((directory / "missing" / "x").string(), "new").ok());
  // Renaming over a non-empty folder fails; no temporary file is left behind.
  const std::filesystem::path folder = directory / "folder";
  std::filesystem::create_directories(folder / "inside");
  EXPECT_FALSE(WriteFileAtomically(folder.string(), "new").ok());
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 2);  // data.bin and folder
  EXPECT_EQ(Read(path), "old");
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
