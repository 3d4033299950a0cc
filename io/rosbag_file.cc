#include "io/rosbag_file.h"

#include <cstring>
#include <exception>
#include <fstream>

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

// A record read from the file: its header fields and where its data is.
struct FileRecord {
  uint64_t position = 0;
  Fields fields;
  uint8_t op = 0;
  uint64_t data_position = 0;
  uint32_t data_size = 0;
};

class FileReader {
 public:
  FileReader(const std::string& path, uint64_t size)
      : path_(path), file_(path, std::ios::binary), size_(size) {}
  bool is_open() const { return file_.is_open(); }
  uint64_t size() const { return size_; }

  absl::Status Read(uint64_t position, uint64_t length, std::string* out) {
    if (position > size_ || length > size_ - position) {
      return absl::DataLossError(
          absl::StrCat(path_, ": truncated: ", length, " bytes needed at byte ",
                       position, " but the file ends at byte ", size_));
    }
    out->resize(length);
    file_.clear();
    file_.seekg(static_cast<std::streamoff>(position));
    file_.read(out->data(), static_cast<std::streamsize>(length));
    if (!file_) {
      return absl::DataLossError(
          absl::StrCat(path_, ": read error at byte ", position));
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
    if (absl::Status s = Read(position + 4, header_size, &bytes); !s.ok()) {
      return s;
    }
    const ByteRange header{reinterpret_cast<const uint8_t*>(bytes.data()),
                           header_size};
    if (!ParseFields(header, &record.fields) ||
        !GetOp(record.fields, &record.op)) {
      return absl::DataLossError(
          absl::StrCat(path_, ": damaged record header at byte ", position));
    }
    std::string size_bytes;
    if (absl::Status s = Read(position + 4 + header_size, 4, &size_bytes);
        !s.ok()) {
      return s;
    }
    std::memcpy(&record.data_size, size_bytes.data(), 4);
    record.data_position = position + 4 + header_size + 4;
    if (record.data_size > size_ - std::min(size_, record.data_position)) {
      return absl::DataLossError(
          absl::StrCat(path_, ": truncated: the record at byte ", position,
                       " has ", record.data_size,
                       " bytes of data but the file ends at byte ", size_));
    }
    return record;
  }

 private:
  std::string path_;
  std::ifstream file_;
  uint64_t size_;
};

absl::StatusOr<BagConnection> ParseConnection(const std::string& path,
                                              uint64_t position,
                                              const Fields& record_fields,
                                              ByteRange data) {
  Fields connection_header;
  BagConnection connection;
  const auto topic = record_fields.find("topic");
  if (topic == record_fields.end() || !ParseFields(data, &connection_header) ||
      !connection_header.count("type") || !connection_header.count("md5sum")) {
    return absl::DataLossError(
        absl::StrCat(path, ": damaged connection record at byte ", position));
  }
  connection.topic = topic->second;
  connection.datatype = connection_header["type"];
  connection.md5sum = connection_header["md5sum"];
  return connection;
}

// Parses the records inside a decompressed chunk: connections and messages.
absl::Status ParseChunkRecords(const std::string& path, uint64_t chunk_position,
                               const std::vector<uint8_t>& data,
                               BagFileScan* scan, BagChunk* chunk) {
  uint64_t pos = 0;
  const auto damaged = [&](const std::string& what) {
    return absl::DataLossError(absl::StrCat(
        path, ": damaged chunk at byte ", chunk_position, ": ", what,
        " at offset ", pos, " of its ", data.size(), " decompressed bytes"));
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
      auto connection =
          ParseConnection(path, chunk_position, fields, record_data);
      if (!connection.ok()) return damaged("unreadable connection record");
      scan->connections[connection_id] = *connection;
    } else if (op == kOpMessageData) {
      BagMessageRecord message;
      message.connection = connection_id;
      message.offset = static_cast<uint32_t>(record_offset);
      message.size = data_size;
      if (!GetTimeField(fields, "time", &message.time)) {
        return damaged("message record without a valid time");
      }
      if (!scan->connections.count(connection_id)) {
        return damaged(
            absl::StrCat("message on unknown connection ", connection_id));
      }
      chunk->messages.push_back(message);
    } else {
      return damaged(absl::StrCat("unexpected record op ", int{op}));
    }
    pos += data_size;
  }
  return absl::OkStatus();
}

