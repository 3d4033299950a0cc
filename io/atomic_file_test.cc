#include "io/atomic_file.h"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/testing/scratch_directory.h"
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

TEST(AtomicFileTest, StreamingWriterCommitsOrLeavesNothing) {
  const std::filesystem::path directory =
      common::testing::ScratchDirectory("atomic_file_test") / "streaming";
  std::filesystem::remove_all(directory);
  std::filesystem::create_directories(directory);
  const std::string path = (directory / "data.bin").string();
  ASSERT_TRUE(WriteFileAtomically(path, "old").ok());
  {
    absl::StatusOr<std::unique_ptr<AtomicFileWriter>> writer =
        AtomicFileWriter::Create(path);
    ASSERT_TRUE(writer.ok()) << writer.status();
    ASSERT_TRUE((*writer)->Append("abc", 3).ok());
    // Not visible before Commit; the temporary file is hidden, in the folder.
    EXPECT_EQ(Read(path), "old");
    EXPECT_EQ(std::filesystem::path((*writer)->temporary_path()).parent_path(),
              directory);
    EXPECT_EQ(std::filesystem::path((*writer)->temporary_path())
                  .filename()
                  .string()
                  .rfind(".data.bin.tmp.", 0),
              0u);
  }  // destroyed without Commit
  EXPECT_EQ(Read(path), "old");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1);
  // Two writers of the same target do not share a temporary file.
  absl::StatusOr<std::unique_ptr<AtomicFileWriter>> first =
      AtomicFileWriter::Create(path);
  absl::StatusOr<std::unique_ptr<AtomicFileWriter>> second =
      AtomicFileWriter::Create(path);
  ASSERT_TRUE(first.ok() && second.ok());
  EXPECT_NE((*first)->temporary_path(), (*second)->temporary_path());
  ASSERT_TRUE((*first)->Append("first", 5).ok());
  ASSERT_TRUE((*second)->Append("second", 6).ok());
  ASSERT_TRUE((*first)->Commit().ok());
  EXPECT_EQ(Read(path), "first");
  ASSERT_TRUE((*second)->Commit().ok());
  EXPECT_EQ(Read(path), "second");
  EXPECT_FALSE((*second)->Append("x", 1).ok());  // committed: closed
  // The file gets the usual mode for the umask (mkstemp alone gives 0600).
  const mode_t mask = ::umask(022);
  ASSERT_TRUE(WriteFileAtomically(path, "mode").ok());
  ::umask(mask);
  struct stat info;
  ASSERT_EQ(::stat(path.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0644u);
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
