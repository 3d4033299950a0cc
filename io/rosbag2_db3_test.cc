#include "io/rosbag2_db3.h"

#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/testing/scratch_directory.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace io {
namespace {

using ::testing::HasSubstr;

constexpr int kNumMessages = 3000;

std::string TempDir() {
  return common::testing::ScratchDirectory("db3_test").string() + "/";
}

// kNumMessages messages of 60 bytes on two topics, 10 ns apart; message i
// holds i in its first two bytes.
std::string WriteMessages(const std::string& name) {
  const std::string path = TempDir() + name;
  auto writer = Db3Writer::Open(path);
  EXPECT_TRUE(writer.ok()) << writer.status();
  const int64_t a = *(*writer)->AddTopic("/a", "pkg/msg/A");
  const int64_t b = *(*writer)->AddTopic("/b", "pkg/msg/B");
  for (int i = 0; i < kNumMessages; ++i) {
    std::vector<uint8_t> data(60, static_cast<uint8_t>(i * 7));
    data[0] = static_cast<uint8_t>(i >> 8);
    data[1] = static_cast<uint8_t>(i);
    EXPECT_TRUE((*writer)->Write(i % 2 ? b : a, 1000 + 10 * i, data).ok());
  }
  EXPECT_TRUE((*writer)->Close().ok());
  return path;
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

struct ReadResult {
  std::vector<int> indexes;  // of the messages read, in order
  absl::Status status;
};

ReadResult ReadAll(const std::string& path) {
  ReadResult result;
  auto reader = Db3Reader::Open(path);
  if (!reader.ok()) {
    result.status = reader.status();
    return result;
  }
  for (;;) {
    auto next = (*reader)->Next();
    if (!next.ok()) {
      result.status = next.status();
      EXPECT_EQ((*reader)->Next().status(), next.status());  // sticky
      return result;
    }
    if (!next->has_value()) return result;
    const std::vector<uint8_t>& data = (*next)->data;
    EXPECT_EQ(data.size(), 60u);
    const int i = data.size() < 2 ? -1 : data[0] << 8 | data[1];
    EXPECT_EQ((*next)->timestamp, 1000 + 10 * i);
    result.indexes.push_back(i);
  }
}

// The SQLite page size (file header, bytes 16-17, big-endian; 1 is 65536).
size_t PageSize(const std::string& bytes) {
  const size_t size =
      static_cast<uint8_t>(bytes[16]) << 8 | static_cast<uint8_t>(bytes[17]);
  return size == 1 ? 65536 : size;
}

// The middle one of the pages whose B-tree page type is 'type' (0x0d: table
// leaf, 0x0a: index leaf), or 0.
size_t MiddlePageOfType(const std::string& bytes, const uint8_t type) {
  const size_t page_size = PageSize(bytes);
  std::vector<size_t> pages;
  for (size_t page = 1; page * page_size < bytes.size(); ++page) {
    if (static_cast<uint8_t>(bytes[page * page_size]) == type) {
      pages.push_back(page);
    }
  }
  return pages.empty() ? 0 : pages[pages.size() / 2];
}

std::string WithNoisePage(std::string bytes, const size_t page) {
  std::mt19937 random(3);
  const size_t page_size = PageSize(bytes);
  for (size_t i = 0; i < page_size; ++i) {
    bytes[page * page_size + i] = static_cast<char>(random());
  }
  return bytes;
}

TEST(Db3ReaderTest, ReadsEveryMessageInTimestampOrder) {
  const ReadResult read = ReadAll(WriteMessages("intact.db3"));
  EXPECT_TRUE(read.status.ok()) << read.status;
  ASSERT_EQ(read.indexes.size(), static_cast<size_t>(kNumMessages));
  for (int i = 0; i < kNumMessages; ++i) EXPECT_EQ(read.indexes[i], i);
}

// A damaged page of the messages table loses its rows only: the reader goes
// on by row id past it and says what it lost and recovered.
TEST(Db3ReaderTest, ADamagedTablePageLosesOnlyItsRows) {
  const std::string original = Slurp(WriteMessages("table.db3"));
  const size_t page = MiddlePageOfType(original, 0x0d);
  ASSERT_GT(page, 0u);
  const std::string path = TempDir() + "table_damaged.db3";
  std::ofstream(path, std::ios::binary) << WithNoisePage(original, page);
  const ReadResult read = ReadAll(path);
  EXPECT_TRUE(absl::IsDataLoss(read.status)) << read.status;
  EXPECT_THAT(read.status.message(), HasSubstr(path));
  EXPECT_THAT(read.status.message(), HasSubstr("are unreadable"));
  EXPECT_THAT(read.status.message(), HasSubstr("recovered by row id"));
  // In order, none twice, and the lost ones a run no longer than a page's.
  for (size_t k = 1; k < read.indexes.size(); ++k) {
    EXPECT_LT(read.indexes[k - 1], read.indexes[k]);
  }
  const size_t lost = kNumMessages - read.indexes.size();
  EXPECT_GT(lost, 0u);
  EXPECT_LE(lost, PageSize(original) / 60);
  EXPECT_EQ(read.indexes.back(), kNumMessages - 1);
}

// A damaged page of the timestamp index loses nothing: every row is still
// reached through the table.
TEST(Db3ReaderTest, ADamagedIndexPageLosesNothing) {
  const std::string original = Slurp(WriteMessages("index.db3"));
  const size_t page = MiddlePageOfType(original, 0x0a);
  ASSERT_GT(page, 0u);
  const std::string path = TempDir() + "index_damaged.db3";
  std::ofstream(path, std::ios::binary) << WithNoisePage(original, page);
  const ReadResult read = ReadAll(path);
  EXPECT_TRUE(absl::IsDataLoss(read.status)) << read.status;
  EXPECT_THAT(read.status.message(), HasSubstr("recovered by row id"));
  ASSERT_EQ(read.indexes.size(), static_cast<size_t>(kNumMessages));
  for (int i = 0; i < kNumMessages; ++i) EXPECT_EQ(read.indexes[i], i);
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
