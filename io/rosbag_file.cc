#include "io/rosbag_file.h"

#include <algorithm>
#include <cstring>
#include <exception>
#include <fstream>
#include <list>
#include <utility>

#include "absl/strings/str_cat.h"
#include "ros/serialization.h"
#include "rosbag/bag.h"
#include "rosbag/chunked_file.h"
#include "rosbag/query.h"
#include "rosbag/view.h"

namespace thermal_slam {
namespace io {
namespace {

// Record op codes of the ROS bag 2.0 format.
constexpr uint8_t kOpMessageData = 0x02;
constexpr uint8_t kOpBagHeader = 0x03;
constexpr uint8_t kOpIndexData = 0x04;
constexpr uint8_t kOpChunk = 0x05;
constexpr uint8_t kOpChunkInfo = 0x06;
constexpr uint8_t kOpConnection = 0x07;

constexpr char kVersion20[] = "#ROSBAG V2.0\n";
constexpr size_t kVersionLineSize = sizeof(kVersion20) - 1;
// Bytes of one index entry (time sec, nsec, offset) and of one chunk info
// entry (connection, count).
constexpr uint32_t kIndexEntrySize = 12;
constexpr uint32_t kChunkInfoEntrySize = 8;
// rosbag writes chunks of about 768 KiB; a chunk claiming more than this when
// decompressed is damage, not data (and must not make us allocate it).
constexpr uint32_t kMaxChunkSize = 1u << 30;
// Record headers hold a few short fields; a longer one is damage.
constexpr uint32_t kMaxRecordHeaderSize = 1u << 20;
// The record headers searched for after damage: "op=" and its byte with its
// length at least, a connection record's topic at most.
constexpr uint32_t kMinSearchedHeaderSize = 8;
constexpr uint32_t kMaxSearchedHeaderSize = 4096;
// Bytes examined per read while searching for the next record.
constexpr uint64_t kSearchWindow = 1u << 20;
// Decompressed chunks the recovery reader keeps while it merges them by time.
constexpr size_t kCachedChunks = 4;

using Fields = std::map<std::string, std::string>;

// A little-endian view of a byte range with bounds checks.
struct ByteRange {
  const uint8_t* data;
  uint64_t size;
};

bool ParseFields(ByteRange header, Fields* fields) {
  uint64_t pos = 0;
  while (pos < header.size) {
    if (header.size - pos < 4) return false;
    uint32_t length;
    std::memcpy(&length, header.data + pos, 4);
    pos += 4;
    if (length > header.size - pos) return false;
    const char* begin = reinterpret_cast<const char*>(header.data + pos);
    const char* equals =
        static_cast<const char*>(std::memchr(begin, '=', length));
    if (equals == nullptr) return false;
    (*fields)[std::string(begin, equals)] =
        std::string(equals + 1, begin + length);
    pos += length;
  }
  return true;
}

template <typename T>
bool GetField(const Fields& fields, const std::string& name, T* value) {
  const auto it = fields.find(name);
  if (it == fields.end() || it->second.size() != sizeof(T)) return false;
  std::memcpy(value, it->second.data(), sizeof(T));
  return true;
}

bool GetTimeField(const Fields& fields, const std::string& name,
                  common::Time* time) {
  uint64_t packed;
  if (!GetField(fields, name, &packed)) return false;
  const uint32_t sec = static_cast<uint32_t>(packed & 0xffffffffu);
  const uint32_t nsec = static_cast<uint32_t>(packed >> 32);
  if (nsec >= 1000000000u) return false;
  *time = common::FromRos(sec, nsec);
  return true;
}

bool GetOp(const Fields& fields, uint8_t* op) {
  return GetField(fields, "op", op);
}

bool IsKnownCompression(const std::string& compression) {
  return compression == rosbag::COMPRESSION_NONE ||
         compression == rosbag::COMPRESSION_BZ2 ||
         compression == rosbag::COMPRESSION_LZ4;
}

// A record read from the file: its header fields and where its data is.
struct FileRecord {
  uint64_t position = 0;
  Fields fields;
  uint8_t op = 0;
  uint64_t data_position = 0;
  uint32_t data_size = 0;
  uint64_t end() const { return data_position + data_size; }
};

// Reads byte ranges and records of one file, with bounds checks. Its errors
// give the position but not the file: the caller names it.
class FileReader {
 public:
  FileReader(const std::string& path, uint64_t size)
      : file_(path, std::ios::binary), size_(size) {}
  bool is_open() const { return file_.is_open(); }
  uint64_t size() const { return size_; }

  absl::Status Read(uint64_t position, uint64_t length, std::string* out) {
    if (position > size_ || length > size_ - position) {
      return absl::DataLossError(
          absl::StrCat("truncated: ", length, " bytes needed at byte ",
                       position, " but the file ends at byte ", size_));
    }
    out->resize(length);
    file_.clear();
    file_.seekg(static_cast<std::streamoff>(position));
    file_.read(out->data(), static_cast<std::streamsize>(length));
    if (!file_) {
      return absl::DataLossError(absl::StrCat("read error at byte ", position));
    }
    return absl::OkStatus();
  }

