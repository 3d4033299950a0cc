#include "io/rosbag_file.h"

#include <cstdio>
#include <cstring>
#include <ostream>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "common/testing/scratch_directory.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/testing/chunked_test_bag.h"

namespace thermal_slam {
namespace io {
namespace {

using testing::FlipChunkData;
using ::testing::HasSubstr;
using testing::ReadWholeFile;
using testing::WriteWholeFile;

std::string TempDir() {
  return common::testing::ScratchDirectory("rosbag_file_test").string() + "/";
}

struct Message {
  std::string topic;
  common::Time time;
  std::vector<uint8_t> bytes;
  bool operator==(const Message& other) const {
    return topic == other.topic && time == other.time && bytes == other.bytes;
  }
  bool operator<(const Message& other) const {
    return std::tie(time, topic, bytes) <
           std::tie(other.time, other.topic, other.bytes);
  }
};

struct ReadResult {
  std::vector<Message> messages;
  absl::Status status;  // of opening or reading
  std::vector<BagDamage> damage;
};

ReadResult ReadBag(const std::string& path) {
  ReadResult result;
  auto reader =
      OpenBagMessageReader(path, [](const std::string&) { return true; });
  if (!reader.ok()) {
    result.status = reader.status();
    return result;
  }
  result.damage = (*reader)->damage();
  while (true) {
    absl::StatusOr<std::optional<RawBagMessage>> next = (*reader)->Next();
    if (!next.ok()) {
      result.status = next.status();
      break;
    }
    if (!next->has_value()) break;
    result.messages.push_back(
        {(*next)->topic, (*next)->bag_time, std::move((*next)->bytes)});
  }
  EXPECT_LE(static_cast<int64_t>(result.messages.size()),
            (*reader)->total_messages());
  return result;
}

// A bag of 1100 messages in many chunks, its scan and its messages as
// librosbag reads them.
struct TestBag {
  std::string path;
  std::string bytes;
  BagFileScan scan;
  std::vector<Message> messages;
};

TestBag MakeTestBag(const std::string& name,
                    rosbag::compression::CompressionType compression) {
  TestBag bag;
  bag.path = TempDir() + name;
  testing::WriteChunkedTestBag(bag.path, compression, /*num_imu=*/1000,
                               /*chunk_threshold=*/4096);
  bag.bytes = ReadWholeFile(bag.path);
  absl::StatusOr<BagFileScan> scan = ScanBagFile(bag.path);
  EXPECT_TRUE(scan.ok()) << scan.status();
  if (scan.ok()) bag.scan = std::move(*scan);
  EXPECT_TRUE(bag.scan.damage.empty()) << bag.scan.damage.front().reason;
  EXPECT_EQ(bag.scan.message_count, 1100);
  EXPECT_GE(bag.scan.chunks.size(), 12u);
  const ReadResult read = ReadBag(bag.path);
  EXPECT_TRUE(read.status.ok()) << read.status;
  bag.messages = read.messages;
  EXPECT_EQ(bag.messages.size(), 1100u);
  return bag;
}

// The bag's messages as librosbag reads them, without those of the chunks
// 'lost' (indices in scan.chunks).
std::vector<Message> Without(const TestBag& bag, const std::set<size_t>& lost) {
  std::set<common::Time> lost_times;
  for (size_t c : lost) {
    for (const BagMessageRecord& m : bag.scan.chunks[c].messages) {
      lost_times.insert(m.time);
    }
  }
  std::vector<Message> kept;
  for (const Message& message : bag.messages) {
    if (!lost_times.count(message.time)) kept.push_back(message);
  }
  return kept;
}

// Bytes of the chunk record (header and data), from its position.
uint64_t RecordSize(const BagChunk& chunk) {
  return chunk.data_position + chunk.compressed_size - chunk.position;
}

std::string WriteDamaged(const std::string& name, const std::string& bytes) {
  const std::string path = TempDir() + name;
  WriteWholeFile(path, bytes);
  return path;
}

struct CompressionCase {
  const char* name;
  rosbag::compression::CompressionType type;
};

// Test names and CTest's list show the name, not the struct's bytes.
void PrintTo(const CompressionCase& c, std::ostream* out) { *out << c.name; }

class DamagedChunksTest : public ::testing::TestWithParam<CompressionCase> {
 protected:
  void SetUp() override {
    bag_ = MakeTestBag(std::string(GetParam().name) + ".bag", GetParam().type);
  }

