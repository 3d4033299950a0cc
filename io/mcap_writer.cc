#include "io/mcap_writer.h"

#include <algorithm>
#include <filesystem>

#include "absl/strings/str_cat.h"
#include "io/chunk_compression.h"
#include "io/mcap_records.h"
#include "zlib.h"

namespace thermal_slam {
namespace io {
namespace {

constexpr char kActiveSuffix[] = ".active";

uint32_t Crc32(uint32_t crc, const std::vector<uint8_t>& bytes) {
  return static_cast<uint32_t>(
      crc32(crc, bytes.data(), static_cast<uInt>(bytes.size())));
}

std::vector<uint8_t> MagicBytes() {
  return std::vector<uint8_t>(mcap::kMagic, mcap::kMagic + mcap::kMagicSize);
}

}  // namespace

McapWriter::McapWriter(const std::string& path, const Options& options)
    : path_(path),
      options_(options),
      file_(path + kActiveSuffix, std::ios::binary | std::ios::trunc) {}

McapWriter::~McapWriter() {
  if (!closed_) {
    file_.close();
    std::error_code ignored;
    std::filesystem::remove(path_ + kActiveSuffix, ignored);
  }
}

absl::StatusOr<std::unique_ptr<McapWriter>> McapWriter::Open(
    const std::string& path, const Options& options) {
  if (!options.compression.empty() && options.compression != "zstd" &&
      options.compression != "lz4") {
    return absl::InvalidArgumentError(
        absl::StrCat("MCAP chunk compression '", options.compression,
                     "': expected zstd, lz4 or none"));
  }
  auto writer = std::unique_ptr<McapWriter>(new McapWriter(path, options));
  if (!writer->file_.is_open()) {
    return absl::UnavailableError(absl::StrCat("cannot create the MCAP file '",
                                               path, kActiveSuffix, "'"));
  }
  writer->Emit(MagicBytes(), true);
  mcap::Fields header;
  header.String(options.profile).String(options.library);
  writer->Emit(header.Record(mcap::kHeader), true);
  return writer;
}

void McapWriter::Emit(const std::vector<uint8_t>& bytes, bool in_data_section) {
  file_.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  offset_ += bytes.size();
  if (in_data_section) data_crc_ = Crc32(data_crc_, bytes);
}

absl::StatusOr<uint16_t> McapWriter::AddChannel(
    const std::string& topic, const std::string& schema_name,
    const std::string& schema_encoding, const std::string& schema_data,
    const std::string& message_encoding) {
  if (closed_) return absl::FailedPreconditionError("the MCAP file is closed");
  // One channel per topic and type (MCAP allows several types on a topic).
  const std::string key = absl::StrCat(topic, "\n", schema_name);
  const auto existing = channels_.find(key);
  if (existing != channels_.end()) {
    if (existing->second.message_encoding != message_encoding) {
      return absl::InvalidArgumentError(absl::StrCat(
          "MCAP topic '", topic, "' was added with the encoding ",
          existing->second.message_encoding, ", not ", message_encoding));
    }
    return existing->second.id;
  }
  auto schema = schemas_.find(schema_name);
  if (schema == schemas_.end()) {
    const uint16_t id = static_cast<uint16_t>(schemas_.size() + 1);
    schema =
        schemas_.emplace(schema_name, Schema{id, schema_encoding, schema_data})
            .first;
    mcap::Fields record;
    record.Add(id).String(schema_name).String(schema_encoding);
    record.String(schema_data);
    schema_records_.push_back(record.Record(mcap::kSchema));
    chunk_records_.insert(chunk_records_.end(), schema_records_.back().begin(),
                          schema_records_.back().end());
  }
  const uint16_t id = static_cast<uint16_t>(channels_.size());
  channels_.emplace(key, Channel{id, schema->second.id, topic, schema_name,
                                 message_encoding});
  mcap::Fields record;
  record.Add(id).Add(schema->second.id).String(topic).String(message_encoding);
  record.Add(uint32_t{0});  // no metadata
  channel_records_.push_back(record.Record(mcap::kChannel));
  chunk_records_.insert(chunk_records_.end(), channel_records_.back().begin(),
                        channel_records_.back().end());
  return id;
}

absl::Status McapWriter::Write(uint16_t channel_id, uint64_t log_time,
                               uint64_t publish_time,
                               const std::vector<uint8_t>& data) {
  if (closed_) return absl::FailedPreconditionError("the MCAP file is closed");
  if (channel_id >= channels_.size()) {
    return absl::InvalidArgumentError(
        absl::StrCat("MCAP channel ", channel_id, " was never added"));
  }
  mcap::Fields message;
  message.Add(channel_id).Add(sequence_[channel_id]++).Add(log_time);
  message.Add(publish_time).Raw(data.data(), data.size());
  const std::vector<uint8_t> record = message.Record(mcap::kMessage);
  chunk_index_[channel_id].emplace_back(log_time, chunk_records_.size());
  chunk_records_.insert(chunk_records_.end(), record.begin(), record.end());
  if (!chunk_has_messages_) {
    chunk_start_time_ = chunk_end_time_ = log_time;
    chunk_has_messages_ = true;
  }
  chunk_start_time_ = std::min(chunk_start_time_, log_time);
  chunk_end_time_ = std::max(chunk_end_time_, log_time);
  if (message_count_ == 0) start_time_ = end_time_ = log_time;
  start_time_ = std::min(start_time_, log_time);
  end_time_ = std::max(end_time_, log_time);
  ++message_count_;
  ++channel_message_counts_[channel_id];
  if (chunk_records_.size() >= options_.chunk_size) return FlushChunk();
  return absl::OkStatus();
}

absl::Status McapWriter::FlushChunk() {
  if (chunk_records_.empty()) return absl::OkStatus();
  absl::StatusOr<std::vector<uint8_t>> compressed = CompressChunk(
      options_.compression, chunk_records_.data(), chunk_records_.size());
  if (!compressed.ok()) return compressed.status();
  const uint64_t start_time = chunk_has_messages_ ? chunk_start_time_ : 0;
  const uint64_t end_time = chunk_has_messages_ ? chunk_end_time_ : 0;
  mcap::Fields chunk;
  chunk.Add(start_time).Add(end_time);
  chunk.Add(static_cast<uint64_t>(chunk_records_.size()));
  chunk.Add(Crc32(0, chunk_records_)).String(options_.compression);
  chunk.Add(static_cast<uint64_t>(compressed->size()));
  chunk.Raw(compressed->data(), compressed->size());
  const std::vector<uint8_t> chunk_record = chunk.Record(mcap::kChunk);
  const uint64_t chunk_offset = offset_;
  Emit(chunk_record, true);

  mcap::Fields index_offsets;
  const uint64_t index_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    index_offsets.Add(channel).Add(offset_);
    mcap::Fields index;
    index.Add(channel).Add(static_cast<uint32_t>(entries.size() * 16));
    for (const auto& [time, offset] : entries) index.Add(time).Add(offset);
    Emit(index.Record(mcap::kMessageIndex), true);
  }
  mcap::Fields chunk_index;
  chunk_index.Add(start_time).Add(end_time).Add(chunk_offset);
  chunk_index.Add(static_cast<uint64_t>(chunk_record.size()));
  chunk_index.Add(static_cast<uint32_t>(index_offsets.bytes().size()));
  chunk_index.Raw(index_offsets.bytes().data(), index_offsets.bytes().size());
  chunk_index.Add(offset_ - index_start).String(options_.compression);
  chunk_index.Add(static_cast<uint64_t>(compressed->size()));
  chunk_index.Add(static_cast<uint64_t>(chunk_records_.size()));
  chunk_index_records_.push_back(chunk_index.Record(mcap::kChunkIndex));