  // Reads the record at 'position' (its header; the data is left in the
  // file).
  absl::StatusOr<FileRecord> ReadRecord(uint64_t position) {
    FileRecord record;
    record.position = position;
    std::string bytes;
    if (absl::Status s = Read(position, 4, &bytes); !s.ok()) return s;
    uint32_t header_size;
    std::memcpy(&header_size, bytes.data(), 4);
    if (header_size > kMaxRecordHeaderSize) {
      return absl::DataLossError(absl::StrCat("damaged record header at byte ",
                                              position, ": ", header_size,
                                              " header bytes"));
    }
    if (absl::Status s = Read(position + 4, header_size, &bytes); !s.ok()) {
      return s;
    }
    const ByteRange header{reinterpret_cast<const uint8_t*>(bytes.data()),
                           header_size};
    if (!ParseFields(header, &record.fields) ||
        !GetOp(record.fields, &record.op)) {
      return absl::DataLossError(
          absl::StrCat("damaged record header at byte ", position));
    }
    std::string size_bytes;
    if (absl::Status s = Read(position + 4 + header_size, 4, &size_bytes);
        !s.ok()) {
      return s;
    }
    std::memcpy(&record.data_size, size_bytes.data(), 4);
    record.data_position = position + 4 + header_size + 4;
    if (record.data_size > size_ - std::min(size_, record.data_position)) {
      return absl::DataLossError(absl::StrCat(
          "truncated: the record at byte ", position, " has ", record.data_size,
          " bytes of data but the file ends at byte ", size_));
    }
    return record;
  }

