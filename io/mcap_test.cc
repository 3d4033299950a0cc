#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "common/testing/scratch_directory.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/mcap_reader.h"
#include "io/mcap_records.h"
#include "io/mcap_writer.h"

namespace thermal_slam {
namespace io {
namespace {

using ::testing::HasSubstr;

std::string TempDir() {
  return common::testing::ScratchDirectory("mcap_test").string() + "/";
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void Spit(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

struct Written {
  uint64_t time;
  std::string topic;
  std::vector<uint8_t> data;
};

// 'count' messages alternating between /a and /b, 100 bytes each, at the
// times 'time_of(i)' (ns).
std::vector<Written> Messages(
    int count,
    uint64_t (*time_of)(int) = [](int i) { return uint64_t{1000} + 10 * i; }) {
  std::vector<Written> messages;
  for (int i = 0; i < count; ++i) {
    std::vector<uint8_t> data(100, static_cast<uint8_t>(i));
    data[0] = static_cast<uint8_t>(i >> 8);
    messages.push_back({time_of(i), i % 2 == 0 ? "/a" : "/b", data});
  }
  return messages;
}

std::string Write(const std::string& name, const std::vector<Written>& messages,
                  McapWriter::Options options) {
  const std::string path = TempDir() + name;
  auto writer = McapWriter::Open(path, options);
  EXPECT_TRUE(writer.ok()) << writer.status();
  for (const Written& message : messages) {
    auto channel = (*writer)->AddChannel(
        message.topic, message.topic == "/a" ? "pkg/msg/A" : "pkg/msg/B",
        "ros2msg", "int32 x\n", "cdr");
    EXPECT_TRUE(channel.ok());
    EXPECT_TRUE(
        (*writer)
            ->Write(*channel, message.time, message.time + 1, message.data)
            .ok());
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE((*writer)->Close().ok());
  return path;
}

struct ReadResult {
  std::vector<McapMessage> messages;
  absl::Status status;
  bool used_summary = false;
};

ReadResult ReadAll(const std::string& path) {
  ReadResult result;
  auto reader = McapReader::Open(path);
  if (!reader.ok()) {
    result.status = reader.status();
    return result;
  }
  result.used_summary = (*reader)->used_summary();
  double progress = 0.;
  for (;;) {
    auto next = (*reader)->Next();
    EXPECT_GE((*reader)->Progress(), progress);
    progress = (*reader)->Progress();
    if (!next.ok()) {
      result.status = next.status();
      EXPECT_EQ((*reader)->Next().status(), next.status());  // sticky
      break;
    }
    if (!next->has_value()) break;
    result.messages.push_back(std::move(**next));
  }
  return result;
}

McapWriter::Options SmallChunks(const std::string& compression) {
  McapWriter::Options options;
  options.compression = compression;
  options.chunk_size = 1000;  // about 8 messages a chunk
  return options;
}

class McapCompressionTest : public ::testing::TestWithParam<std::string> {};

TEST_P(McapCompressionTest, RoundTripsThroughTheSummary) {
  const std::vector<Written> written = Messages(100);
  const std::string path = Write("round_trip_" + GetParam() + ".mcap", written,
                                 SmallChunks(GetParam()));
  auto reader = McapReader::Open(path);
  ASSERT_TRUE(reader.ok());
  EXPECT_EQ((*reader)->total_messages(), 100);
  EXPECT_EQ((*reader)->profile(), "ros2");
  const ReadResult read = ReadAll(path);
  ASSERT_TRUE(read.status.ok()) << read.status;
  EXPECT_TRUE(read.used_summary);
  ASSERT_EQ(read.messages.size(), written.size());
  for (size_t i = 0; i < written.size(); ++i) {
    EXPECT_EQ(read.messages[i].topic, written[i].topic);
    EXPECT_EQ(read.messages[i].log_time, written[i].time);
    EXPECT_EQ(read.messages[i].publish_time, written[i].time + 1);
    EXPECT_EQ(read.messages[i].data, written[i].data);
    EXPECT_EQ(read.messages[i].message_encoding, "cdr");
    EXPECT_EQ(read.messages[i].schema_name,
              written[i].topic == "/a" ? "pkg/msg/A" : "pkg/msg/B");
    EXPECT_EQ(read.messages[i].sequence, i / 2);
  }
}

INSTANTIATE_TEST_SUITE_P(Compressions, McapCompressionTest,
                         ::testing::Values("zstd", "lz4", ""));

TEST(McapTest, MessagesComeOutInTimeOrderAcrossChunks) {
  // Written out of order: every tenth message is 95 ns late, so chunks
  // overlap in time.
  const std::vector<Written> written = Messages(200, [](int i) -> uint64_t {
    return 1000 + 10 * i - (i % 10 == 0 ? 95 : 0);
  });
  for (const bool summary : {true, false}) {
    McapWriter::Options options = SmallChunks("zstd");
    options.write_summary = summary;
    const ReadResult read = ReadAll(
        Write(absl::StrCat("order_", summary, ".mcap"), written, options));
    ASSERT_TRUE(read.status.ok()) << read.status;
    EXPECT_EQ(read.used_summary, summary);
    ASSERT_EQ(read.messages.size(), written.size());
    for (size_t i = 1; i < read.messages.size(); ++i) {
      EXPECT_LE(read.messages[i - 1].log_time, read.messages[i].log_time);
    }
  }
}

TEST(McapTest, TiesKeepTheFileOrder) {
  const std::vector<Written> written =
      Messages(60, [](int i) -> uint64_t { return 1000 + 10 * (i / 3); });
  const ReadResult read =
      ReadAll(Write("ties.mcap", written, SmallChunks("zstd")));
  ASSERT_EQ(read.messages.size(), written.size());
  for (size_t i = 0; i < written.size(); ++i) {
    EXPECT_EQ(read.messages[i].data, written[i].data) << i;
  }
}

// A file as a minimal writer makes it: schema, channel and messages outside
// chunks, no summary, no data end.
std::string UnchunkedFile(int messages) {
  std::string bytes(reinterpret_cast<const char*>(mcap::kMagic),
                    mcap::kMagicSize);
  const auto append = [&bytes](const std::vector<uint8_t>& record) {
    bytes.append(record.begin(), record.end());
  };
  append(mcap::Fields().String("ros2").String("test").Record(mcap::kHeader));
  append(mcap::Fields()
             .Add(uint16_t{1})
             .String("pkg/msg/A")
             .String("ros2msg")
             .String("int32 x\n")
             .Record(mcap::kSchema));
  append(mcap::Fields()
             .Add(uint16_t{3})
             .Add(uint16_t{1})
             .String("/loose")
             .String("cdr")
             .Add(uint32_t{0})
             .Record(mcap::kChannel));
  for (int i = 0; i < messages; ++i) {
    const uint8_t payload[3] = {0, 1, static_cast<uint8_t>(i)};
    // Two runs of loose messages, the second one earlier in time.
    const uint64_t time = i < messages / 2 ? 500 + i : 100 + i;
    append(mcap::Fields()
               .Add(uint16_t{3})
               .Add(static_cast<uint32_t>(i))
               .Add(time)
               .Add(time)
               .Raw(payload, 3)
               .Record(mcap::kMessage));
    if (i == messages / 2 - 1) {
      append(mcap::Fields()
                 .String("meta")
                 .Add(uint32_t{0})
                 .Record(mcap::kMetadata));
    }
  }
  return bytes;
}

TEST(McapTest, MessagesOutsideChunks) {
  const std::string path = TempDir() + "unchunked.mcap";
  std::string bytes = UnchunkedFile(10);
  for (const std::vector<uint8_t>& record :
       {mcap::Fields().Add(uint32_t{0}).Record(mcap::kDataEnd),
        mcap::Fields()
            .Add(uint64_t{0})
            .Add(uint64_t{0})
            .Add(uint32_t{0})
            .Record(mcap::kFooter)}) {
    bytes.append(record.begin(), record.end());
  }
  bytes.append(reinterpret_cast<const char*>(mcap::kMagic), mcap::kMagicSize);
  Spit(path, bytes);
  const ReadResult read = ReadAll(path);
  ASSERT_TRUE(read.status.ok()) << read.status;
  EXPECT_FALSE(read.used_summary);
  ASSERT_EQ(read.messages.size(), 10u);
  EXPECT_EQ(read.messages[0].log_time, 105u);  // the second run first
  EXPECT_EQ(read.messages[0].topic, "/loose");
  EXPECT_EQ(read.messages[9].log_time, 504u);

  // Without the data end record the file was cut short: everything is read,
  // then the error.
  Spit(path, UnchunkedFile(10));
  const ReadResult cut = ReadAll(path);
  EXPECT_EQ(cut.messages.size(), 10u);
  EXPECT_TRUE(absl::IsDataLoss(cut.status)) << cut.status;
  EXPECT_THAT(cut.status.message(), HasSubstr("without a data end record"));
}

TEST(McapTest, TruncatedFilesKeepTheCompleteChunks) {
  const std::vector<Written> written = Messages(100);
  const std::string original =
      Slurp(Write("whole.mcap", written, SmallChunks("zstd")));
  const std::string path = TempDir() + "truncated.mcap";
  size_t previous = 0;
  for (size_t size = 8; size < original.size(); size += 37) {
    Spit(path, original.substr(0, size));
    const ReadResult read = ReadAll(path);
    EXPECT_TRUE(absl::IsDataLoss(read.status)) << size << ": " << read.status;
    EXPECT_THAT(read.status.message(), HasSubstr(path));
    EXPECT_THAT(read.status.message(), HasSubstr("truncated"));
    EXPECT_FALSE(read.used_summary);
    // What was read is a prefix of what was written, and grows with the size.
    ASSERT_LE(read.messages.size(), written.size());
    for (size_t i = 0; i < read.messages.size(); ++i) {
      EXPECT_EQ(read.messages[i].data, written[i].data);
    }
    EXPECT_GE(read.messages.size(), previous);
    previous = read.messages.size();
  }
  EXPECT_EQ(previous, written.size());  // cut in the summary: all read
}

// The byte positions of the chunk records of an intact file, in file order.
std::vector<size_t> ChunkPositions(const std::string& bytes) {
  std::vector<size_t> chunks;
  size_t position = mcap::kMagicSize;
  while (position + 9 <= bytes.size()) {
    uint64_t length;
    std::memcpy(&length, bytes.data() + position + 1, 8);
    if (bytes[position] == mcap::kChunk) chunks.push_back(position);
    if (bytes[position] == mcap::kDataEnd) break;
    position += 9 + length;
  }
  return chunks;
}

TEST(McapTest, FlippedChunkIsSkippedAndNamed) {
  const std::vector<Written> written = Messages(100);
  const std::string path = Write("flipped.mcap", written, SmallChunks("zstd"));
  std::string bytes = Slurp(path);
  const std::vector<size_t> chunks = ChunkPositions(bytes);
  ASSERT_GE(chunks.size(), 3u);
  const size_t chunk = chunks[2];  // the third chunk record
  bytes[chunk + 80] ^= 0x10;       // in its compressed records
  Spit(path, bytes);
  const ReadResult read = ReadAll(path);
  EXPECT_TRUE(read.used_summary);
  EXPECT_TRUE(absl::IsDataLoss(read.status));
  EXPECT_THAT(read.status.message(),
              HasSubstr(absl::StrCat("damaged chunk at byte ", chunk)));
  EXPECT_THAT(read.status.message(), HasSubstr("every intact chunk was read"));
  // One chunk's messages are missing, all others are there in order.
  EXPECT_LT(read.messages.size(), written.size());
  EXPECT_GT(read.messages.size(), written.size() - 15);
  EXPECT_EQ(read.messages.back().data, written.back().data);
}

// Without a summary the reader scans record by record. Chunk records
// overwritten whole with noise (their framing too) are skipped up to the next
// chunk: every message of every other chunk is read, in order.
TEST(McapTest, DamagedChunksWithoutSummaryLoseOnlyTheirMessages) {
  const std::vector<Written> written = Messages(200);
  McapWriter::Options options = SmallChunks("zstd");
  options.write_summary = false;
  const std::string original =
      Slurp(Write("no_summary.mcap", written, options));
  const std::vector<size_t> chunks = ChunkPositions(original);
  ASSERT_GE(chunks.size(), 20u);
  const std::string path = TempDir() + "noise.mcap";
  for (const std::vector<size_t>& damaged :
       std::vector<std::vector<size_t>>{{10}, {3, 10, 17}}) {
    std::string bytes = original;
    std::mt19937 random(7);
    std::vector<std::pair<uint64_t, uint64_t>> lost_times;
    for (const size_t index : damaged) {
      const size_t at = chunks[index];
      uint64_t length, start_time, end_time;
      std::memcpy(&length, original.data() + at + 1, 8);
      std::memcpy(&start_time, original.data() + at + 9, 8);
      std::memcpy(&end_time, original.data() + at + 17, 8);
      lost_times.emplace_back(start_time, end_time);
      for (uint64_t i = 0; i < 9 + length; ++i) {
        bytes[at + i] = static_cast<char>(random());
      }
    }
    Spit(path, bytes);
    const ReadResult read = ReadAll(path);
    EXPECT_FALSE(read.used_summary);
    EXPECT_TRUE(absl::IsDataLoss(read.status)) << read.status;
    EXPECT_THAT(read.status.message(), HasSubstr("up to the next chunk"));
    std::vector<std::vector<uint8_t>> expected, got;
    for (const Written& message : written) {
      bool lost = false;
      for (const auto& [start, end] : lost_times) {
        lost = lost || (message.time >= start && message.time <= end);
      }
      if (!lost) expected.push_back(message.data);
    }
    for (const McapMessage& message : read.messages) {
      got.push_back(message.data);
    }
    EXPECT_LT(expected.size(), written.size());
    EXPECT_EQ(got, expected) << damaged.size() << " damaged chunks";
  }
}

TEST(McapTest, DamagedSummaryFallsBackToTheScan) {
  const std::vector<Written> written = Messages(50);
  const std::string path = Write("summary.mcap", written, SmallChunks("lz4"));
  std::string bytes = Slurp(path);
  uint64_t summary_start;
  std::memcpy(&summary_start, bytes.data() + bytes.size() - 8 - 20, 8);
  bytes[summary_start + 20] ^= 0x01;  // caught by the summary CRC
  Spit(path, bytes);
  const ReadResult read = ReadAll(path);
  EXPECT_TRUE(read.status.ok()) << read.status;
  EXPECT_FALSE(read.used_summary);
  EXPECT_EQ(read.messages.size(), written.size());
}

TEST(McapTest, FlippedBytesNeverCrash) {
  const std::string original =
      Slurp(Write("fuzz.mcap", Messages(40), SmallChunks("zstd")));
  const std::string path = TempDir() + "fuzzed.mcap";
  int errors = 0;
  for (size_t i = 0; i < original.size(); i += 3) {
    std::string bytes = original;
    bytes[i] ^= static_cast<char>(0x41 + i % 7);
    Spit(path, bytes);
    const ReadResult read = ReadAll(path);
    if (!read.status.ok()) {
      ++errors;
      EXPECT_THAT(read.status.message(), HasSubstr(path));
    }
    EXPECT_LE(read.messages.size(), 40u);
  }
  EXPECT_GT(errors, 0);
}

TEST(McapTest, NotMcap) {
  const std::string path = TempDir() + "text.mcap";
  Spit(path, "hello, this is text and not MCAP at all");
  EXPECT_TRUE(absl::IsInvalidArgument(ReadAll(path).status));
  EXPECT_TRUE(absl::IsNotFound(ReadAll(TempDir() + "missing.mcap").status));
  auto writer = McapWriter::Open(TempDir() + "x.mcap", {"brotli"});
  EXPECT_TRUE(absl::IsInvalidArgument(writer.status()));
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