  // Reads the bag with 'flipped' chunks' data flipped, checks every other
  // message was read, in time order, and each flipped chunk is one damaged
  // part with its messages; prints the figures.
  void ExpectOnlyFlippedChunksLost(const std::set<size_t>& flipped,
                                   bool head = true) {
    std::string bytes = bag_.bytes;
    for (size_t c : flipped) {
      const BagChunk& chunk = bag_.scan.chunks[c];
      FlipChunkData(&bytes, chunk.data_position, chunk.compressed_size, head);
    }
    const std::string path = WriteDamaged("flipped.bag", bytes);
    const ReadResult result = ReadBag(path);
    ASSERT_TRUE(result.status.ok()) << result.status;
    EXPECT_EQ(result.messages, Without(bag_, flipped));
    ASSERT_EQ(result.damage.size(), flipped.size());
    int64_t lost = 0;
    uint64_t lost_bytes = 0;
    size_t i = 0;
    for (size_t c : flipped) {
      const BagChunk& chunk = bag_.scan.chunks[c];
      const BagDamage& damage = result.damage[i++];
      EXPECT_EQ(damage.position, chunk.position);
      EXPECT_EQ(damage.size, RecordSize(chunk));
      EXPECT_EQ(damage.messages_lost,
                static_cast<int64_t>(chunk.messages.size()));
      EXPECT_THAT(damage.reason,
                  HasSubstr("chunk at byte " + std::to_string(chunk.position)));
      lost += damage.messages_lost;
      lost_bytes += damage.size;
    }
    EXPECT_EQ(static_cast<int64_t>(result.messages.size()), 1100 - lost);
    std::printf(
        "%s, %zu flipped of %zu chunks: %zu of 1100 messages read, %ld lost "
        "(%lu bytes of %zu)\n",
        GetParam().name, flipped.size(), bag_.scan.chunks.size(),
        result.messages.size(), static_cast<long>(lost),
        static_cast<unsigned long>(lost_bytes), bag_.bytes.size());
  }

  size_t Middle() const { return bag_.scan.chunks.size() / 2; }

  TestBag bag_;
};

TEST_P(DamagedChunksTest, OneFlippedChunkInTheMiddle) {
  ExpectOnlyFlippedChunksLost({Middle()});
}

TEST_P(DamagedChunksTest, ThreeFlippedChunks) {
  // Two of them side by side.
  ExpectOnlyFlippedChunksLost({1, Middle(), Middle() + 1});
}

TEST_P(DamagedChunksTest, FirstAndLastChunkFlipped) {
  ExpectOnlyFlippedChunksLost({0, bag_.scan.chunks.size() - 1});
}

INSTANTIATE_TEST_SUITE_P(
    Compressions, DamagedChunksTest,
    ::testing::Values(CompressionCase{"none",
                                      rosbag::compression::Uncompressed},
                      CompressionCase{"bz2", rosbag::compression::BZ2},
                      CompressionCase{"lz4", rosbag::compression::LZ4}),
    [](const auto& info) { return std::string(info.param.name); });

// Compressed chunks only: flips in the middle of uncompressed data can hit
// message bytes alone, which no structure check can see.
class CompressedChunksTest : public DamagedChunksTest {};

TEST_P(CompressedChunksTest, DamageInsideTheCompressedStream) {
  // The head of the stream intact: its own checks (bz2's CRC, lz4's frame)
  // catch the damage.
  ExpectOnlyFlippedChunksLost({Middle()}, /*head=*/false);
}

INSTANTIATE_TEST_SUITE_P(
    Compressions, CompressedChunksTest,
    ::testing::Values(CompressionCase{"bz2", rosbag::compression::BZ2},
                      CompressionCase{"lz4", rosbag::compression::LZ4}),
    [](const auto& info) { return std::string(info.param.name); });

// Uncompressed, no index to say where the next chunk is: the scan finds it
// by its record header.
class DamagedStructureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    bag_ = MakeTestBag("structure.bag", rosbag::compression::Uncompressed);
  }