 private:
  std::ifstream file_;
  uint64_t size_;
};

absl::StatusOr<BagConnection> ParseConnection(uint64_t position,
                                              const Fields& record_fields,
                                              ByteRange data) {
  Fields connection_header;
  BagConnection connection;
  const auto topic = record_fields.find("topic");
  if (topic == record_fields.end() || !ParseFields(data, &connection_header) ||
      !connection_header.count("type") || !connection_header.count("md5sum")) {
    return absl::DataLossError(
        absl::StrCat("damaged connection record at byte ", position));
  }
  connection.topic = topic->second;
  connection.datatype = connection_header["type"];
  connection.md5sum = connection_header["md5sum"];
  return connection;
}

// Parses the records inside a decompressed chunk: connections (into
// 'connections') and messages. Messages may name connections that are not
// known yet (their record can be in an earlier, damaged chunk).
absl::Status ParseChunkRecords(uint64_t chunk_position,
                               const std::vector<uint8_t>& data,
                               std::map<uint32_t, BagConnection>* connections,
                               BagChunk* chunk) {
  uint64_t pos = 0;
  const auto damaged = [&](const std::string& what) {
    return absl::DataLossError(absl::StrCat(
        "damaged chunk at byte ", chunk_position, ": ", what, " at offset ",
        pos, " of its ", data.size(), " decompressed bytes"));
  };
  while (pos < data.size()) {
    const uint64_t record_offset = pos;
    if (data.size() - pos < 4) return damaged("record cut short");
    uint32_t header_size;
    std::memcpy(&header_size, data.data() + pos, 4);
    pos += 4;
    if (header_size > data.size() - pos)
      return damaged("record header overruns");
    Fields fields;
    uint8_t op = 0;
    if (!ParseFields({data.data() + pos, header_size}, &fields) ||
        !GetOp(fields, &op)) {
      return damaged("unreadable record header");
    }
    pos += header_size;
    if (data.size() - pos < 4) return damaged("record cut short");
    uint32_t data_size;
    std::memcpy(&data_size, data.data() + pos, 4);
    pos += 4;
    if (data_size > data.size() - pos) return damaged("record data overruns");
    const ByteRange record_data{data.data() + pos, data_size};
    uint32_t connection_id = 0;
    if (!GetField(fields, "conn", &connection_id)) {
      return damaged("record without a connection id");
    }
    if (op == kOpConnection) {
      auto connection = ParseConnection(chunk_position, fields, record_data);
      if (!connection.ok()) return damaged("unreadable connection record");
      (*connections)[connection_id] = *connection;
    } else if (op == kOpMessageData) {
      BagMessageRecord message;
      message.connection = connection_id;
      message.offset = static_cast<uint32_t>(record_offset);
      message.size = data_size;
      if (!GetTimeField(fields, "time", &message.time)) {
        return damaged("message record without a valid time");
      }
      chunk->messages.push_back(message);
    } else {
      return damaged(absl::StrCat("unexpected record op ", int{op}));
    }
    pos += data_size;
  }
  return absl::OkStatus();
}

absl::StatusOr<std::vector<uint8_t>> Decompress(const BagChunk& chunk,
                                                const std::string& compressed) {
  if (chunk.compression == rosbag::COMPRESSION_NONE) {
    if (compressed.size() != chunk.uncompressed_size) {
      return absl::DataLossError(
          absl::StrCat("damaged chunk at byte ", chunk.position,
                       ": uncompressed but its size fields disagree"));
    }
    return std::vector<uint8_t>(compressed.begin(), compressed.end());
  }
  rosbag::CompressionType type;
  if (chunk.compression == rosbag::COMPRESSION_BZ2) {
    type = rosbag::compression::BZ2;
  } else if (chunk.compression == rosbag::COMPRESSION_LZ4) {
    type = rosbag::compression::LZ4;
  } else {
    return absl::DataLossError(absl::StrCat("chunk at byte ", chunk.position,
                                            " has unknown compression '",
                                            chunk.compression, "'"));
  }
  std::vector<uint8_t> data(chunk.uncompressed_size);
  try {
    rosbag::ChunkedFile decompressor;
    std::string source = compressed;
    decompressor.decompress(type, data.data(), chunk.uncompressed_size,
                            reinterpret_cast<uint8_t*>(source.data()),
                            static_cast<unsigned int>(source.size()));
  } catch (const std::exception& e) {
    return absl::DataLossError(absl::StrCat("damaged ", chunk.compression,
                                            " chunk at byte ", chunk.position,
                                            ": ", e.what()));
  }
  return data;
}

// The chunk record 'record' read and checked whole: header fields, data
// (decompressed) and the records inside. Connections defined inside are added
// to 'connections' only when the whole chunk is intact.
absl::StatusOr<BagChunk> ReadChunk(
    FileReader& file, const FileRecord& record,
    std::map<uint32_t, BagConnection>* connections) {
  BagChunk chunk;
  chunk.position = record.position;
  chunk.data_position = record.data_position;
  chunk.compressed_size = record.data_size;
  const auto compression = record.fields.find("compression");
  if (compression == record.fields.end() ||
      !GetField(record.fields, "size", &chunk.uncompressed_size) ||
      chunk.uncompressed_size > kMaxChunkSize) {
    return absl::DataLossError(
        absl::StrCat("damaged chunk header at byte ", record.position));
  }
  chunk.compression = compression->second;
  std::string compressed;
  if (absl::Status s =
          file.Read(chunk.data_position, chunk.compressed_size, &compressed);
      !s.ok()) {
    return s;
  }
  absl::StatusOr<std::vector<uint8_t>> data = Decompress(chunk, compressed);
  if (!data.ok()) return data.status();
  std::map<uint32_t, BagConnection> defined;
  if (absl::Status s =
          ParseChunkRecords(record.position, *data, &defined, &chunk);
      !s.ok()) {
    return s;
  }
  connections->insert(defined.begin(), defined.end());
  return chunk;
}

// One entry of an index data record: a message's time and its offset in the
// chunk's data.
struct IndexEntry {
  common::Time time;
  uint32_t offset = 0;
};

// An index data record after a chunk: one connection's entries.
struct IndexRecord {
  uint32_t connection = 0;
  std::vector<IndexEntry> entries;
  uint64_t end = 0;  // where the next record starts
};

absl::StatusOr<IndexRecord> ReadIndexRecord(FileReader& file,
                                            const FileRecord& record) {
  uint32_t version = 0, count = 0;
  IndexRecord index;
  if (!GetField(record.fields, "ver", &version) || version != 1 ||
      !GetField(record.fields, "conn", &index.connection) ||
      !GetField(record.fields, "count", &count) ||
      count > record.data_size / kIndexEntrySize) {
    return absl::DataLossError(
        absl::StrCat("damaged index record at byte ", record.position));
  }
  // librosbag reads 'count' entries and goes on after them, whatever the
  // stored data length says (laser_scan_matcher_demo.bag stores 20 bytes per
  // entry but holds 12): do the same.
  std::string entries;
  const uint32_t entries_size = count * kIndexEntrySize;
  if (absl::Status s = file.Read(record.data_position, entries_size, &entries);
      !s.ok()) {
    return s;
  }
  for (uint32_t i = 0; i < count; ++i) {
    uint32_t sec, nsec;
    IndexEntry entry;
    std::memcpy(&sec, entries.data() + i * kIndexEntrySize, 4);
    std::memcpy(&nsec, entries.data() + i * kIndexEntrySize + 4, 4);
    std::memcpy(&entry.offset, entries.data() + i * kIndexEntrySize + 8, 4);
    if (nsec >= 1000000000u) {
      return absl::DataLossError(absl::StrCat(
          "damaged index record at byte ", record.position, ": entry ", i,
          " has a time of ", nsec, " ns past the second"));
    }
    entry.time = common::FromRos(sec, nsec);
    index.entries.push_back(entry);
  }
  index.end = record.data_position + entries_size;
  return index;
}

// What the index records following a chunk say: per connection, its
// entries; and where those records are.
struct ChunkIndex {
  std::map<uint32_t, std::vector<IndexEntry>> entries;
  uint64_t begin = 0, end = 0;
};

// librosbag reads a message at the offset its index entry gives and reports
// the entry's time: both must be those of a message record of the chunk.
absl::Status CheckIndexAgainstChunk(const BagChunk& chunk,
                                    const ChunkIndex& index) {
  std::map<uint32_t, const BagMessageRecord*> message_at;
  for (const BagMessageRecord& message : chunk.messages) {
    message_at[message.offset] = &message;
  }
  size_t entries = 0;
  for (const auto& [connection, connection_entries] : index.entries) {
    for (const IndexEntry& entry : connection_entries) {
      const auto it = message_at.find(entry.offset);
      if (it == message_at.end() || it->second->connection != connection ||
          it->second->time != entry.time) {
        return absl::DataLossError(absl::StrCat(
            "damaged index of the chunk at byte ", chunk.position,
            ": an entry points at offset ", entry.offset, " at time ",
            common::ToString(entry.time),
            ", which is not a message of connection ", connection, " then"));
      }
    }
    entries += connection_entries.size();
  }
  if (entries != chunk.messages.size()) {
    return absl::DataLossError(absl::StrCat(
        "damaged index of the chunk at byte ", chunk.position, ": ", entries,
        " index entries for ", chunk.messages.size(), " messages"));
  }
  return absl::OkStatus();
}

// A chunk info record of the index section.
struct ChunkInfo {
  uint64_t record_position = 0;
  common::Time start_time, end_time;    // of the chunk's messages
  std::map<uint32_t, uint32_t> counts;  // messages per connection
  int64_t total = 0;
};

// The index section (connection and chunk info records up to the end of the
// file) as far as its records are intact.
struct IndexSection {
  uint64_t position = 0;
  int records = 0;  // intact ones
  uint32_t connection_records = 0;
  std::map<uint32_t, BagConnection> connections;
  std::map<uint64_t, ChunkInfo> chunk_infos;  // by chunk position
  // OK when every record up to the end of the file is intact; else the
  // first damage, at 'damage_position'.
  absl::Status status;
  uint64_t damage_position = 0;
};

absl::Status ParseChunkInfo(const FileRecord& record, const std::string& data,
                            IndexSection* index) {
  uint32_t version = 0, count = 0;
  uint64_t chunk_position = 0;
  ChunkInfo info;
  info.record_position = record.position;
  if (!GetField(record.fields, "ver", &version) || version != 1 ||
      !GetField(record.fields, "chunk_pos", &chunk_position) ||
      !GetTimeField(record.fields, "start_time", &info.start_time) ||
      !GetTimeField(record.fields, "end_time", &info.end_time) ||
      !GetField(record.fields, "count", &count) ||
      uint64_t{count} * kChunkInfoEntrySize != record.data_size ||
      chunk_position >= index->position) {
    return absl::DataLossError(
        absl::StrCat("damaged chunk info record at byte ", record.position));
  }
  for (uint32_t i = 0; i < count; ++i) {
    uint32_t connection, messages;
    std::memcpy(&connection, data.data() + i * kChunkInfoEntrySize, 4);
    std::memcpy(&messages, data.data() + i * kChunkInfoEntrySize + 4, 4);
    info.counts[connection] = messages;
    info.total += messages;
  }
  index->chunk_infos[chunk_position] = std::move(info);
  return absl::OkStatus();
}

absl::Status ParseIndexRecord(FileReader& file, const FileRecord& record,
                              IndexSection* index) {
  std::string data;
  if (absl::Status s = file.Read(record.data_position, record.data_size, &data);
      !s.ok()) {
    return s;
  }
  const ByteRange range{reinterpret_cast<const uint8_t*>(data.data()),
                        data.size()};
  if (record.op == kOpConnection) {
    uint32_t id = 0;
    auto connection = ParseConnection(record.position, record.fields, range);
    if (!connection.ok()) return connection.status();
    if (!GetField(record.fields, "conn", &id)) {
      return absl::DataLossError(
          absl::StrCat("damaged connection record at byte ", record.position));
    }
    index->connections[id] = *connection;
    ++index->connection_records;
    return absl::OkStatus();
  }
  if (record.op == kOpChunkInfo) return ParseChunkInfo(record, data, index);
  return absl::DataLossError(
      absl::StrCat("unexpected record (op ", int{record.op}, ") at byte ",
                   record.position, " in the index section"));
}

IndexSection ParseIndexSection(FileReader& file, uint64_t position) {
  IndexSection index;
  index.position = position;
  while (position < file.size()) {
    absl::StatusOr<FileRecord> record = file.ReadRecord(position);
    absl::Status status = record.status();
    if (status.ok()) status = ParseIndexRecord(file, *record, &index);
    if (!status.ok()) {
      index.status = status;
      index.damage_position = position;
      return index;
    }
    ++index.records;
    position = record->end();
  }
  return index;
}

// Whether 'bytes' start with the header of a record rosbag could have written
// at file position 'position': fields that parse, an op of 'ops', fields of
// the right sizes and data within the file. Damage has to be cut out by such
// a record before it is read and checked whole.
bool IsPlausibleRecord(const uint8_t* bytes, uint64_t available,
                       uint64_t position, uint64_t file_size,
                       const std::vector<uint8_t>& ops) {
  if (available < 4) return false;
  uint32_t header_size;
  std::memcpy(&header_size, bytes, 4);
  if (header_size < kMinSearchedHeaderSize ||
      header_size > kMaxSearchedHeaderSize || available < 8 + header_size) {
    return false;
  }
  Fields fields;
  uint8_t op = 0;
  if (!ParseFields({bytes + 4, header_size}, &fields) || !GetOp(fields, &op) ||
      std::find(ops.begin(), ops.end(), op) == ops.end()) {
    return false;
  }
  uint32_t data_size;
  std::memcpy(&data_size, bytes + 4 + header_size, 4);
  const uint64_t data_position = position + 8 + header_size;
  if (data_position > file_size || data_size > file_size - data_position) {
    return false;
  }
  uint32_t u32 = 0;
  uint64_t u64 = 0;
  switch (op) {
    case kOpChunk:
      return fields.count("compression") &&
             IsKnownCompression(fields["compression"]) &&
             GetField(fields, "size", &u32) && u32 <= kMaxChunkSize &&
             (fields["compression"] != rosbag::COMPRESSION_NONE ||
              u32 == data_size);
    case kOpIndexData:
      return GetField(fields, "ver", &u32) && u32 == 1 &&
             GetField(fields, "conn", &u32) &&
             GetField(fields, "count", &u32) &&
             u32 <= data_size / kIndexEntrySize;
    case kOpConnection:
      return GetField(fields, "conn", &u32) && fields.count("topic");
    case kOpChunkInfo:
      return GetField(fields, "ver", &u32) && u32 == 1 &&
             GetField(fields, "chunk_pos", &u64) && u64 < position &&
             GetField(fields, "count", &u32) &&
             uint64_t{u32} * kChunkInfoEntrySize == data_size;
    default:
      return false;
  }
}

// The first position in [from, end) where a plausible record with one of
// 'ops' starts, or 'end'.
uint64_t FindPlausibleRecord(FileReader& file, uint64_t from, uint64_t end,
                             const std::vector<uint8_t>& ops) {
  std::string window;
  for (uint64_t start = from; start < end; start += kSearchWindow) {
    const uint64_t length = std::min<uint64_t>(
        file.size() - start,
        std::min(end - start, kSearchWindow) + kMaxSearchedHeaderSize + 8);
    if (!file.Read(start, length, &window).ok()) return end;
    const auto* bytes = reinterpret_cast<const uint8_t*>(window.data());
    const uint64_t last = std::min(end - start, kSearchWindow);
    for (uint64_t offset = 0; offset < last; ++offset) {
      if (IsPlausibleRecord(bytes + offset, length - offset, start + offset,
                            file.size(), ops)) {
        return start + offset;
      }
    }
  }
  return end;
}

// Walks the records of a bag, skipping damaged parts, and fills a
// BagFileScan: its intact chunks, connections and damaged parts.
class BagScanner {
 public:
  BagScanner(FileReader* file, BagFileScan* scan)
      : file_(*file), scan_(*scan) {}