  chunk_records_.clear();
  chunk_index_.clear();
  chunk_has_messages_ = false;
  if (!file_) {
    return absl::DataLossError(
        absl::StrCat("writing '", path_, kActiveSuffix, "' failed"));
  }
  return absl::OkStatus();
}

absl::Status McapWriter::WriteSummaryAndFooter() {
  mcap::Fields data_end;
  data_end.Add(data_crc_);
  Emit(data_end.Record(mcap::kDataEnd), false);

  if (!options_.write_summary) {
    mcap::Fields footer;
    footer.Add(uint64_t{0}).Add(uint64_t{0}).Add(uint32_t{0});
    Emit(footer.Record(mcap::kFooter), false);
    Emit(MagicBytes(), false);
    return absl::OkStatus();
  }
  // The summary: one group per record type, each listed in a summary offset.
  const uint64_t summary_start = offset_;
  uint32_t summary_crc = 0;
  const auto emit_summary = [&](const std::vector<uint8_t>& bytes) {
    Emit(bytes, false);
    summary_crc = Crc32(summary_crc, bytes);
  };
  mcap::Fields statistics;
  statistics.Add(static_cast<uint64_t>(message_count_));
  statistics.Add(static_cast<uint16_t>(schemas_.size()));
  statistics.Add(static_cast<uint32_t>(channels_.size()));
  statistics.Add(uint32_t{0}).Add(uint32_t{0});  // attachments, metadata
  statistics.Add(static_cast<uint32_t>(chunk_index_records_.size()));
  statistics.Add(start_time_).Add(end_time_);
  mcap::Fields counts;
  for (const auto& [channel, count] : channel_message_counts_) {
    counts.Add(channel).Add(count);
  }
  statistics.Add(static_cast<uint32_t>(counts.bytes().size()));
  statistics.Raw(counts.bytes().data(), counts.bytes().size());
  const std::vector<std::vector<uint8_t>> statistics_group = {
      statistics.Record(mcap::kStatistics)};
  const std::pair<uint8_t, const std::vector<std::vector<uint8_t>>*> groups[] =
      {{mcap::kSchema, &schema_records_},
       {mcap::kChannel, &channel_records_},
       {mcap::kStatistics, &statistics_group},
       {mcap::kChunkIndex, &chunk_index_records_}};
  std::vector<std::vector<uint8_t>> summary_offsets;
  for (const auto& [op, records] : groups) {
    if (records->empty()) continue;
    const uint64_t group_start = offset_;
    for (const auto& record : *records) emit_summary(record);
    mcap::Fields summary_offset;
    summary_offset.Add(op).Add(group_start).Add(offset_ - group_start);
    summary_offsets.push_back(summary_offset.Record(mcap::kSummaryOffset));
  }
  const uint64_t summary_offset_start = offset_;
  for (const auto& record : summary_offsets) emit_summary(record);

  mcap::Fields footer;
  footer.Add(summary_start).Add(summary_offset_start);
  std::vector<uint8_t> footer_record = footer.Record(mcap::kFooter);
  // The footer's length counts the CRC that follows, which covers the
  // summary and the footer up to here.
  const uint64_t footer_length = mcap::kFooterContentSize;
  std::memcpy(footer_record.data() + 1, &footer_length, 8);
  summary_crc = Crc32(summary_crc, footer_record);
  mcap::Fields crc;
  crc.Add(summary_crc);
  footer_record.insert(footer_record.end(), crc.bytes().begin(),
                       crc.bytes().end());
  Emit(footer_record, false);
  Emit(MagicBytes(), false);
  return absl::OkStatus();
}

absl::Status McapWriter::Close() {
  if (closed_) return absl::OkStatus();
  if (absl::Status s = FlushChunk(); !s.ok()) return s;
  if (absl::Status s = WriteSummaryAndFooter(); !s.ok()) return s;
  file_.close();
  closed_ = true;
  if (!file_) {
    return absl::DataLossError(
        absl::StrCat("writing '", path_, kActiveSuffix, "' failed"));
  }
  std::error_code error;
  std::filesystem::rename(path_ + kActiveSuffix, path_, error);
  if (error) {
    return absl::UnavailableError(absl::StrCat("renaming '", path_,
                                               kActiveSuffix, "' to '", path_,
                                               "' failed: ", error.message()));
  }
  return absl::OkStatus();
}

}  // namespace io
}  // namespace thermal_slam