absl::StatusOr<std::vector<uint8_t>> Decompress(const std::string& path,
                                                const BagChunk& chunk,
                                                const std::string& compressed) {
  std::vector<uint8_t> data(chunk.uncompressed_size);
  if (chunk.compression == rosbag::COMPRESSION_NONE) {
    if (compressed.size() != chunk.uncompressed_size) {
      return absl::DataLossError(
          absl::StrCat(path, ": damaged chunk at byte ", chunk.position,
                       ": uncompressed but its size fields disagree"));
    }
    std::memcpy(data.data(), compressed.data(), compressed.size());
    return data;
  }
  rosbag::CompressionType type;
  if (chunk.compression == rosbag::COMPRESSION_BZ2) {
    type = rosbag::compression::BZ2;
  } else if (chunk.compression == rosbag::COMPRESSION_LZ4) {
    type = rosbag::compression::LZ4;
  } else {
    return absl::DataLossError(
        absl::StrCat(path, ": chunk at byte ", chunk.position,
                     " has unknown compression '", chunk.compression, "'"));
  }
  try {
    rosbag::ChunkedFile decompressor;
    std::string source = compressed;
    decompressor.decompress(type, data.data(), chunk.uncompressed_size,
                            reinterpret_cast<uint8_t*>(source.data()),
                            static_cast<unsigned int>(source.size()));
  } catch (const std::exception& e) {
    return absl::DataLossError(
        absl::StrCat(path, ": damaged ", chunk.compression, " chunk at byte ",
                     chunk.position, ": ", e.what()));
  }
  return data;
}

// What the index records following a chunk say: per connection, its entries'
// offsets.
struct ChunkIndex {
  std::map<uint32_t, std::vector<uint32_t>> offsets;
};

absl::Status CheckIndexAgainstChunk(const std::string& path,
                                    const BagChunk& chunk,
                                    const ChunkIndex& index) {
  std::map<uint32_t, uint32_t> connection_of_offset;
  for (const BagMessageRecord& message : chunk.messages) {
    connection_of_offset[message.offset] = message.connection;
  }
  size_t entries = 0;
  for (const auto& [connection, offsets] : index.offsets) {
    for (uint32_t offset : offsets) {
      const auto it = connection_of_offset.find(offset);
      if (it == connection_of_offset.end() || it->second != connection) {
        return absl::DataLossError(absl::StrCat(
            path, ": damaged index of the chunk at byte ", chunk.position,
            ": an entry points at offset ", offset,
            ", which is not a message of connection ", connection));
      }
    }
    entries += offsets.size();
  }
  if (entries != chunk.messages.size()) {
    return absl::DataLossError(absl::StrCat(
        path, ": damaged index of the chunk at byte ", chunk.position, ": ",
        entries, " index entries for ", chunk.messages.size(), " messages"));
  }
  return absl::OkStatus();
}