  void Scan() {
    chunk_area_end_ = file_.size();
    const uint64_t first_chunk = ReadBagHeader();
    if (index_position_.has_value()) {
      IndexSection index = ParseIndexSection(file_, *index_position_);
      if (index.records > 0) UseIndex(std::move(index));
    }
    ScanChunks(first_chunk);
    CheckIndexSection();
    if (scan_.damage.empty()) CheckIndexAgainstChunks();
    DropMessagesOnUnknownConnections();
    CountLostMessages();
    std::stable_sort(scan_.damage.begin(), scan_.damage.end(),
                     [](const BagDamage& a, const BagDamage& b) {
                       return a.position < b.position;
                     });
  }

 private:
  // Reads the bag header record; returns where the chunks start.
  uint64_t ReadBagHeader() {
    absl::StatusOr<FileRecord> header = file_.ReadRecord(kVersionLineSize);
    uint64_t index_position = 0;
    if (!header.ok() || header->op != kOpBagHeader ||
        !GetField(header->fields, "index_pos", &index_position) ||
        !GetField(header->fields, "conn_count", &connection_count_) ||
        !GetField(header->fields, "chunk_count", &chunk_count_)) {
      no_index_reason_ = "the bag header is damaged";
      return SkipDamage(
          kVersionLineSize,
          header.ok() ? std::optional<uint64_t>(header->end()) : std::nullopt,
          header.ok()
              ? absl::DataLossError(absl::StrCat(
                    "damaged bag header record at byte ", kVersionLineSize))
              : header.status());
    }
    header_intact_ = true;
    if (index_position == 0) {
      no_index_reason_ =
          "the bag header's index position is 0 (a recording that was not "
          "closed; `rosbag reindex` rebuilds the index)";
    } else if (index_position < header->end() ||
               index_position >= file_.size()) {
      no_index_reason_ = absl::StrCat(
          "truncated: the bag header puts the index at byte ", index_position,
          " but the file ends at byte ", file_.size());
    } else {
      index_position_ = index_position;
      no_index_reason_ =
          absl::StrCat("the bag header puts the index at byte ", index_position,
                       " but no intact index record is there");
    }
    return header->end();
  }

