#ifndef THERMAL_SLAM_IO_MCAP_READER_H_
#define THERMAL_SLAM_IO_MCAP_READER_H_

#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <queue>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace thermal_slam {
namespace io {

// One message of an MCAP file with what its channel and schema say.
struct McapMessage {
  std::string topic;
  std::string schema_name;       // e.g. "sensor_msgs/msg/Imu"
  std::string message_encoding;  // e.g. "cdr"
  uint64_t log_time = 0;         // nanoseconds
  uint64_t publish_time = 0;
  uint32_t sequence = 0;
  std::vector<uint8_t> data;
};

// Reads the messages of an MCAP file (https://mcap.dev/spec) in log time
// order (ties in file order), with chunks uncompressed, zstd or lz4.
//
// The summary section (schemas, channels, chunk indexes) is used when it is
// there and intact; otherwise (a recorder killed mid-file, a damaged summary)
// the file is scanned record by record, and messages outside chunks are read
// too. Every length is checked against the file and the chunk. A damaged
// chunk (bad CRC, data that does not decompress, a record that overruns) is
// skipped whole and the others are read; in the scan, a record whose framing
// is damaged is skipped up to the next byte where a chunk record plausibly
// starts (IsChunkAt), so the chunks after it are read too. After the last
// intact message Next()
// returns a DataLoss error naming the file, the byte offset of each damaged
// part and what was expected there, and keeps returning it.
class McapReader {
 public:
  // InvalidArgument when the file is not MCAP (no magic), NotFound when it
  // cannot be opened; damage after the header shows up in Next().
  static absl::StatusOr<std::unique_ptr<McapReader>> Open(
      const std::string& path);

  absl::StatusOr<std::optional<McapMessage>> Next();

  // Fraction of the chunks (by size) read so far, in [0, 1].
  double Progress() const;
  // From the summary's statistics; -1 when there is none.
  int64_t total_messages() const { return total_messages_; }
  // Whether the summary was used (false: linear scan).
  bool used_summary() const { return used_summary_; }
  const std::string& profile() const { return profile_; }
  // Damage found so far (empty when none), as Next() will report it.
  const std::vector<std::string>& damage() const { return damage_; }

 private:
  struct Schema {
    std::string name, encoding;
  };
  struct Channel {
    uint16_t schema_id = 0;
    std::string topic, message_encoding;
  };
  // A chunk record, or a run of messages outside chunks ('loose').
  struct Chunk {
    uint64_t position = 0;  // of the chunk record (the first loose message)
    uint64_t start_time = 0, end_time = 0;
    bool loose = false;
    // Where the chunk record is, from a chunk index (0: unknown).
    uint64_t record_length = 0;
    std::string compression;
    uint64_t records_position = 0;  // in the file
    uint64_t records_size = 0;      // compressed
    uint64_t uncompressed_size = 0;
    uint32_t crc = 0;
  };
  // A message found in a loaded chunk.
  struct Pending {
    uint64_t log_time;
    size_t chunk;    // index into chunks_
    uint64_t order;  // file order within the chunk
    std::shared_ptr<const std::vector<uint8_t>> records;
    uint64_t offset;  // of the message record's content in 'records'
    uint64_t size;
  };
  struct Later {
    bool operator()(const Pending& a, const Pending& b) const {
      if (a.log_time != b.log_time) return a.log_time > b.log_time;
      if (a.chunk != b.chunk) return a.chunk > b.chunk;
      return a.order > b.order;
    }
  };

  McapReader(const std::string& path, uint64_t file_size);
  absl::Status ReadBytes(uint64_t position, uint64_t size,
                         std::vector<uint8_t>* out);
  void AddDamage(const std::string& what);
  void ReadHeader();
  // The summary, if usable; false sends Open() to the linear scan.
  bool ReadSummary();
  void LinearScan();
  // The first position after 'damaged_at' where IsChunkAt holds, if any.
  std::optional<uint64_t> FindNextChunk(uint64_t damaged_at);
  // Whether a chunk record plausibly starts at 'position', whose first
  // 'available' bytes are at 'head': its fields parse, its compression is
  // known, its records fit in it, it fits in the file, and a record (or the
  // end of the file) follows it. Its CRC is checked when it is loaded.
  bool IsChunkAt(uint64_t position, const uint8_t* head, uint64_t available);
  // Fills in a chunk from its record's header (summary mode).
  bool ReadChunkHeader(Chunk* chunk);
  // Reads a chunk record's fields (content: after its prefix) into 'chunk';
  // the name of the field that is cut short, or "" when all are there.
  static std::string ReadChunkFields(const uint8_t* content, uint64_t size,
                                     uint64_t content_position, Chunk* chunk);
  // ReadChunkFields, noting damage when a field is cut short.
  bool ParseChunkFields(const uint8_t* content, uint64_t size,
                        uint64_t content_position, Chunk* chunk);
  // Decompresses and checks chunk 'index' and queues its messages.
  void LoadChunk(size_t index);
  void AddSchemaOrChannel(uint8_t op, const uint8_t* content, uint64_t size,
                          uint64_t position);

  std::string path_;
  uint64_t file_size_;
  std::ifstream file_;
  std::string profile_;
  std::map<uint16_t, Schema> schemas_;
  std::map<uint16_t, Channel> channels_;
  std::vector<Chunk> chunks_;  // sorted by start time, then position
  size_t next_chunk_ = 0;
  uint64_t chunk_bytes_ = 0, chunk_bytes_read_ = 0;
  std::priority_queue<Pending, std::vector<Pending>, Later> pending_;
  int64_t total_messages_ = -1;
  bool used_summary_ = false;
  bool has_footer_ = false;
  std::vector<std::string> damage_;
  bool finished_ = false;
};

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_MCAP_READER_H_