absl::Status ScanRecords(FileReader& file, BagFileScan* scan) {
  const std::string& path = scan->path;
  absl::StatusOr<FileRecord> header = file.ReadRecord(kVersionLineSize);
  if (!header.ok()) return header.status();
  uint64_t index_position = 0;
  uint32_t connection_count = 0, chunk_count = 0;
  if (header->op != kOpBagHeader ||
      !GetField(header->fields, "index_pos", &index_position) ||
      !GetField(header->fields, "conn_count", &connection_count) ||
      !GetField(header->fields, "chunk_count", &chunk_count)) {
    return absl::DataLossError(absl::StrCat(
        path, ": damaged bag header record at byte ", kVersionLineSize));
  }
  uint64_t position = header->data_position + header->data_size;
  // Chunks, each followed by its index records, up to the index section.
  std::map<uint64_t, ChunkIndex> chunk_indexes;
  std::optional<BagChunk> pending;  // chunk whose index is being read
  const auto finish_chunk = [&]() -> absl::Status {
    if (!pending) return absl::OkStatus();
    absl::Status status = CheckIndexAgainstChunk(
        path, *pending, chunk_indexes[pending->position]);
    // The chunk's records are intact either way: keep its messages.
    scan->message_count += pending->messages.size();
    scan->chunks.push_back(std::move(*pending));
    pending.reset();
    return status;
  };
  // On damage after a chunk whose records were all intact, its messages are
  // kept (its index is not needed to read them).
  const auto keep_pending = [&](absl::Status status) {
    if (pending) finish_chunk().IgnoreError();
    return status;
  };
  while (position < file.size() && position != index_position) {
    absl::StatusOr<FileRecord> record = file.ReadRecord(position);
    if (!record.ok()) return keep_pending(record.status());
    if (record->op == kOpChunk) {
      if (absl::Status s = finish_chunk(); !s.ok()) return keep_pending(s);
      BagChunk chunk;
      chunk.position = position;
      chunk.data_position = record->data_position;
      chunk.compressed_size = record->data_size;
      const auto compression = record->fields.find("compression");
      if (compression == record->fields.end() ||
          !GetField(record->fields, "size", &chunk.uncompressed_size) ||
          chunk.uncompressed_size > kMaxChunkSize) {
        return keep_pending(absl::DataLossError(
            absl::StrCat(path, ": damaged chunk header at byte ", position)));
      }
      chunk.compression = compression->second;
      std::string compressed;
      if (absl::Status s = file.Read(chunk.data_position, chunk.compressed_size,
                                     &compressed);
          !s.ok()) {
        return keep_pending(s);
      }
      absl::StatusOr<std::vector<uint8_t>> data =
          Decompress(path, chunk, compressed);
      if (!data.ok()) return keep_pending(data.status());
      if (absl::Status s =
              ParseChunkRecords(path, position, *data, scan, &chunk);
          !s.ok()) {
        return keep_pending(s);
      }
      pending = std::move(chunk);
      position = record->data_position + record->data_size;
    } else if (record->op == kOpIndexData) {
      uint32_t version = 0, connection = 0, count = 0;
      if (!pending || !GetField(record->fields, "ver", &version) ||
          version != 1 || !GetField(record->fields, "conn", &connection) ||
          !GetField(record->fields, "count", &count) ||
          count > record->data_size / kIndexEntrySize) {
        return keep_pending(absl::DataLossError(
            absl::StrCat(path, ": damaged index record at byte ", position)));
      }
      // librosbag reads 'count' entries and goes on after them, whatever the
      // stored data length says (laser_scan_matcher_demo.bag stores 20 bytes
      // per entry but holds 12): do the same.
      std::string entries;
      const uint32_t entries_size = count * kIndexEntrySize;
      if (absl::Status s =
              file.Read(record->data_position, entries_size, &entries);
          !s.ok()) {
        return keep_pending(s);
      }
      std::vector<uint32_t>& offsets =
          chunk_indexes[pending->position].offsets[connection];
      for (uint32_t i = 0; i < count; ++i) {
        uint32_t offset;
        std::memcpy(&offset, entries.data() + i * kIndexEntrySize + 8, 4);
        offsets.push_back(offset);
      }
      position = record->data_position + entries_size;
    } else {
      return keep_pending(absl::DataLossError(
          absl::StrCat(path, ": unexpected record (op ", int{record->op},
                       ") at byte ", position, " among the chunks")));
    }
  }
  if (absl::Status s = finish_chunk(); !s.ok()) return s;
  if (position != index_position) {
    return absl::DataLossError(absl::StrCat(
        path, ": truncated: the bag header puts the index at byte ",
        index_position, " but the file ends at byte ", file.size()));
  }
  // The index section: connection records, then chunk info records.
  uint32_t connections_seen = 0, chunk_infos_seen = 0;
  std::map<uint64_t, const BagChunk*> chunk_at;
  for (const BagChunk& chunk : scan->chunks) chunk_at[chunk.position] = &chunk;
  while (position < file.size()) {
    absl::StatusOr<FileRecord> record = file.ReadRecord(position);
    if (!record.ok()) return record.status();
    std::string data;
    if (absl::Status s =
            file.Read(record->data_position, record->data_size, &data);
        !s.ok()) {
      return s;
    }
    const ByteRange range{reinterpret_cast<const uint8_t*>(data.data()),
                          data.size()};
    if (record->op == kOpConnection) {
      uint32_t id = 0;
      auto connection = ParseConnection(path, position, record->fields, range);
      if (!connection.ok()) return connection.status();
      if (!GetField(record->fields, "conn", &id)) {
        return absl::DataLossError(absl::StrCat(
            path, ": damaged connection record at byte ", position));
      }
      scan->connections[id] = *connection;
      ++connections_seen;
    } else if (record->op == kOpChunkInfo) {
      uint32_t version = 0, count = 0;
      uint64_t chunk_position = 0;
      if (!GetField(record->fields, "ver", &version) || version != 1 ||
          !GetField(record->fields, "chunk_pos", &chunk_position) ||
          !GetField(record->fields, "count", &count) ||
          uint64_t{count} * kChunkInfoEntrySize != record->data_size ||
          !chunk_at.count(chunk_position)) {
        return absl::DataLossError(absl::StrCat(
            path, ": damaged chunk info record at byte ", position));
      }
      const ChunkIndex& index = chunk_indexes[chunk_position];
      for (uint32_t i = 0; i < count; ++i) {
        uint32_t connection, messages;
        std::memcpy(&connection, data.data() + i * kChunkInfoEntrySize, 4);
        std::memcpy(&messages, data.data() + i * kChunkInfoEntrySize + 4, 4);
        const auto it = index.offsets.find(connection);
        if (it == index.offsets.end() || it->second.size() != messages) {
          return absl::DataLossError(absl::StrCat(
              path, ": damaged chunk info record at byte ", position,
              ": it disagrees with the index of the chunk at byte ",
              chunk_position));
        }
      }
      if (count != index.offsets.size()) {
        return absl::DataLossError(absl::StrCat(
            path, ": damaged chunk info record at byte ", position));
      }
      ++chunk_infos_seen;
    } else {
      return absl::DataLossError(
          absl::StrCat(path, ": unexpected record (op ", int{record->op},
                       ") at byte ", position, " in the index section"));
    }
    position = record->data_position + record->data_size;
  }
  if (connections_seen != connection_count || chunk_infos_seen != chunk_count ||
      chunk_count != scan->chunks.size()) {
    return absl::DataLossError(absl::StrCat(
        path, ": the bag header announces ", connection_count,
        " connections and ", chunk_count, " chunks, the index holds ",
        connections_seen, " and ", chunk_infos_seen, " (", scan->chunks.size(),
        " chunks in the file); truncated or damaged index"));
  }
  return absl::OkStatus();
}