  void UseIndex(IndexSection index) {
    chunk_area_end_ = index.position;
    for (const auto& [id, connection] : index.connections) {
      scan_.connections[id] = connection;
    }
    index_ = std::move(index);
  }

  // Chunks, each followed by its index records, up to the index section.
  void ScanChunks(uint64_t position) {
    // The last intact chunk and the damaged part after it, if any, that
    // index records can belong to (indices in scan_.chunks and scan_.damage;
    // -1: none).
    int64_t chunk = -1, damage = -1;
    while (position < chunk_area_end_) {
      absl::StatusOr<FileRecord> record = file_.ReadRecord(position);
      if (!record.ok()) {
        position = SkipDamage(position, std::nullopt, record.status());
      } else if (record->op == kOpChunk) {
        absl::StatusOr<BagChunk> read = ReadIntactChunk(*record);
        if (!read.ok()) {
          position = SkipDamage(position, record->end(), read.status());
        } else {
          scan_.message_count += read->messages.size();
          chunk_indexes_[read->position].begin = record->end();
          chunk_indexes_[read->position].end = record->end();
          scan_.chunks.push_back(std::move(*read));
          chunk = static_cast<int64_t>(scan_.chunks.size()) - 1;
          damage = -1;
          position = record->end();
          continue;
        }
      } else if (record->op == kOpIndexData && (chunk >= 0 || damage >= 0)) {
        absl::StatusOr<IndexRecord> index = ReadIndexRecord(file_, *record);
        if (index.ok() && index->end <= chunk_area_end_) {
          AddIndexRecord(*index, chunk, damage);
          position = index->end;
          continue;
        }
        position =
            SkipDamage(position, std::nullopt,
                       index.ok() ? absl::DataLossError(absl::StrCat(
                                        "the index record at byte ", position,
                                        " overruns the index section"))
                                  : index.status());
      } else if ((record->op == kOpConnection || record->op == kOpChunkInfo) &&
                 !index_.has_value() && AcceptIndexSectionAt(position)) {
        return;
      } else {
        position =
            SkipDamage(position, std::nullopt,
                       absl::DataLossError(absl::StrCat(
                           "unexpected record (op ", int{record->op},
                           ") at byte ", position, " among the chunks")));
      }
      damage = static_cast<int64_t>(scan_.damage.size()) - 1;
    }
  }

  // The chunk record 'record', read and checked whole, within the chunks.
  absl::StatusOr<BagChunk> ReadIntactChunk(const FileRecord& record) {
    if (record.end() > chunk_area_end_) {
      return absl::DataLossError(absl::StrCat(
          "damaged chunk at byte ", record.position, ": its ", record.data_size,
          " bytes of data overrun the index at byte ", chunk_area_end_));
    }
    return ReadChunk(file_, record, &scan_.connections);
  }

