#include "io/mcap_reader.h"

#include <algorithm>
#include <filesystem>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "glog/logging.h"
#include "io/chunk_compression.h"
#include "io/mcap_records.h"
#include "zlib.h"

namespace thermal_slam {
namespace io {
namespace {

using mcap::FieldParser;

// A chunk claiming more than this when decompressed is damage, not data (and
// must not make us allocate it).
constexpr uint64_t kMaxChunkSize = uint64_t{1} << 30;
// The fixed part of a message record: channel, sequence, log and publish time.
constexpr uint64_t kMessageHeaderSize = 2 + 4 + 8 + 8;
// A chunk record's fields before its records: three uint64, the CRC, the
// compression string (its length and up to this many bytes) and the records'
// uint64 length.
constexpr uint64_t kMaxCompressionNameSize = 64;
constexpr uint64_t kChunkFieldsSize = 8 + 8 + 8 + 4 + 4 + 8;

uint32_t Crc32(const std::vector<uint8_t>& bytes) {
  return static_cast<uint32_t>(
      crc32(0, bytes.data(), static_cast<uInt>(bytes.size())));
}

std::string OpName(uint8_t op) {
  switch (op) {
    case mcap::kSchema:
      return "schema";
    case mcap::kChannel:
      return "channel";
    case mcap::kMessage:
      return "message";
    case mcap::kChunk:
      return "chunk";
    case mcap::kChunkIndex:
      return "chunk index";
    case mcap::kStatistics:
      return "statistics";
    default:
      return absl::StrCat("op 0x", absl::Hex(op));
  }
}

// The spec's record ops, from the header (0x01) to the data end (0x0f), and
// those it reserves for applications (0x80 and up).
bool IsRecordOp(const uint8_t op) {
  return (op >= mcap::kHeader && op <= mcap::kDataEnd) || op >= 0x80;
}

}  // namespace

McapReader::McapReader(const std::string& path, uint64_t file_size)
    : path_(path), file_size_(file_size), file_(path, std::ios::binary) {}

absl::StatusOr<std::unique_ptr<McapReader>> McapReader::Open(
    const std::string& path) {
  std::error_code error;
  const uint64_t size = std::filesystem::file_size(path, error);
  if (error || !std::filesystem::is_regular_file(path, error)) {
    return absl::NotFoundError(absl::StrCat(path, ": no such MCAP file"));
  }
  auto reader = std::unique_ptr<McapReader>(new McapReader(path, size));
  if (!reader->file_.is_open()) {
    return absl::NotFoundError(absl::StrCat(path, ": cannot open the file"));
  }
  std::vector<uint8_t> magic;
  if (size < mcap::kMagicSize ||
      !reader->ReadBytes(0, mcap::kMagicSize, &magic).ok() ||
      !std::equal(magic.begin(), magic.end(), mcap::kMagic)) {
    return absl::InvalidArgumentError(absl::StrCat(
        path, ": not an MCAP file (it does not start with the MCAP magic)"));
  }
  reader->ReadHeader();
  if (!reader->ReadSummary()) reader->LinearScan();
  std::stable_sort(reader->chunks_.begin(), reader->chunks_.end(),
                   [](const Chunk& a, const Chunk& b) {
                     if (a.start_time != b.start_time) {
                       return a.start_time < b.start_time;
                     }
                     return a.position < b.position;
                   });
  for (const Chunk& chunk : reader->chunks_) {
    reader->chunk_bytes_ += chunk.records_size;
  }
  return reader;
}

absl::Status McapReader::ReadBytes(uint64_t position, uint64_t size,
                                   std::vector<uint8_t>* out) {
  if (position > file_size_ || size > file_size_ - position) {
    return absl::DataLossError(
        absl::StrCat("truncated: ", size, " bytes needed at byte ", position,
                     " but the file ends at byte ", file_size_));
  }
  out->resize(size);
  file_.clear();
  file_.seekg(static_cast<std::streamoff>(position));
  file_.read(reinterpret_cast<char*>(out->data()),
             static_cast<std::streamsize>(size));
  if (!file_) {
    return absl::DataLossError(absl::StrCat("read error at byte ", position));
  }
  return absl::OkStatus();
}

void McapReader::ReadHeader() {
  // A header larger than this is damage (its strings are a few words).
  constexpr uint64_t kMaxHeaderSize = 1 << 16;
  std::vector<uint8_t> prefix, content;
  if (!ReadBytes(mcap::kMagicSize, mcap::kRecordPrefixSize, &prefix).ok()) {
    return;  // the scan reports the truncation
  }
  uint64_t length = 0;
  std::memcpy(&length, prefix.data() + 1, 8);
  if (prefix[0] != mcap::kHeader || length > kMaxHeaderSize ||
      !ReadBytes(mcap::kMagicSize + mcap::kRecordPrefixSize, length, &content)
           .ok()) {
    AddDamage(absl::StrCat("damaged header record at byte ", mcap::kMagicSize,
                           ": expected op 0x01 and a few bytes, found op ",
                           int{prefix[0]}, " with ", length, " bytes"));
    return;
  }
  FieldParser fields(content.data(), content.size());
  fields.String("profile", &profile_);
}

void McapReader::AddDamage(const std::string& what) { damage_.push_back(what); }

void McapReader::AddSchemaOrChannel(uint8_t op, const uint8_t* content,
                                    uint64_t size, uint64_t position) {
  FieldParser parser(content, size);
  uint16_t id = 0;
  uint64_t start = 0, length = 0;
  if (op == mcap::kSchema) {
    Schema schema;
    if (parser.Read("id", &id) && parser.String("name", &schema.name) &&
        parser.String("encoding", &schema.encoding) &&
        parser.Range<uint32_t>("data", &start, &length)) {
      if (id != 0) schemas_[id] = std::move(schema);
      return;
    }
  } else {
    Channel channel;
    if (parser.Read("id", &id) &&
        parser.Read("schema_id", &channel.schema_id) &&
        parser.String("topic", &channel.topic) &&
        parser.String("message_encoding", &channel.message_encoding) &&
        parser.Range<uint32_t>("metadata", &start, &length)) {
      channels_[id] = std::move(channel);
      return;
    }
  }
  AddDamage(absl::StrCat("damaged ", OpName(op), " record at byte ", position,
                         ": its field '", parser.failed_field(),
                         "' overruns the record's ", size, " bytes"));
}

bool McapReader::ReadSummary() {
  constexpr uint64_t kFooterSize =
      mcap::kRecordPrefixSize + mcap::kFooterContentSize + mcap::kMagicSize;
  if (file_size_ < mcap::kMagicSize + kFooterSize) return false;
  const uint64_t footer_position = file_size_ - kFooterSize;
  std::vector<uint8_t> footer;
  if (!ReadBytes(footer_position, kFooterSize, &footer).ok()) return false;
  uint64_t length = 0, summary_start = 0, summary_offset_start = 0;
  uint32_t summary_crc = 0;
  FieldParser parser(footer.data() + 1, footer.size() - 1);
  parser.Read("length", &length);
  parser.Read("summary_start", &summary_start);
  parser.Read("summary_offset_start", &summary_offset_start);
  parser.Read("summary_crc", &summary_crc);
  if (footer[0] != mcap::kFooter || length != mcap::kFooterContentSize ||
      !std::equal(footer.end() - mcap::kMagicSize, footer.end(),
                  mcap::kMagic)) {
    return false;  // no footer: cut short, the scan finds where
  }
  has_footer_ = true;
  if (summary_start == 0) return false;  // written without a summary
  const auto unusable = [&](const std::string& why) {
    LOG(WARNING) << path_ << ": the summary section is not usable (" << why
                 << "); reading the file record by record";
    schemas_.clear();
    channels_.clear();
    chunks_.clear();
    total_messages_ = -1;
    return false;
  };
  if (summary_start < mcap::kMagicSize || summary_start > footer_position) {
    return unusable(absl::StrCat("the footer puts it at byte ", summary_start,
                                 ", the footer is at byte ", footer_position));
  }
  std::vector<uint8_t> summary;
  if (!ReadBytes(summary_start, footer_position - summary_start, &summary)
           .ok()) {
    return unusable("read error");
  }
  if (summary_crc != 0) {
    std::vector<uint8_t> covered = summary;
    covered.insert(covered.end(), footer.begin(),
                   footer.begin() + mcap::kRecordPrefixSize + 16);
    if (Crc32(covered) != summary_crc) {
      return unusable(absl::StrCat("its CRC is ", Crc32(covered),
                                   ", the footer says ", summary_crc));
    }
  }
  bool has_statistics = false;
  uint64_t position = 0;
  while (position < summary.size()) {
    FieldParser record(summary.data() + position, summary.size() - position);
    uint8_t op = 0;
    uint64_t content_size = 0;
    if (!record.Read("op", &op) || !record.Read("length", &content_size) ||
        content_size > record.remaining()) {
      return unusable(absl::StrCat("the record at byte ",
                                   summary_start + position, " overruns it"));
    }
    const uint8_t* content = summary.data() + position + 9;
    FieldParser fields(content, content_size);
    if (op == mcap::kSchema || op == mcap::kChannel) {
      const size_t damage_before = damage_.size();
      AddSchemaOrChannel(op, content, content_size, summary_start + position);
      if (damage_.size() != damage_before) {
        damage_.resize(damage_before);
        return unusable(absl::StrCat("damaged ", OpName(op), " record at byte ",
                                     summary_start + position));
      }
    } else if (op == mcap::kChunkIndex) {
      Chunk chunk;
      uint64_t index_start = 0, index_size = 0, message_index_length = 0;
      if (!fields.Read("message_start_time", &chunk.start_time) ||
          !fields.Read("message_end_time", &chunk.end_time) ||
          !fields.Read("chunk_start_offset", &chunk.position) ||
          !fields.Read("chunk_length", &chunk.record_length) ||
          !fields.Range<uint32_t>("message_index_offsets", &index_start,
                                  &index_size) ||
          !fields.Read("message_index_length", &message_index_length) ||
          !fields.String("compression", &chunk.compression) ||
          !fields.Read("compressed_size", &chunk.records_size) ||
          !fields.Read("uncompressed_size", &chunk.uncompressed_size) ||
          chunk.position < mcap::kMagicSize || chunk.position > summary_start ||
          chunk.record_length > summary_start - chunk.position) {
        return unusable(absl::StrCat("damaged chunk index at byte ",
                                     summary_start + position));
      }
      chunks_.push_back(chunk);
    } else if (op == mcap::kStatistics) {
      uint64_t count = 0;
      if (!fields.Read("message_count", &count)) {
        return unusable("damaged statistics record");
      }
      has_statistics = true;
      total_messages_ = static_cast<int64_t>(count);
    }
    position += 9 + content_size;
  }
  if (chunks_.empty() && (!has_statistics || total_messages_ != 0)) {
    // Messages outside chunks have no index: scan for them.
    schemas_.clear();
    channels_.clear();
    total_messages_ = -1;
    return false;
  }
  used_summary_ = true;
  return true;
}

std::string McapReader::ReadChunkFields(const uint8_t* content, uint64_t size,
                                        uint64_t content_position,
                                        Chunk* chunk) {
  FieldParser fields(content, size);
  uint64_t records_size = 0;
  if (!fields.Read("message_start_time", &chunk->start_time) ||
      !fields.Read("message_end_time", &chunk->end_time) ||
      !fields.Read("uncompressed_size", &chunk->uncompressed_size) ||
      !fields.Read("uncompressed_crc", &chunk->crc) ||
      !fields.String("compression", &chunk->compression) ||
      !fields.Read("records", &records_size)) {
    return fields.failed_field();
  }
  chunk->records_position = content_position + fields.position();
  chunk->records_size = records_size;
  return "";
}

bool McapReader::ParseChunkFields(const uint8_t* content, uint64_t size,
                                  uint64_t content_position, Chunk* chunk) {
  const std::string failed =
      ReadChunkFields(content, size, content_position, chunk);
  if (failed.empty()) return true;
  AddDamage(absl::StrCat("damaged chunk at byte ", chunk->position,
                         ": its field '", failed, "' is cut short"));
  return false;
}

// Reads the chunk record's own header at chunk->position and checks it
// against what the chunk index said.
bool McapReader::ReadChunkHeader(Chunk* chunk) {
  const Chunk index = *chunk;
  std::vector<uint8_t> head;
  const uint64_t head_size =
      std::min(index.record_length, mcap::kRecordPrefixSize + kChunkFieldsSize +
                                        kMaxCompressionNameSize);
  if (absl::Status s = ReadBytes(chunk->position, head_size, &head); !s.ok()) {
    AddDamage(
        absl::StrCat("chunk at byte ", chunk->position, ": ", s.message()));
    return false;
  }
  uint64_t length = 0;
  if (head.size() >= mcap::kRecordPrefixSize) {
    std::memcpy(&length, head.data() + 1, 8);
  }
  if (head.size() < mcap::kRecordPrefixSize || head[0] != mcap::kChunk ||
      length != index.record_length - mcap::kRecordPrefixSize) {
    AddDamage(absl::StrCat("damaged chunk at byte ", chunk->position,
                           ": expected a chunk record of ", index.record_length,
                           " bytes there (summary's chunk index), found op ",
                           head.empty() ? 0 : int{head[0]}, " with ", length,
                           " bytes"));
    return false;
  }
  if (!ParseChunkFields(head.data() + 9, head.size() - 9, chunk->position + 9,
                        chunk)) {
    return false;
  }
  if (chunk->compression != index.compression ||
      chunk->records_size != index.records_size ||
      chunk->uncompressed_size != index.uncompressed_size ||
      chunk->records_size >
          length - (chunk->records_position - chunk->position - 9)) {
    AddDamage(
        absl::StrCat("damaged chunk at byte ", chunk->position,
                     ": its record says '", chunk->compression, "', ",
                     chunk->records_size, " -> ", chunk->uncompressed_size,
                     " bytes, the chunk index '", index.compression, "', ",
                     index.records_size, " -> ", index.uncompressed_size));
    return false;
  }
  return true;
}

bool McapReader::IsChunkAt(const uint64_t position, const uint8_t* const head,
                           const uint64_t available) {
  if (available < mcap::kRecordPrefixSize + kChunkFieldsSize) return false;
  uint64_t length = 0;
  std::memcpy(&length, head + 1, 8);
  const uint64_t content_position = position + mcap::kRecordPrefixSize;
  if (length < kChunkFieldsSize || length > file_size_ - content_position) {
    return false;
  }
  Chunk chunk;
  if (!ReadChunkFields(head + mcap::kRecordPrefixSize,
                       std::min(available - mcap::kRecordPrefixSize, length),
                       content_position, &chunk)
           .empty()) {
    return false;
  }
  if ((chunk.compression != "" && chunk.compression != "zstd" &&
       chunk.compression != "lz4") ||
      chunk.start_time > chunk.end_time ||
      chunk.uncompressed_size > kMaxChunkSize ||
      chunk.records_size !=
          length - (chunk.records_position - content_position)) {
    return false;
  }
  const uint64_t next = content_position + length;
  if (next == file_size_) return true;
  std::vector<uint8_t> op;
  return ReadBytes(next, 1, &op).ok() && IsRecordOp(op[0]);
}

std::optional<uint64_t> McapReader::FindNextChunk(const uint64_t damaged_at) {
  // Windows of 1 MiB, each with the head of a chunk starting at its end.
  constexpr uint64_t kWindow = uint64_t{1} << 20;
  constexpr uint64_t kHead =
      mcap::kRecordPrefixSize + kChunkFieldsSize + kMaxCompressionNameSize;
  for (uint64_t base = damaged_at + 1; base < file_size_; base += kWindow) {
    std::vector<uint8_t> window;
    const uint64_t size = std::min(kWindow + kHead, file_size_ - base);
    if (!ReadBytes(base, size, &window).ok()) return std::nullopt;
    for (uint64_t i = 0; i < std::min(kWindow, size); ++i) {
      if (window[i] == mcap::kChunk &&
          IsChunkAt(base + i, window.data() + i, size - i)) {
        return base + i;
      }
    }
  }
  return std::nullopt;
}

void McapReader::LinearScan() {
  used_summary_ = false;
  uint64_t position = mcap::kMagicSize;
  bool data_end = false;
  int64_t records = 0;
  // After damage at 'position': on to the next chunk, if there is one.
  const auto resync = [this, &position]() {
    const std::optional<uint64_t> next = FindNextChunk(position);
    if (!next.has_value()) return false;
    AddDamage(absl::StrCat("skipped bytes ", position, " to ", *next,
                           " (damaged) up to the next chunk record"));
    position = *next;
    return true;
  };
  while (position < file_size_ && !data_end) {
    std::vector<uint8_t> prefix;
    if (file_size_ - position < mcap::kRecordPrefixSize) {
      AddDamage(absl::StrCat("truncated: ", file_size_ - position,
                             " bytes at byte ", position,
                             " where a record (9+ bytes) was expected"));
      return;
    }
    ReadBytes(position, mcap::kRecordPrefixSize, &prefix).IgnoreError();
    const uint8_t op = prefix[0];
    uint64_t length = 0;
    std::memcpy(&length, prefix.data() + 1, 8);
    const uint64_t content_position = position + mcap::kRecordPrefixSize;
    if (length > file_size_ - content_position) {
      AddDamage(absl::StrCat("truncated or damaged: the ", OpName(op),
                             " record at byte ", position, " needs ", length,
                             " bytes but the file ends at byte ", file_size_));
      if (resync()) continue;
      return;
    }
    if (!IsRecordOp(op)) {
      AddDamage(absl::StrCat("damaged record at byte ", position, ": op 0x",
                             absl::Hex(op), " is not an MCAP record"));
      if (resync()) continue;
      return;
    }
    std::vector<uint8_t> content;
    switch (op) {
      case mcap::kHeader:  // read by ReadHeader()
        break;
      case mcap::kSchema:
      case mcap::kChannel:
        ReadBytes(content_position, length, &content).IgnoreError();
        AddSchemaOrChannel(op, content.data(), content.size(), position);
        break;
      case mcap::kMessage: {
        uint64_t log_time = 0;
        if (length < kMessageHeaderSize) {
          AddDamage(absl::StrCat("damaged message record at byte ", position,
                                 ": ", length, " bytes, expected at least ",
                                 kMessageHeaderSize));
          if (resync()) continue;
          return;
        }
        ReadBytes(content_position + 6, 8, &content).IgnoreError();
        std::memcpy(&log_time, content.data(), 8);
        const uint64_t record_size = mcap::kRecordPrefixSize + length;
        if (chunks_.empty() || !chunks_.back().loose ||
            chunks_.back().records_position + chunks_.back().records_size !=
                position) {
          Chunk loose;
          loose.loose = true;
          loose.position = loose.records_position = position;
          loose.start_time = loose.end_time = log_time;
          chunks_.push_back(loose);
        }
        Chunk& run = chunks_.back();
        run.records_size += record_size;
        run.uncompressed_size = run.records_size;
        run.start_time = std::min(run.start_time, log_time);
        run.end_time = std::max(run.end_time, log_time);
        break;
      }
      case mcap::kChunk: {
        Chunk chunk;
        chunk.position = position;
        chunk.record_length = mcap::kRecordPrefixSize + length;
        ReadBytes(content_position,
                  std::min(length, kChunkFieldsSize + kMaxCompressionNameSize),
                  &content)
            .IgnoreError();
        if (!ParseChunkFields(content.data(), content.size(), content_position,
                              &chunk)) {
          if (resync()) continue;
          return;
        }
        if (chunk.records_size >
            length - (chunk.records_position - content_position)) {
          AddDamage(absl::StrCat("damaged chunk at byte ", position,
                                 ": its records (", chunk.records_size,
                                 " bytes) overrun the record's ", length));
          if (resync()) continue;
          return;
        }
        chunks_.push_back(chunk);
        break;
      }
      case mcap::kDataEnd:
      case mcap::kFooter:
        data_end = true;
        break;
      default:  // indexes, attachments, metadata: not needed
        break;
    }
    position = content_position + length;
    ++records;
  }
  if (data_end && !has_footer_) {
    AddDamage(absl::StrCat("truncated: no footer at the end of the file (byte ",
                           file_size_, "), after a complete data section"));
  }
  if (!data_end) {
    AddDamage(absl::StrCat("truncated: the file ends at byte ", file_size_,
                           " after ", records,
                           " records, without a data end record or footer"));
  }
}

void McapReader::LoadChunk(size_t index) {
  Chunk& chunk = chunks_[index];
  chunk_bytes_read_ += chunk.records_size;
  if (used_summary_ && !ReadChunkHeader(&chunk)) return;
  const std::string where = absl::StrCat(
      chunk.loose ? "messages outside chunks at byte " : "chunk at byte ",
      chunk.position);
  if (chunk.uncompressed_size > kMaxChunkSize) {
    AddDamage(absl::StrCat("damaged ", where, ": it declares ",
                           chunk.uncompressed_size,
                           " decompressed bytes, more than any writer makes"));
    return;
  }
  std::vector<uint8_t> stored;
  if (absl::Status s =
          ReadBytes(chunk.records_position, chunk.records_size, &stored);
      !s.ok()) {
    AddDamage(absl::StrCat(where, ": ", s.message()));
    return;
  }
  auto records = std::make_shared<std::vector<uint8_t>>();
  if (chunk.loose) {
    *records = std::move(stored);
  } else {
    absl::StatusOr<std::vector<uint8_t>> data =
        DecompressChunk(chunk.compression, stored.data(), stored.size(),
                        chunk.uncompressed_size);
    if (!data.ok()) {
      AddDamage(absl::StrCat("damaged ", where, ": ", data.status().message()));
      return;
    }
    *records = std::move(*data);
    if (chunk.crc != 0 && Crc32(*records) != chunk.crc) {
      AddDamage(absl::StrCat("damaged ", where, ": the CRC of its ",
                             records->size(), " decompressed bytes is ",
                             Crc32(*records), ", the chunk says ", chunk.crc));
      return;
    }
  }
  std::vector<Pending> messages;
  uint64_t position = 0;
  while (position < records->size()) {
    FieldParser record(records->data() + position, records->size() - position);
    uint8_t op = 0;
    uint64_t length = 0;
    if (!record.Read("op", &op) || !record.Read("length", &length) ||
        length > record.remaining()) {
      AddDamage(absl::StrCat("damaged ", where, ": the record at offset ",
                             position, " of its ", records->size(),
                             " decompressed bytes overruns it"));
      return;
    }
    const uint8_t* content = records->data() + position + 9;
    if (op == mcap::kSchema || op == mcap::kChannel) {
      AddSchemaOrChannel(op, content, length, chunk.position);
    } else if (op == mcap::kMessage) {
      uint16_t channel = 0;
      uint64_t log_time = 0;
      if (length < kMessageHeaderSize) {
        AddDamage(absl::StrCat(
            "damaged ", where, ": the message at offset ", position, " has ",
            length, " bytes, expected at least ", kMessageHeaderSize));
        return;
      }
      std::memcpy(&channel, content, 2);
      std::memcpy(&log_time, content + 6, 8);
      if (!channels_.count(channel)) {
        AddDamage(absl::StrCat("damaged ", where, ": the message at offset ",
                               position, " is on channel ", channel,
                               ", which no channel record defines"));
        return;
      }
      messages.push_back(Pending{log_time, index, messages.size(), records,
                                 position + 9, length});
    }
    position += 9 + length;
  }
  for (Pending& message : messages) pending_.push(std::move(message));
}

absl::StatusOr<std::optional<McapMessage>> McapReader::Next() {
  while (!finished_) {
    while (next_chunk_ < chunks_.size() &&
           (pending_.empty() ||
            chunks_[next_chunk_].start_time <= pending_.top().log_time)) {
      LoadChunk(next_chunk_++);
    }
    if (pending_.empty()) {
      finished_ = true;
      break;
    }
    const Pending next = pending_.top();
    pending_.pop();
    const uint8_t* content = next.records->data() + next.offset;
    McapMessage message;
    uint16_t channel_id = 0;
    std::memcpy(&channel_id, content, 2);
    std::memcpy(&message.sequence, content + 2, 4);
    std::memcpy(&message.log_time, content + 6, 8);
    std::memcpy(&message.publish_time, content + 14, 8);
    message.data.assign(content + kMessageHeaderSize, content + next.size);
    const Channel& channel = channels_.at(channel_id);
    message.topic = channel.topic;
    message.message_encoding = channel.message_encoding;
    const auto schema = schemas_.find(channel.schema_id);
    if (schema != schemas_.end()) message.schema_name = schema->second.name;
    return message;
  }
  if (damage_.empty()) return std::nullopt;
  return absl::DataLossError(absl::StrCat(path_, ": ",
                                          absl::StrJoin(damage_, "; "),
                                          " (every intact chunk was read)"));
}

double McapReader::Progress() const {
  if (finished_ || chunk_bytes_ == 0) return finished_ ? 1. : 0.;
  return std::min(1., static_cast<double>(chunk_bytes_read_) / chunk_bytes_);
}

}  // namespace io
}  // namespace thermal_slam