std::string TimeString(common::Time time) { return common::ToString(time); }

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

 private:
  std::string path_;
  rosbag::Bag bag_;
  std::unique_ptr<rosbag::View> view_;
  rosbag::View::iterator it_;
  int64_t index_ = 0;
  int64_t total_ = 0;
};

// Reads the intact chunks of a damaged bag in file order, then returns the
// damage.
class RecoveryReader : public BagMessageReader {
 public:
  RecoveryReader(BagFileScan scan, const TopicFilter& topic_filter)
      : scan_(std::move(scan)), topic_filter_(topic_filter) {
    for (const BagChunk& chunk : scan_.chunks) {
      for (const BagMessageRecord& message : chunk.messages) {
        if (Accepts(message)) ++total_;
      }
    }
  }

  absl::StatusOr<std::optional<RawBagMessage>> Next() override {
    while (chunk_index_ < scan_.chunks.size()) {
      const BagChunk& chunk = scan_.chunks[chunk_index_];
      if (chunk_data_.empty() && !chunk.messages.empty() &&
          message_index_ == 0) {
        absl::StatusOr<std::vector<uint8_t>> data = ReadChunkData(scan_, chunk);
        if (!data.ok()) return data.status();
        chunk_data_ = std::move(*data);
      }
      while (message_index_ < chunk.messages.size()) {
        const BagMessageRecord& record = chunk.messages[message_index_++];
        if (!Accepts(record)) continue;
        const BagConnection& connection =
            scan_.connections.at(record.connection);
        RawBagMessage message;
        message.topic = connection.topic;
        message.datatype = connection.datatype;
        message.md5sum = connection.md5sum;
        message.bag_time = record.time;
        const uint8_t* begin =
            chunk_data_.data() + record.offset + 0;  // record start
        // Skip the record header to the serialized message.
        uint32_t header_size;
        std::memcpy(&header_size, begin, 4);
        const uint8_t* payload = begin + 4 + header_size + 4;
        message.bytes.assign(payload, payload + record.size);
        last_time_ = record.time;
        ++delivered_;
        return message;
      }
      ++chunk_index_;
      message_index_ = 0;
      chunk_data_.clear();
    }
    return absl::DataLossError(
        absl::StrCat(scan_.damage.message(), " (", delivered_,
                     " messages read before it, the last at bag time ",
                     TimeString(last_time_), ")"));
  }
  int64_t total_messages() const override { return total_; }

 private:
  bool Accepts(const BagMessageRecord& record) const {
    return topic_filter_(scan_.connections.at(record.connection).topic);
  }

  BagFileScan scan_;
  TopicFilter topic_filter_;
  size_t chunk_index_ = 0;
  size_t message_index_ = 0;
  std::vector<uint8_t> chunk_data_;
  int64_t total_ = 0;
  int64_t delivered_ = 0;
  common::Time last_time_;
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
    return s;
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
  scan.damage = ScanRecords(file, &scan);
  return scan;
}

absl::StatusOr<std::vector<uint8_t>> ReadChunkData(const BagFileScan& scan,
                                                   const BagChunk& chunk) {
  FileReader file(scan.path, scan.file_size);
  std::string compressed;
  if (absl::Status s =
          file.Read(chunk.data_position, chunk.compressed_size, &compressed);
      !s.ok()) {
    return s;
  }
  return Decompress(scan.path, chunk, compressed);
}

absl::StatusOr<std::unique_ptr<BagMessageReader>> OpenBagMessageReader(
    const std::string& path, const TopicFilter& topic_filter) {
  absl::StatusOr<BagFileScan> scan = ScanBagFile(path);
  if (!scan.ok()) return scan.status();
  if (scan->damage.ok()) {
    try {
      return std::unique_ptr<BagMessageReader>(
          std::make_unique<ViewReader>(path, topic_filter));
    } catch (const std::exception& e) {
      scan->damage = absl::DataLossError(
          absl::StrCat(path, ": librosbag cannot open it: ", e.what()));
    }
  }
  return std::unique_ptr<BagMessageReader>(
      std::make_unique<RecoveryReader>(std::move(*scan), topic_filter));
}

}  // namespace io
}  // namespace thermal_slam