  // An index record after a damaged part is the intact chunk's before it if
  // its entries are that chunk's messages; else it counts the messages of the
  // damaged chunk.
  void AddIndexRecord(const IndexRecord& index, int64_t chunk, int64_t damage) {
    if (chunk >= 0 &&
        (damage < 0 || IndexesChunk(index, scan_.chunks[chunk]))) {
      ChunkIndex& chunk_index = chunk_indexes_[scan_.chunks[chunk].position];
      std::vector<IndexEntry>& entries = chunk_index.entries[index.connection];
      entries.insert(entries.end(), index.entries.begin(), index.entries.end());
      chunk_index.end = index.end;
    } else {
      // Counts the messages of the damaged chunk before it.
      indexed_lost_[damage] += index.entries.size();
    }
  }

  static bool IndexesChunk(const IndexRecord& index, const BagChunk& chunk) {
    for (const IndexEntry& entry : index.entries) {
      const auto same = [&](const BagMessageRecord& message) {
        return message.offset == entry.offset && message.time == entry.time &&
               message.connection == index.connection;
      };
      if (std::none_of(chunk.messages.begin(), chunk.messages.end(), same)) {
        return false;
      }
    }
    return true;
  }

  // With the index position unknown: a connection or chunk info record at
  // 'position' starts the index section if every record from there to the
  // end of the file is intact (inside an uncompressed chunk a connection
  // record is followed by messages).
  bool AcceptIndexSectionAt(uint64_t position) {
    IndexSection index = ParseIndexSection(file_, position);
    if (!index.status.ok()) return false;
    UseIndex(std::move(index));
    return true;
  }

  // Records damage from 'position' to the next intact-looking record (the
  // end the damaged record claims if a record starts there, a chunk the index
  // names, a plausible record header found searching) and returns where that
  // is.
  uint64_t SkipDamage(uint64_t position, std::optional<uint64_t> claimed_end,
                      const absl::Status& why) {
    uint64_t bound = chunk_area_end_;
    if (index_.has_value()) {
      const auto next = index_->chunk_infos.upper_bound(position);
      if (next != index_->chunk_infos.end()) {
        bound = std::min(bound, next->first);
      }
    }
    std::vector<uint8_t> ops = {kOpChunk, kOpIndexData};
    if (!index_.has_value()) {
      ops.push_back(kOpConnection);
      ops.push_back(kOpChunkInfo);
    }
    uint64_t next = 0;
    if (claimed_end.has_value() && *claimed_end > position &&
        *claimed_end <= bound &&
        (*claimed_end == bound ||
         NextRecord(*claimed_end, *claimed_end + 1, ops) == *claimed_end)) {
      next = *claimed_end;
    } else {
      next = NextRecord(position + 1, bound, ops);
    }
    BagDamage damage;
    damage.position = position;
    damage.size = next - position;
    damage.reason = std::string(why.message());
    scan_.damage.push_back(std::move(damage));
    return next;
  }

  // The first plausible record with one of 'ops' in [from, bound), or
  // 'bound'. With the index position unknown, a connection or chunk info
  // record counts only where an intact index section starts (one inside an
  // uncompressed chunk is followed by message records).
  uint64_t NextRecord(uint64_t from, uint64_t bound,
                      const std::vector<uint8_t>& ops) {
    while (from < bound) {
      const uint64_t next = FindPlausibleRecord(file_, from, bound, ops);
      if (next == bound || index_.has_value()) return next;
      absl::StatusOr<FileRecord> record = file_.ReadRecord(next);
      if (record.ok() && record->op != kOpConnection &&
          record->op != kOpChunkInfo) {
        return next;
      }
      if (ParseIndexSection(file_, next).status.ok()) return next;
      from = next + 1;
    }
    return bound;
  }

  void AddDamage(uint64_t position, uint64_t end, int64_t messages_lost,
                 std::string reason) {
    BagDamage damage;
    damage.position = position;
    damage.size = end > position ? end - position : 0;
    damage.messages_lost = messages_lost;
    damage.reason = std::move(reason);
    known_lost_.insert(scan_.damage.size());
    scan_.damage.push_back(std::move(damage));
  }

  // A missing or damaged index section loses no message (the chunks hold
  // them), but librosbag cannot be given the file.
  void CheckIndexSection() {
    if (!index_.has_value()) {
      AddDamage(
          file_.size(), file_.size(), 0,
          absl::StrCat("no index section: ", no_index_reason_.empty()
                                                 ? std::string("none found")
                                                 : no_index_reason_));
      return;
    }
    if (!index_->status.ok()) {
      AddDamage(
          index_->damage_position, file_.size(), 0,
          absl::StrCat("damaged index section: ", index_->status.message()));
    }
  }

  // What librosbag relies on: each chunk's index records point at its
  // messages, the index section names every chunk with its counts, and the
  // bag header's counts agree.
  void CheckIndexAgainstChunks() {
    for (const BagChunk& chunk : scan_.chunks) {
      const ChunkIndex& index = chunk_indexes_[chunk.position];
      if (absl::Status s = CheckIndexAgainstChunk(chunk, index); !s.ok()) {
        AddDamage(index.begin, index.end, 0, std::string(s.message()));
        return;
      }
      const auto info = index_->chunk_infos.find(chunk.position);
      if (info == index_->chunk_infos.end() ||
          !ChunkInfoAgrees(info->second, chunk, index)) {
        AddDamage(info == index_->chunk_infos.end()
                      ? index_->position
                      : info->second.record_position,
                  file_.size(), 0,
                  absl::StrCat("damaged index section: its chunk info "
                               "disagrees with the index of the chunk at "
                               "byte ",
                               chunk.position));
        return;
      }
    }
    if (!header_intact_ || index_->connection_records != connection_count_ ||
        index_->chunk_infos.size() != chunk_count_ ||
        chunk_count_ != scan_.chunks.size()) {
      AddDamage(
          index_->position, file_.size(), 0,
          absl::StrCat("the bag header announces ", connection_count_,
                       " connections and ", chunk_count_,
                       " chunks, the index holds ", index_->connection_records,
                       " and ", index_->chunk_infos.size(), " (",
                       scan_.chunks.size(),
                       " chunks in the file); truncated or damaged "
                       "index"));
    }
  }

