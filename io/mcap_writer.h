#ifndef THERMAL_SLAM_IO_MCAP_WRITER_H_
#define THERMAL_SLAM_IO_MCAP_WRITER_H_

#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace thermal_slam {
namespace io {

// Writes an MCAP file (https://mcap.dev/spec): magic, header, chunks of
// schema/channel/message records (each followed by its message indexes), data
// end, a summary section (schemas, channels, statistics, chunk indexes) with
// summary offsets, footer, magic; every CRC filled in. The file is written to
// 'path'.active and renamed to 'path' by Close(), so 'path' never holds half a
// file.
class McapWriter {
 public:
  struct Options {
    // "zstd", "lz4" (LZ4 frame) or "" (none).
    std::string compression = "zstd";
    // A chunk is closed once its records reach this many bytes.
    uint64_t chunk_size = 1 << 20;
    // Without it the footer says there is no summary (readers scan).
    bool write_summary = true;
    std::string profile = "ros2";
    std::string library = "thermal_slam";
  };

  static absl::StatusOr<std::unique_ptr<McapWriter>> Open(
      const std::string& path, const Options& options);
  ~McapWriter();  // discards an unclosed file

  // The channel id of 'topic' with that schema (added on first use, with its
  // schema, which is added once per name). The same topic and schema with
  // another message encoding is InvalidArgument.
  absl::StatusOr<uint16_t> AddChannel(const std::string& topic,
                                      const std::string& schema_name,
                                      const std::string& schema_encoding,
                                      const std::string& schema_data,
                                      const std::string& message_encoding);

  // log_time and publish_time in nanoseconds.
  absl::Status Write(uint16_t channel_id, uint64_t log_time,
                     uint64_t publish_time, const std::vector<uint8_t>& data);

  absl::Status Close();
  int64_t messages_written() const { return message_count_; }

 private:
  struct Schema {
    uint16_t id;
    std::string encoding, data;
  };
  struct Channel {
    uint16_t id;
    uint16_t schema_id;
    std::string topic, schema_name, message_encoding;
  };

  McapWriter(const std::string& path, const Options& options);
  // Appends to the file, counting the offset and the data section's CRC.
  void Emit(const std::vector<uint8_t>& bytes, bool in_data_section);
  absl::Status FlushChunk();
  absl::Status WriteSummaryAndFooter();

  std::string path_;
  Options options_;
  std::ofstream file_;
  bool closed_ = false;
  uint64_t offset_ = 0;
  uint32_t data_crc_ = 0;

  std::map<std::string, Schema> schemas_;    // by name
  std::map<std::string, Channel> channels_;  // by topic and schema name
  std::vector<std::vector<uint8_t>> schema_records_, channel_records_;
  std::map<uint16_t, uint32_t> sequence_;
  std::map<uint16_t, uint64_t> channel_message_counts_;

  // The open chunk.
  std::vector<uint8_t> chunk_records_;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> chunk_index_;
  uint64_t chunk_start_time_ = 0, chunk_end_time_ = 0;
  bool chunk_has_messages_ = false;

  std::vector<std::vector<uint8_t>> chunk_index_records_;
  int64_t message_count_ = 0;
  uint64_t start_time_ = 0, end_time_ = 0;
};

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_MCAP_WRITER_H_