  // Inverts the 4-byte header length of the record at 'position'.
  void BreakRecordHeader(std::string* bytes, uint64_t position) {
    for (int i = 0; i < 4; ++i) {
      (*bytes)[position + i] = static_cast<char>(~(*bytes)[position + i]);
    }
  }

  uint64_t IndexPosition() const {
    // The index section follows the last chunk's index records; they are
    // 12 bytes an entry after a record header, so find it from the file: the
    // bag header's index_pos field.
    const std::string field = "index_pos=";
    const size_t at = bag_.bytes.find(field);
    uint64_t position = 0;
    std::memcpy(&position, bag_.bytes.data() + at + field.size(), 8);
    return position;
  }

  TestBag bag_;
};

TEST_F(DamagedStructureTest, DamagedChunkHeader) {
  std::string bytes = bag_.bytes;
  const size_t middle = bag_.scan.chunks.size() / 2;
  BreakRecordHeader(&bytes, bag_.scan.chunks[middle].position);
  const ReadResult result = ReadBag(WriteDamaged("header.bag", bytes));
  ASSERT_TRUE(result.status.ok()) << result.status;
  EXPECT_EQ(result.messages, Without(bag_, {middle}));
  ASSERT_EQ(result.damage.size(), 1u);
  EXPECT_EQ(result.damage[0].position, bag_.scan.chunks[middle].position);
  EXPECT_EQ(result.damage[0].size, RecordSize(bag_.scan.chunks[middle]));
  EXPECT_EQ(result.damage[0].messages_lost,
            static_cast<int64_t>(bag_.scan.chunks[middle].messages.size()));
}

TEST_F(DamagedStructureTest, DamagedChunkAndIndexSection) {
  // The first record of the index section unreadable: the chunk after the
  // damaged one is found by searching, the index later by its records.
  std::string bytes = bag_.bytes;
  const size_t middle = bag_.scan.chunks.size() / 2;
  BreakRecordHeader(&bytes, bag_.scan.chunks[middle].position);
  BreakRecordHeader(&bytes, IndexPosition());
  const ReadResult result = ReadBag(WriteDamaged("index.bag", bytes));
  ASSERT_TRUE(result.status.ok()) << result.status;
  EXPECT_EQ(result.messages, Without(bag_, {middle}));
  ASSERT_EQ(result.damage.size(), 2u);
  EXPECT_EQ(result.damage[0].position, bag_.scan.chunks[middle].position);
  EXPECT_EQ(result.damage[0].messages_lost,
            static_cast<int64_t>(bag_.scan.chunks[middle].messages.size()));
  EXPECT_EQ(result.damage[1].position, IndexPosition());
  EXPECT_EQ(result.damage[1].messages_lost, 0);
}

TEST_F(DamagedStructureTest, DamagedBagHeaderAndChunk) {
  // No index position at all: chunks and the index are found by searching.
  std::string bytes = bag_.bytes;
  BreakRecordHeader(&bytes, 13);
  const size_t middle = bag_.scan.chunks.size() / 2;
  BreakRecordHeader(&bytes, bag_.scan.chunks[middle].position);
  const ReadResult result = ReadBag(WriteDamaged("bag_header.bag", bytes));
  ASSERT_TRUE(result.status.ok()) << result.status;
  EXPECT_EQ(result.messages, Without(bag_, {middle}));
  ASSERT_EQ(result.damage.size(), 2u);
  EXPECT_EQ(result.damage[0].position, 13u);
  EXPECT_EQ(result.damage[0].position + result.damage[0].size,
            bag_.scan.chunks[0].position);
  EXPECT_EQ(result.damage[0].messages_lost, 0);
  EXPECT_EQ(result.damage[1].position, bag_.scan.chunks[middle].position);
  EXPECT_EQ(result.damage[1].messages_lost,
            static_cast<int64_t>(bag_.scan.chunks[middle].messages.size()));
}

TEST_F(DamagedStructureTest, TruncatedBagLosesItsTail) {
  const size_t middle = bag_.scan.chunks.size() / 2;
  const BagChunk& chunk = bag_.scan.chunks[middle];
  const uint64_t cut = chunk.data_position + chunk.compressed_size / 2;
  const ReadResult result =
      ReadBag(WriteDamaged("truncated.bag", bag_.bytes.substr(0, cut)));
  ASSERT_TRUE(result.status.ok()) << result.status;
  std::set<size_t> tail;
  for (size_t c = middle; c < bag_.scan.chunks.size(); ++c) tail.insert(c);
  EXPECT_EQ(result.messages, Without(bag_, tail));
  ASSERT_FALSE(result.damage.empty());
  EXPECT_EQ(result.damage[0].position, chunk.position);
  EXPECT_EQ(result.damage[0].position + result.damage[0].size, cut);
  EXPECT_EQ(result.damage[0].messages_lost, -1);  // no index to count them
  EXPECT_THAT(result.damage[0].reason, HasSubstr("truncated"));
}

// Flipped bytes anywhere: never a crash or a read out of bounds, never more
// messages than there are; with bz2 (CRC-checked) never a message that is
// not the intact bag's; what was read and what is counted lost add up.
TEST(RosbagFileTest, RandomlyFlippedBytesNeverCrash) {
  const CompressionCase cases[] = {{"none", rosbag::compression::Uncompressed},
                                   {"bz2", rosbag::compression::BZ2},
                                   {"lz4", rosbag::compression::LZ4}};
  std::mt19937 random(7);
  for (const CompressionCase& c : cases) {
    SCOPED_TRACE(c.name);
    const TestBag bag = MakeTestBag(std::string("fuzz_") + c.name, c.type);
    const std::set<Message> intact(bag.messages.begin(), bag.messages.end());
    int damaged = 0;
    for (int trial = 0; trial < 150; ++trial) {
      SCOPED_TRACE(trial);
      std::string bytes = bag.bytes;
      for (int f = 0, flips = 1 + trial % 8; f < flips; ++f) {
        const size_t at = random() % bytes.size();
        bytes[at] = static_cast<char>(bytes[at] ^ (1 << (random() % 8)));
      }
      const std::string path = WriteDamaged("fuzz.bag", bytes);
      const ReadResult result = ReadBag(path);
      if (!result.status.ok()) {
        EXPECT_THAT(std::string(result.status.message()), HasSubstr(path));
        continue;
      }
      EXPECT_LE(result.messages.size(), 1100u);
      if (c.type == rosbag::compression::BZ2) {
        for (const Message& message : result.messages) {
          EXPECT_TRUE(intact.count(message)) << message.topic;
        }
      }
      int64_t lost = 0;
      bool known = true;
      for (const BagDamage& damage : result.damage) {
        known = known && damage.messages_lost >= 0;
        lost += std::max<int64_t>(damage.messages_lost, 0);
      }
      if (known && c.type == rosbag::compression::BZ2) {
        EXPECT_EQ(static_cast<int64_t>(result.messages.size()) + lost, 1100)
            << [&] {
                 std::string parts;
                 for (const BagDamage& d : result.damage) {
                   parts += std::to_string(d.position) + " " +
                            std::to_string(d.size) + " " +
                            std::to_string(d.messages_lost) + " " + d.reason +
                            "\n";
                 }
                 return parts;
               }();
      }
      damaged += !result.damage.empty();
    }
    EXPECT_GT(damaged, 0);
  }
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