  // The chunk info's counts are the index's, and its time span the chunk's
  // (librosbag's View skips chunks outside the span it is asked for).
  static bool ChunkInfoAgrees(const ChunkInfo& info, const BagChunk& chunk,
                              const ChunkIndex& index) {
    if (info.counts.size() != index.entries.size()) return false;
    for (const auto& [connection, count] : info.counts) {
      const auto it = index.entries.find(connection);
      if (it == index.entries.end() || it->second.size() != count) {
        return false;
      }
    }
    if (chunk.messages.empty()) return true;
    const auto [first, last] = std::minmax_element(
        chunk.messages.begin(), chunk.messages.end(),
        [](const BagMessageRecord& a, const BagMessageRecord& b) {
          return a.time < b.time;
        });
    return info.start_time == first->time && info.end_time == last->time;
  }

  // A message whose connection record was lost with a damaged part cannot
  // be read (no topic, no type): it is lost too.
  void DropMessagesOnUnknownConnections() {
    for (BagChunk& chunk : scan_.chunks) {
      const auto unknown = [this](const BagMessageRecord& message) {
        return scan_.connections.count(message.connection) == 0;
      };
      const auto first =
          std::remove_if(chunk.messages.begin(), chunk.messages.end(), unknown);
      const int64_t dropped = chunk.messages.end() - first;
      if (dropped == 0) continue;
      chunk.messages.erase(first, chunk.messages.end());
      scan_.message_count -= dropped;
      AddDamage(chunk.position, chunk.position, dropped,
                absl::StrCat("chunk at byte ", chunk.position, ": ", dropped,
                             " messages on connections whose connection "
                             "record was in a damaged part"));
    }
  }

  // Messages lost with each damaged part: those of the chunks the index
  // names inside it, else those its chunk's index records counted.
  void CountLostMessages() {
    const bool complete_index = index_.has_value() && index_->status.ok();
    for (size_t i = 0; i < scan_.damage.size(); ++i) {
      if (known_lost_.count(i)) continue;
      BagDamage& damage = scan_.damage[i];
      int64_t from_index = 0;
      bool named = false;
      if (index_.has_value()) {
        for (auto it = index_->chunk_infos.lower_bound(damage.position);
             it != index_->chunk_infos.end() &&
             it->first < damage.position + std::max<uint64_t>(damage.size, 1);
             ++it) {
          from_index += it->second.total;
          named = true;
        }
      }
      if (named || complete_index) {
        damage.messages_lost = from_index;
      } else if (indexed_lost_.count(i)) {
        damage.messages_lost = indexed_lost_[i];
      }
    }
  }

  FileReader& file_;
  BagFileScan& scan_;
  bool header_intact_ = false;
  uint32_t connection_count_ = 0, chunk_count_ = 0;
  // Where the bag header puts the index section, if that is in the file.
  std::optional<uint64_t> index_position_;
  std::string no_index_reason_;
  std::optional<IndexSection> index_;
  uint64_t chunk_area_end_ = 0;
  std::map<uint64_t, ChunkIndex> chunk_indexes_;  // by chunk position
  // Per damaged part (index in scan_.damage): messages the index records
  // after it count, and the parts whose loss is known already.
  std::map<size_t, int64_t> indexed_lost_;
  std::set<size_t> known_lost_;
};

// Reads an intact bag through librosbag.
class ViewReader : public BagMessageReader {
 public:
  ViewReader(std::string path, const TopicFilter& topic_filter)
      : path_(std::move(path)) {
    bag_.open(path_, rosbag::bagmode::Read);
    boost::function<bool(const rosbag::ConnectionInfo*)> query =
        [topic_filter](const rosbag::ConnectionInfo* info) {
          return topic_filter(info->topic);
        };
    view_ = std::make_unique<rosbag::View>(bag_, query);
    total_ = view_->size();
    it_ = view_->begin();
  }

  absl::StatusOr<std::optional<RawBagMessage>> Next() override {
    try {
      if (index_ > 0) ++it_;
      if (it_ == view_->end()) return std::nullopt;
      const rosbag::MessageInstance& instance = *it_;
      RawBagMessage message;
      message.topic = instance.getTopic();
      message.datatype = instance.getDataType();
      message.md5sum = instance.getMD5Sum();
      const ros::Time time = instance.getTime();
      message.bag_time = common::FromRos(time.sec, time.nsec);
      message.bytes.resize(instance.size());
      ros::serialization::OStream stream(message.bytes.data(),
                                         message.bytes.size());
      instance.write(stream);
      ++index_;
      return message;
    } catch (const std::exception& e) {
      return absl::DataLossError(
          absl::StrCat(path_, ": message #", index_ + 1, ": ", e.what()));
    }
  }
  int64_t total_messages() const override { return total_; }
  const std::vector<BagDamage>& damage() const override { return no_damage_; }

 private:
  std::string path_;
  rosbag::Bag bag_;
  std::unique_ptr<rosbag::View> view_;
  rosbag::View::iterator it_;
  int64_t index_ = 0;
  int64_t total_ = 0;
  const std::vector<BagDamage> no_damage_;
};

// Reads the intact chunks of a damaged bag: their messages merged in time
// order (ties in file order), as librosbag's View gives an intact bag's.
class RecoveryReader : public BagMessageReader {
 public:
  RecoveryReader(BagFileScan scan, const TopicFilter& topic_filter)
      : scan_(std::move(scan)) {
    for (uint32_t c = 0; c < scan_.chunks.size(); ++c) {
      const BagChunk& chunk = scan_.chunks[c];
      for (uint32_t m = 0; m < chunk.messages.size(); ++m) {
        const BagConnection& connection =
            scan_.connections.at(chunk.messages[m].connection);
        if (topic_filter(connection.topic)) {
          order_.push_back({chunk.messages[m].time, c, m});
        }
      }
    }
    std::stable_sort(
        order_.begin(), order_.end(),
        [](const Entry& a, const Entry& b) { return a.time < b.time; });
  }

