// Damaged copies of a small state file: every truncation point and a flip of
// every byte are rejected by state::ReadStateFile (what `thermal_slam run
// --load_state`, `export` and `info` load with) with an error naming the file,
// never a crash and never an accepted map; `thermal_slam info` itself exits
// with 1 and names the file for a truncation at every record boundary and
// flips in every part of the framing (each launch of the program costs about
// 0.2 s of CPU, too much for all ~700 positions); a wrong magic number, a
// future format version and an empty file say so.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/atomic_file.h"
#include "io/proto_stream.h"
#include "tests/testing/run_program.h"
#include "thermal_slam/state/small_state_for_testing.h"
#include "thermal_slam/state/state_file.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// Writes a fresh file: no fsync (WriteFileAtomically's two per file made the
// loops slow) and no truncated rewrite (which ext4 flushes on close).
void WriteFresh(const std::string& path, const std::string& bytes) {
  std::filesystem::remove(path);
  std::ofstream stream(path, std::ios::binary);
  stream.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(stream.good()) << path;
}

class StateFileDamageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = testing::MakeTemporaryDirectory("state_file_damage");
    const std::string path = folder_ + "/state.pbstream";
    const absl::Status written = state::WriteStateFile(
        state::SmallStateForTesting("damage test site"), path);
    ASSERT_TRUE(written.ok()) << written;
    bytes_ = testing::ReadFileOrEmpty(path);
    ASSERT_GT(bytes_.size(), 32u);
    const testing::ProgramResult intact =
        testing::RunThermalSlam("info --state=" + path);
    ASSERT_EQ(intact.exit_code, 0) << intact.output;
    ASSERT_THAT(intact.output, HasSubstr("damage test site"));
  }

  // Runs `thermal_slam info` on 'bytes' and checks that it fails cleanly.
  void ExpectRejected(const std::string& bytes, const std::string& what) {
    const std::string path = folder_ + "/damaged.pbstream";
    WriteFresh(path, bytes);
    const testing::ProgramResult result =
        testing::RunThermalSlam("info --state=" + path);
    // 1, not a crash (abort, segfault) and not 0 (an accepted corrupt map).
    EXPECT_EQ(result.exit_code, 1) << what << "\n" << result.output;
    EXPECT_THAT(result.output, HasSubstr(path)) << what;
    EXPECT_THAT(result.output, Not(HasSubstr("Check failed"))) << what;
    EXPECT_THAT(result.output, Not(HasSubstr("damage test site"))) << what;
  }

  std::string folder_;
  std::string bytes_;
};

// In process: every truncation point and every byte flipped (one bit pattern
// per position, rotating through three).
TEST_F(StateFileDamageTest, ReadStateFileRejectsEveryTruncationAndFlip) {
  const std::string path = folder_ + "/damaged.pbstream";
  const unsigned char masks[] = {0x01, 0x80, 0xff};
  for (size_t size = 0; size < bytes_.size(); ++size) {
    WriteFresh(path, bytes_.substr(0, size));
    const absl::StatusOr<state::SavedState> read = state::ReadStateFile(path);
    ASSERT_FALSE(read.ok()) << "accepted a file cut at " << size;
    EXPECT_THAT(read.status().message(), HasSubstr(path)) << size;
  }
  for (size_t position = 0; position < bytes_.size(); ++position) {
    std::string flipped = bytes_;
    const unsigned char mask = masks[position % 3];
    flipped[position] = static_cast<char>(flipped[position] ^ mask);
    WriteFresh(path, flipped);
    const absl::StatusOr<state::SavedState> read = state::ReadStateFile(path);
    ASSERT_FALSE(read.ok())
        << "accepted byte " << position << " flipped by " << int{mask};
    EXPECT_THAT(read.status().message(), HasSubstr(path)) << position;
  }
}

// The program: a cut at every record boundary and inside the header, a
// length, a CRC, a body and the end marker; flips of the magic, the version,
// every record's length, CRC and first body byte, and the end marker's count
// and CRC.
TEST_F(StateFileDamageTest, InfoRejectsTruncationsAndFlipsInEveryPart) {
  std::vector<size_t> record_starts;
  size_t offset = 12;
  while (offset + 8 <= bytes_.size()) {
    uint64_t size = 0;
    for (int i = 7; i >= 0; --i) {
      size = (size << 8) | static_cast<unsigned char>(bytes_[offset + i]);
    }
    record_starts.push_back(offset);
    if (size == io::kProtoStreamEndMarker) break;
    offset += 12 + size;
  }
  ASSERT_GE(record_starts.size(), 10u);  // header ... thermal map, end marker
  const size_t end_marker = record_starts.back();
  ASSERT_EQ(end_marker + 20, bytes_.size());
  std::set<size_t> cuts = {
      0, 5, 11, end_marker + 4, end_marker + 12, bytes_.size() - 1};
  std::set<size_t> flips = {0, 7, 8, 11, end_marker + 8, end_marker + 19};
  for (size_t i = 0; i + 1 < record_starts.size(); ++i) {
    const size_t start = record_starts[i];
    cuts.insert(start);
    flips.insert(start);       // length
    flips.insert(start + 9);   // CRC
    flips.insert(start + 12);  // body
  }
  cuts.insert(record_starts[2] + 3);   // inside a length
  cuts.insert(record_starts[2] + 10);  // inside a CRC
  cuts.insert(record_starts[2] + 15);  // inside a body
  for (const size_t size : cuts) {
    ExpectRejected(bytes_.substr(0, size), absl::StrCat("cut at ", size));
  }
  for (const size_t position : flips) {
    std::string flipped = bytes_;
    flipped[position] = static_cast<char>(flipped[position] ^ 0x20);
    ExpectRejected(flipped, absl::StrCat("byte ", position, " flipped"));
  }
}

TEST_F(StateFileDamageTest, WrongMagicFutureVersionAndEmptyFileSaySo) {
  const std::string path = folder_ + "/damaged.pbstream";
  std::string other = bytes_;
  other.replace(0, 8, "PK\x03\x04zip!");
  ASSERT_TRUE(io::WriteFileAtomically(path, other).ok());
  testing::ProgramResult result =
      testing::RunThermalSlam("info --state=" + path);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output,
              HasSubstr(path + " is not a thermal_slam state file"));

  std::string future = bytes_;
  future[8] = static_cast<char>(io::kProtoStreamFormatVersion + 1);
  ASSERT_TRUE(io::WriteFileAtomically(path, future).ok());
  result = testing::RunThermalSlam("info --state=" + path);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output,
              HasSubstr("newer than this thermal_slam supports"));
  EXPECT_THAT(result.output, HasSubstr("upgrade thermal_slam"));

  ASSERT_TRUE(io::WriteFileAtomically(path, "").ok());
  result = testing::RunThermalSlam("info --state=" + path);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr(path + " is empty (0 bytes)"));

  result = testing::RunThermalSlam("info --state=" + folder_ + "/missing");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr(folder_ + "/missing"));
}

}  // namespace
}  // namespace thermal_slam
