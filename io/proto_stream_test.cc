#include "io/proto_stream.h"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "common/testing/scratch_directory.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proto/state.pb.h"

namespace thermal_slam {
namespace io {
namespace {

using ::testing::HasSubstr;

std::filesystem::path TestFolder(const std::string& name) {
  const std::filesystem::path folder =
      common::testing::ScratchDirectory("proto_stream_test") / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

std::string ReadBytes(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  std::stringstream buffer;
  buffer << stream.rdbuf();
  return buffer.str();
}

void WriteBytes(const std::string& path, const std::string& bytes) {
  // A new file rather than a truncated one: ext4 (auto_da_alloc) flushes a
  // truncated-and-rewritten file on close, which made the damage loops slow.
  std::filesystem::remove(path);
  std::ofstream stream(path, std::ios::binary | std::ios::trunc);
  stream.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::vector<std::string> FolderEntries(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// A small state: a header, session metadata and a thermal map of 'num_points'
// points whose values depend on 'generation'.
std::vector<proto::StateRecord> MakeRecords(int num_points, int generation) {
  std::vector<proto::StateRecord> records(3);
  records[0].mutable_header()->set_content_version(1);
  records[0].mutable_header()->set_software_version("0.1.0");
  proto::SessionMetadata* session = records[1].mutable_session();
  session->set_site_name("site_floor");
  session->set_start_time_ns(1700000000000000000 + generation);
  session->set_hours_since_pour(24.0);
  session->add_inputs("site_floor_24h.bag");
  proto::ThermalMapState* map = records[2].mutable_thermal_map();
  for (int i = 0; i < num_points; ++i) {
    map->add_xyz(0.01f * i);
    map->add_xyz(2.0f - 0.003f * i);
    map->add_xyz(0.5f + 0.0001f * (i % 17));
    map->add_normal_xy(1.f);
    map->add_normal_xy(0.f);
    map->add_temperature(20.f + 0.1f * ((i * 7 + generation) % 50));
    map->add_standard_deviation(0.2f);
    map->add_num_views(1 + i % 4);
    map->add_first_time_ns(1700000000000000000 + i);
    map->add_last_time_ns(1700000000000000000 + 2 * i);
    map->add_viewpoint_baseline(0.3f);
  }
  return records;
}

absl::Status WriteRecords(const std::string& path,
                          const std::vector<proto::StateRecord>& records) {
  ProtoStreamWriter writer(path);
  for (const proto::StateRecord& record : records) {
    if (absl::Status status = writer.WriteProto(record); !status.ok()) {
      return status;
    }
  }
  return writer.Close();
}

// Reads every record of 'path'; the status of the first failure otherwise.
absl::StatusOr<std::vector<proto::StateRecord>> ReadRecords(
    const std::string& path,
    std::vector<proto::StateRecord>* accepted = nullptr) {
  absl::StatusOr<std::unique_ptr<ProtoStreamReader>> reader =
      ProtoStreamReader::Open(path);
  if (!reader.ok()) return reader.status();
  std::vector<proto::StateRecord> records;
  while (true) {
    proto::StateRecord record;
    absl::StatusOr<bool> more = (*reader)->ReadProto(&record);
    if (!more.ok()) return more.status();
    if (!*more) break;
    records.push_back(record);
    if (accepted != nullptr) accepted->push_back(record);
  }
  // At the end, reading again still says "end".
  proto::StateRecord record;
  absl::StatusOr<bool> again = (*reader)->ReadProto(&record);
  if (!again.ok() || *again) {
    return absl::InternalError("ReadProto after the end did not say end");
  }
  return records;
}

void ExpectSameRecords(const std::vector<proto::StateRecord>& actual,
                       const std::vector<proto::StateRecord>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (size_t i = 0; i < actual.size(); ++i) {
    EXPECT_EQ(actual[i].SerializeAsString(), expected[i].SerializeAsString())
        << "record " << i;
  }
}

uint32_t LittleEndian32(const std::string& bytes, size_t offset) {
  uint32_t value = 0;
  for (int i = 3; i >= 0; --i) {
    value = (value << 8) | static_cast<unsigned char>(bytes[offset + i]);
  }
  return value;
}

uint64_t LittleEndian64(const std::string& bytes, size_t offset) {
  uint64_t value = 0;
  for (int i = 7; i >= 0; --i) {
    value = (value << 8) | static_cast<unsigned char>(bytes[offset + i]);
  }
  return value;
}

std::string Uint32Bytes(uint32_t value) {
  std::string bytes;
  for (int i = 0; i < 4; ++i)
    bytes.push_back(static_cast<char>(value >> (8 * i)));
  return bytes;
}

std::string Uint64Bytes(uint64_t value) {
  std::string bytes;
  for (int i = 0; i < 8; ++i)
    bytes.push_back(static_cast<char>(value >> (8 * i)));
  return bytes;
}

uint32_t Crc(const std::string& bytes) {
  return crc32(0, reinterpret_cast<const Bytef*>(bytes.data()), bytes.size());
}

// Builds a file by hand from raw record bodies (independently of the writer),
// with a correct end marker unless told otherwise.
std::string HandMadeFile(const std::vector<std::string>& bodies,
                         uint64_t claimed_count) {
  std::string file(kProtoStreamMagic, sizeof(kProtoStreamMagic));
  file += Uint32Bytes(kProtoStreamFormatVersion);
  for (const std::string& body : bodies) {
    file += Uint64Bytes(body.size()) + Uint32Bytes(Crc(body)) + body;
  }
  file += Uint64Bytes(kProtoStreamEndMarker) + Uint64Bytes(claimed_count);
  file += Uint32Bytes(Crc(file));
  return file;
}

std::string Compress(const std::string& bytes) {
  uLongf size = compressBound(bytes.size());
  std::string out(size, '\0');
  compress2(reinterpret_cast<Bytef*>(out.data()), &size,
            reinterpret_cast<const Bytef*>(bytes.data()), bytes.size(), 6);
  out.resize(size);
  return out;
}

TEST(ProtoStreamTest, RecordsReadFirstAndDecodedLaterAreTheSame) {
  const std::string path =
      (TestFolder("two_steps") / "state.pbstream").string();
  const std::vector<proto::StateRecord> records = MakeRecords(500, 3);
  ASSERT_TRUE(WriteRecords(path, records).ok());
  // Via the frames: each encoded record is what WriteProto appends.
  for (const proto::StateRecord& record : records) {
    const absl::StatusOr<std::string> frame =
        ProtoStreamWriter::EncodeRecord(record);
    ASSERT_TRUE(frame.ok()) << frame.status();
    EXPECT_TRUE(absl::StrContains(ReadBytes(path), *frame));
  }
  absl::StatusOr<std::unique_ptr<ProtoStreamReader>> reader =
      ProtoStreamReader::Open(path);
  ASSERT_TRUE(reader.ok()) << reader.status();
  std::vector<ProtoStreamRecord> frames(records.size());
  for (ProtoStreamRecord& frame : frames) {
    const absl::StatusOr<bool> more = (*reader)->ReadRecord(&frame);
    ASSERT_TRUE(more.ok() && *more) << more.status();
  }
  ProtoStreamRecord after_the_end;
  const absl::StatusOr<bool> end = (*reader)->ReadRecord(&after_the_end);
  ASSERT_TRUE(end.ok()) << end.status();
  EXPECT_FALSE(*end);
  // Decoded in reverse order, after the end marker.
  std::string scratch;
  for (size_t i = records.size(); i-- > 0;) {
    EXPECT_EQ(frames[i].index, i);
    proto::StateRecord decoded;
    ASSERT_TRUE((*reader)->DecodeRecord(frames[i], &decoded, &scratch).ok());
    EXPECT_EQ(decoded.SerializeAsString(), records[i].SerializeAsString())
        << "record " << i;
  }
  // A damaged frame's error names the file and its own record and offset.
  ProtoStreamRecord damaged = frames[2];
  damaged.compressed[damaged.size / 2] ^= 0x5a;
  proto::StateRecord decoded;
  const absl::Status status =
      (*reader)->DecodeRecord(damaged, &decoded, &scratch);
  EXPECT_FALSE(status.ok());
  EXPECT_THAT(
      std::string(status.message()),
      HasSubstr(absl::StrCat(path, ": record 2 at byte ", frames[2].offset)));
}

TEST(ProtoStreamTest, RoundTrip) {
  const std::string path =
      (TestFolder("round_trip") / "state.pbstream").string();
  const std::vector<proto::StateRecord> records = MakeRecords(500, 0);
  ASSERT_TRUE(WriteRecords(path, records).ok());
  absl::StatusOr<std::unique_ptr<ProtoStreamReader>> reader =
      ProtoStreamReader::Open(path);
  ASSERT_TRUE(reader.ok()) << reader.status();
  EXPECT_EQ((*reader)->format_version(), kProtoStreamFormatVersion);
  absl::StatusOr<std::vector<proto::StateRecord>> read = ReadRecords(path);
  ASSERT_TRUE(read.ok()) << read.status();
  ExpectSameRecords(*read, records);
  EXPECT_EQ((*read)[2].thermal_map().temperature_size(), 500);
  EXPECT_EQ(FolderEntries(std::filesystem::path(path).parent_path()),
            std::vector<std::string>{"state.pbstream"});
}

TEST(ProtoStreamTest, NoRecordsIsAValidFile) {
  const std::string path =
      (TestFolder("no_records") / "state.pbstream").string();
  ASSERT_TRUE(WriteRecords(path, {}).ok());
  absl::StatusOr<std::vector<proto::StateRecord>> read = ReadRecords(path);
  ASSERT_TRUE(read.ok()) << read.status();
  EXPECT_TRUE(read->empty());
  EXPECT_EQ(ReadBytes(path).size(), 12u + 20u);
}

TEST(ProtoStreamTest, SameMessagesGiveSameBytes) {
  const std::filesystem::path folder = TestFolder("deterministic");
  const std::vector<proto::StateRecord> records = MakeRecords(300, 3);
  ASSERT_TRUE(WriteRecords((folder / "a").string(), records).ok());
  // A copy built again from scratch, and a parse of the first file.
  ASSERT_TRUE(WriteRecords((folder / "b").string(), MakeRecords(300, 3)).ok());
  absl::StatusOr<std::vector<proto::StateRecord>> parsed =
      ReadRecords((folder / "a").string());
  ASSERT_TRUE(parsed.ok());
  ASSERT_TRUE(WriteRecords((folder / "c").string(), *parsed).ok());
  const std::string a = ReadBytes((folder / "a").string());
  EXPECT_EQ(a, ReadBytes((folder / "b").string()));
  EXPECT_EQ(a, ReadBytes((folder / "c").string()));
  // Different content gives different bytes.
  ASSERT_TRUE(WriteRecords((folder / "d").string(), MakeRecords(300, 4)).ok());
  EXPECT_NE(a, ReadBytes((folder / "d").string()));
}

// The bytes are exactly the documented layout, checked with zlib directly.
TEST(ProtoStreamTest, LayoutIsAsDocumented) {
  const std::string path = (TestFolder("layout") / "state.pbstream").string();
  const std::vector<proto::StateRecord> records = MakeRecords(50, 1);
  ASSERT_TRUE(WriteRecords(path, records).ok());
  const std::string bytes = ReadBytes(path);
  ASSERT_GE(bytes.size(), 12u + 20u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89TSLAM\r\n", 8));
  EXPECT_EQ(LittleEndian32(bytes, 8), 1u);
  size_t offset = 12;
  for (const proto::StateRecord& record : records) {
    const uint64_t size = LittleEndian64(bytes, offset);
    const uint32_t crc = LittleEndian32(bytes, offset + 8);
    const std::string body = bytes.substr(offset + 12, size);
    EXPECT_EQ(crc, Crc(body));
    std::string inflated(1 << 16, '\0');
    uLongf inflated_size = inflated.size();
    ASSERT_EQ(
        uncompress(reinterpret_cast<Bytef*>(inflated.data()), &inflated_size,
                   reinterpret_cast<const Bytef*>(body.data()), body.size()),
        Z_OK);
    inflated.resize(inflated_size);
    proto::StateRecord parsed;
    ASSERT_TRUE(parsed.ParseFromString(inflated));
    EXPECT_EQ(parsed.SerializeAsString(), record.SerializeAsString());
    offset += 12 + size;
  }
  ASSERT_EQ(offset + 20, bytes.size());
  EXPECT_EQ(LittleEndian64(bytes, offset), ~uint64_t{0});
  EXPECT_EQ(LittleEndian64(bytes, offset + 8), records.size());
  EXPECT_EQ(LittleEndian32(bytes, offset + 16),
            Crc(bytes.substr(0, offset + 16)));
}

TEST(ProtoStreamTest, EveryTruncationIsAnError) {
  const std::filesystem::path folder = TestFolder("truncation");
  const std::string path = (folder / "state.pbstream").string();
  const std::vector<proto::StateRecord> records = MakeRecords(20, 0);
  ASSERT_TRUE(WriteRecords(path, records).ok());
  const std::string bytes = ReadBytes(path);
  const std::string cut = (folder / "cut.pbstream").string();
  for (size_t size = 0; size < bytes.size(); ++size) {
    WriteBytes(cut, bytes.substr(0, size));
    std::vector<proto::StateRecord> accepted;
    absl::StatusOr<std::vector<proto::StateRecord>> read =
        ReadRecords(cut, &accepted);
    ASSERT_FALSE(read.ok()) << "accepted a file cut at " << size;
    EXPECT_THAT(read.status().message(), HasSubstr(cut)) << size;
    EXPECT_TRUE(absl::IsDataLoss(read.status()) ||
                absl::IsInvalidArgument(read.status()))
        << read.status();
    // What was returned before the error is a prefix of the real records.
    ASSERT_LE(accepted.size(), records.size());
    for (size_t i = 0; i < accepted.size(); ++i) {
      EXPECT_EQ(accepted[i].SerializeAsString(),
                records[i].SerializeAsString());
    }
  }
  WriteBytes(cut, bytes.substr(0, bytes.size() - 20));
  EXPECT_THAT(ReadRecords(cut).status().message(),
              HasSubstr("without the end marker"));
  WriteBytes(cut, "");
  EXPECT_THAT(ReadRecords(cut).status().message(), HasSubstr("is empty"));
}

TEST(ProtoStreamTest, EverySingleByteFlipIsAnError) {
  const std::filesystem::path folder = TestFolder("flips");
  const std::string path = (folder / "state.pbstream").string();
  const std::vector<proto::StateRecord> records = MakeRecords(20, 0);
  ASSERT_TRUE(WriteRecords(path, records).ok());
  const std::string bytes = ReadBytes(path);
  const std::string flipped_path = (folder / "flipped.pbstream").string();
  int crc_errors = 0;
  for (size_t position = 0; position < bytes.size(); ++position) {
    for (const unsigned char mask : {0x01, 0x80, 0xff}) {
      std::string flipped = bytes;
      flipped[position] = static_cast<char>(flipped[position] ^ mask);
      WriteBytes(flipped_path, flipped);
      std::vector<proto::StateRecord> accepted;
      absl::StatusOr<std::vector<proto::StateRecord>> read =
          ReadRecords(flipped_path, &accepted);
      ASSERT_FALSE(read.ok())
          << "accepted a flip of byte " << position << " by " << int{mask};
      EXPECT_THAT(read.status().message(), HasSubstr(flipped_path));
      if (absl::StrContains(read.status().message(), "CRC-32 mismatch")) {
        ++crc_errors;
      }
      ASSERT_LE(accepted.size(), records.size());
      for (size_t i = 0; i < accepted.size(); ++i) {
        EXPECT_EQ(accepted[i].SerializeAsString(),
                  records[i].SerializeAsString())
            << "byte " << position;
      }
    }
  }
  // Flips inside compressed bodies are caught by the record CRC, not by zlib
  // or protobuf by luck.
  EXPECT_GT(crc_errors, static_cast<int>(bytes.size()));
}

TEST(ProtoStreamTest, FlipInsideABodyNamesTheRecordAndOffset) {
  const std::filesystem::path folder = TestFolder("flip_body");
  const std::string path = (folder / "state.pbstream").string();
  ASSERT_TRUE(WriteRecords(path, MakeRecords(20, 0)).ok());
  std::string bytes = ReadBytes(path);
  const uint64_t first_size = LittleEndian64(bytes, 12);
  const size_t second = 12 + 12 + first_size;
  bytes[second + 12 + 3] ^= 0x10;
  WriteBytes(path, bytes);
  const absl::Status status = ReadRecords(path).status();
  EXPECT_TRUE(absl::IsDataLoss(status));
  EXPECT_THAT(status.message(),
              HasSubstr(absl::StrCat(path, ": record 1 at byte ", second,
                                     ": CRC-32 mismatch")));
}

TEST(ProtoStreamTest, WrongMagicSaysSo) {
  const std::string path = (TestFolder("magic") / "map.png").string();
  WriteBytes(path, std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  const absl::Status status = ProtoStreamReader::Open(path).status();
  EXPECT_TRUE(absl::IsInvalidArgument(status));
  EXPECT_THAT(status.message(), HasSubstr(path));
  EXPECT_THAT(status.message(),
              HasSubstr("not a thermal_slam state file: wrong magic number"));
  WriteBytes(path, "abc");
  EXPECT_THAT(ProtoStreamReader::Open(path).status().message(),
              HasSubstr("wrong magic number"));
}

TEST(ProtoStreamTest, FutureVersionSaysToUpgrade) {
  const std::string path = (TestFolder("version") / "state.pbstream").string();
  ASSERT_TRUE(WriteRecords(path, MakeRecords(5, 0)).ok());
  std::string bytes = ReadBytes(path);
  bytes.replace(8, 4, Uint32Bytes(kProtoStreamFormatVersion + 1));
  WriteBytes(path, bytes);
  const absl::Status status = ProtoStreamReader::Open(path).status();
  EXPECT_TRUE(absl::IsInvalidArgument(status));
  EXPECT_THAT(status.message(), HasSubstr(path));
  EXPECT_THAT(status.message(),
              HasSubstr("format version 2, newer than this thermal_slam "
                        "supports (format version 1): upgrade thermal_slam"));
}

TEST(ProtoStreamTest, EmptyAndMissingFilesSaySo) {
  const std::filesystem::path folder = TestFolder("empty");
  const std::string path = (folder / "state.pbstream").string();
  WriteBytes(path, "");
  const absl::Status status = ProtoStreamReader::Open(path).status();
  EXPECT_TRUE(absl::IsInvalidArgument(status));
  EXPECT_THAT(status.message(), HasSubstr(path + " is empty (0 bytes)"));
  const std::string missing = (folder / "missing.pbstream").string();
  const absl::Status missing_status = ProtoStreamReader::Open(missing).status();
  EXPECT_TRUE(absl::IsNotFound(missing_status));
  EXPECT_THAT(missing_status.message(), HasSubstr(missing));
  EXPECT_FALSE(ProtoStreamReader::Open(folder.string()).ok());
}

TEST(ProtoStreamTest, AbsurdLengthIsRejectedBeforeAllocating) {
  const std::string path = (TestFolder("absurd") / "state.pbstream").string();
  std::string file(kProtoStreamMagic, sizeof(kProtoStreamMagic));
  file += Uint32Bytes(kProtoStreamFormatVersion);
  file += Uint64Bytes(uint64_t{1} << 62) + Uint32Bytes(0) + "tiny";
  WriteBytes(path, file);
  const absl::Status status = ReadRecords(path).status();
  EXPECT_TRUE(absl::IsDataLoss(status));
  EXPECT_THAT(
      status.message(),
      HasSubstr("record 0 at byte 12: record length 4611686018427387904 "
                "bytes exceeds the 4 bytes left"));
}

TEST(ProtoStreamTest, ValidCrcButBadContentIsAnError) {
  const std::string path = (TestFolder("content") / "state.pbstream").string();
  const std::string good = Compress(MakeRecords(3, 0)[0].SerializeAsString());
  // zlib failure behind a correct CRC.
  WriteBytes(path, HandMadeFile({good, "not a zlib stream"}, 2));
  EXPECT_THAT(
      ReadRecords(path).status().message(),
      HasSubstr("record 1 at byte " + std::to_string(12 + 12 + good.size()) +
                ": zlib error"));
  // A zlib stream cut short.
  WriteBytes(path, HandMadeFile({good.substr(0, good.size() - 3)}, 1));
  EXPECT_THAT(ReadRecords(path).status().message(), HasSubstr("record 0"));
  EXPECT_FALSE(ReadRecords(path).ok());
  // Bytes after the zlib stream inside the record.
  WriteBytes(path, HandMadeFile({good + "xx"}, 1));
  EXPECT_THAT(ReadRecords(path).status().message(),
              HasSubstr("bytes after the end of the zlib stream"));
  // A message protobuf cannot parse (a field with wire type 7).
  WriteBytes(path, HandMadeFile({Compress("\x0f\x01\x02")}, 1));
  EXPECT_THAT(ReadRecords(path).status().message(),
              HasSubstr("record 0 at byte 12: cannot parse 3 bytes as "
                        "thermal_slam.proto.StateRecord"));
  // The end marker's count disagrees.
  WriteBytes(path, HandMadeFile({good}, 2));
  EXPECT_THAT(ReadRecords(path).status().message(),
              HasSubstr("end marker says 2 records, the file holds 1"));
  // Bytes after the end marker.
  WriteBytes(path, HandMadeFile({good}, 1) + "extra");
  EXPECT_THAT(ReadRecords(path).status().message(),
              HasSubstr("5 unexpected bytes after the end marker"));
  // And the hand-made file itself is accepted.
  WriteBytes(path, HandMadeFile({good}, 1));
  EXPECT_TRUE(ReadRecords(path).ok());
}

TEST(ProtoStreamTest, UnclosedOrFailedWriterLeavesNothing) {
  const std::filesystem::path folder = TestFolder("unclosed");
  const std::string path = (folder / "state.pbstream").string();
  {
    ProtoStreamWriter writer(path);
    ASSERT_TRUE(writer.WriteProto(MakeRecords(10, 0)[2]).ok());
    EXPECT_EQ(FolderEntries(folder).size(), 1u);  // the temporary file
    EXPECT_FALSE(std::filesystem::exists(path));
  }
  EXPECT_TRUE(FolderEntries(folder).empty());
  // A folder that does not exist: the error comes from every call.
  ProtoStreamWriter writer((folder / "missing" / "state.pbstream").string());
  const absl::Status status = writer.WriteProto(MakeRecords(1, 0)[0]);
  EXPECT_FALSE(status.ok());
  EXPECT_THAT(status.message(), HasSubstr("missing"));
  EXPECT_FALSE(writer.Close().ok());
  EXPECT_TRUE(FolderEntries(folder).empty());
}

// Writes generation 'generation' of a ~1 MB state over 'path' and exits: 0
// after a successful Close, 1 after a failure (with the temporary file gone),
// 2 if a failure left a temporary file behind.
[[noreturn]] void WriteInChild(const std::string& path, int generation,
                               int num_points) {
  const std::filesystem::path folder =
      std::filesystem::path(path).parent_path();
  absl::Status status = WriteRecords(path, MakeRecords(num_points, generation));
  if (status.ok()) _exit(0);
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().filename().string().find(".tmp.") != std::string::npos) {
      _exit(2);
    }
  }
  _exit(1);
}

// The generation of an intact file (every record agrees), or -1.
int GenerationOf(const std::string& path, int num_points) {
  absl::StatusOr<std::vector<proto::StateRecord>> read = ReadRecords(path);
  if (!read.ok()) {
    ADD_FAILURE() << read.status();
    return -1;
  }
  if (read->size() != 3) return -1;
  const int generation = static_cast<int>((*read)[1].session().start_time_ns() -
                                          1700000000000000000);
  const std::vector<proto::StateRecord> expected =
      MakeRecords(num_points, generation);
  for (size_t i = 0; i < expected.size(); ++i) {
    if ((*read)[i].SerializeAsString() != expected[i].SerializeAsString()) {
      return -1;
    }
  }
  return generation;
}

TEST(ProtoStreamTest, WriteFailureLeavesOldFileIntact) {
  const std::filesystem::path folder = TestFolder("write_failure");
  const std::string path = (folder / "state.pbstream").string();
  constexpr int kNumPoints = 5000;
  ASSERT_TRUE(WriteRecords(path, MakeRecords(kNumPoints, 0)).ok());
  const std::string old_bytes = ReadBytes(path);
  // A full disk, simulated by a file size limit in a child process: writes past
  // the limit fail with EFBIG (SIGXFSZ ignored), at several points of the file.
  for (const rlim_t limit : {rlim_t{0}, rlim_t{11}, rlim_t{100}, rlim_t{5000},
                             rlim_t{old_bytes.size() - 1}}) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      signal(SIGXFSZ, SIG_IGN);
      const struct rlimit rlimit = {limit, limit};
      setrlimit(RLIMIT_FSIZE, &rlimit);
      WriteInChild(path, 1, kNumPoints);
    }
    int wait_status = 0;
    ASSERT_EQ(waitpid(child, &wait_status, 0), child);
    ASSERT_TRUE(WIFEXITED(wait_status));
    EXPECT_EQ(WEXITSTATUS(wait_status), 1) << "limit " << limit;
    EXPECT_EQ(ReadBytes(path), old_bytes) << "limit " << limit;
    EXPECT_EQ(GenerationOf(path, kNumPoints), 0);
    EXPECT_EQ(FolderEntries(folder),
              std::vector<std::string>{"state.pbstream"});
  }
}

TEST(ProtoStreamTest, KilledWriterLeavesOldOrNewFileIntact) {
  const std::filesystem::path folder = TestFolder("killed");
  const std::string path = (folder / "state.pbstream").string();
  constexpr int kNumPoints = 20000;  // about 1 MB of records
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(WriteRecords(path, MakeRecords(kNumPoints, 0)).ok());
  const double write_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  std::mt19937 random(42);
  std::uniform_real_distribution<double> delay(0.0, 1.5 * write_seconds);
  int current = 0;
  int killed_before_done = 0;
  constexpr int kRuns = 16;
  for (int run = 1; run <= kRuns; ++run) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) WriteInChild(path, run, kNumPoints);
    ::usleep(static_cast<useconds_t>(delay(random) * 1e6));
    ::kill(child, SIGKILL);
    int wait_status = 0;
    ASSERT_EQ(waitpid(child, &wait_status, 0), child);
    if (WIFSIGNALED(wait_status)) ++killed_before_done;
    // Either the old generation or, if the rename happened, the new one.
    const int generation = GenerationOf(path, kNumPoints);
    ASSERT_TRUE(generation == current || generation == run)
        << "run " << run << ": found generation " << generation;
    current = generation;
    // Nothing but the state and killed writers' hidden temporary files.
    for (const std::string& name : FolderEntries(folder)) {
      if (name == "state.pbstream") continue;
      EXPECT_EQ(name.rfind(".state.pbstream.tmp.", 0), 0u) << name;
      std::filesystem::remove(folder / name);
    }
  }
  EXPECT_GT(killed_before_done, 0);
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