  absl::StatusOr<std::optional<RawBagMessage>> Next() override {
    if (next_ == order_.size()) return std::nullopt;
    const Entry& entry = order_[next_];
    absl::StatusOr<const std::vector<uint8_t>*> data = ChunkData(entry.chunk);
    if (!data.ok()) return data.status();
    const BagMessageRecord& record =
        scan_.chunks[entry.chunk].messages[entry.message];
    const BagConnection& connection = scan_.connections.at(record.connection);
    RawBagMessage message;
    message.topic = connection.topic;
    message.datatype = connection.datatype;
    message.md5sum = connection.md5sum;
    message.bag_time = record.time;
    // The record at 'offset' was checked by the scan: skip its header to the
    // serialized message.
    const uint8_t* begin = (*data)->data() + record.offset;
    uint32_t header_size;
    std::memcpy(&header_size, begin, 4);
    const uint8_t* payload = begin + 4 + header_size + 4;
    message.bytes.assign(payload, payload + record.size);
    ++next_;
    return message;
  }
  int64_t total_messages() const override { return order_.size(); }
  const std::vector<BagDamage>& damage() const override { return scan_.damage; }

 private:
  struct Entry {
    common::Time time;
    uint32_t chunk;    // in scan_.chunks
    uint32_t message;  // in its messages
  };

  // The decompressed data of chunk 'index', from the last few used.
  absl::StatusOr<const std::vector<uint8_t>*> ChunkData(uint32_t index) {
    for (auto it = cache_.begin(); it != cache_.end(); ++it) {
      if (it->first == index) {
        cache_.splice(cache_.begin(), cache_, it);
        return &cache_.front().second;
      }
    }
    absl::StatusOr<std::vector<uint8_t>> data =
        ReadChunkData(scan_, scan_.chunks[index]);
    if (!data.ok()) return data.status();
    cache_.emplace_front(index, std::move(*data));
    if (cache_.size() > kCachedChunks) cache_.pop_back();
    return &cache_.front().second;
  }

  BagFileScan scan_;
  std::vector<Entry> order_;
  size_t next_ = 0;
  std::list<std::pair<uint32_t, std::vector<uint8_t>>> cache_;
};

}  // namespace

absl::StatusOr<BagFileScan> ScanBagFile(const std::string& path) {
  BagFileScan scan;
  scan.path = path;
  std::ifstream probe(path, std::ios::binary | std::ios::ate);
  if (!probe.is_open()) {
    return absl::NotFoundError(absl::StrCat(path, ": cannot open the file"));
  }
  scan.file_size = static_cast<uint64_t>(probe.tellg());
  probe.close();
  FileReader file(path, scan.file_size);
  // Enough of the first line for any format's version line.
  constexpr uint64_t kVersionProbeSize = 32;
  std::string version;
  if (absl::Status s = file.Read(
          0, std::min<uint64_t>(scan.file_size, kVersionProbeSize), &version);
      !s.ok()) {
    return absl::DataLossError(absl::StrCat(path, ": ", s.message()));
  }
  if (version.rfind("#ROSRECORD", 0) == 0) {
    return absl::UnimplementedError(absl::StrCat(
        path, ": unsupported ROS bag format \"",
        version.substr(0, version.find('\n')),
        "\"; only format 2.0 (\"#ROSBAG V2.0\") is read. Convert it, e.g. "
        "with ROS's `rosbag filter in.bag out.bag True`."));
  }
  if (version.compare(0, kVersionLineSize, kVersion20) != 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        path, ": not a ROS bag (it does not start with \"#ROSBAG V2.0\")"));
  }
  BagScanner(&file, &scan).Scan();
  return scan;
}

absl::StatusOr<std::vector<uint8_t>> ReadChunkData(const BagFileScan& scan,
                                                   const BagChunk& chunk) {
  FileReader file(scan.path, scan.file_size);
  std::string compressed;
  absl::Status status =
      file.Read(chunk.data_position, chunk.compressed_size, &compressed);
  absl::StatusOr<std::vector<uint8_t>> data =
      status.ok() ? Decompress(chunk, compressed)
                  : absl::StatusOr<std::vector<uint8_t>>(status);
  if (!data.ok()) {
    return absl::DataLossError(
        absl::StrCat(scan.path, ": ", data.status().message()));
  }
  return data;
}

absl::StatusOr<std::unique_ptr<BagMessageReader>> OpenBagMessageReader(
    const std::string& path, const TopicFilter& topic_filter) {
  absl::StatusOr<BagFileScan> scan = ScanBagFile(path);
  if (!scan.ok()) return scan.status();
  if (scan->damage.empty()) {
    try {
      return std::unique_ptr<BagMessageReader>(
          std::make_unique<ViewReader>(path, topic_filter));
    } catch (const std::exception& e) {
      BagDamage damage;
      damage.messages_lost = 0;
      damage.reason = absl::StrCat("librosbag cannot open it: ", e.what());
      scan->damage.push_back(std::move(damage));
    }
  }
  return std::unique_ptr<BagMessageReader>(
      std::make_unique<RecoveryReader>(std::move(*scan), topic_filter));
}

}  // namespace io
}  // namespace thermal_slam
