#ifndef THERMAL_SLAM_IO_ROSBAG_FILE_H_
#define THERMAL_SLAM_IO_ROSBAG_FILE_H_

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/time.h"

namespace thermal_slam {
namespace io {

// The structure of a ROS bag (format 2.0), checked record by record with
// bounds checks. librosbag-storage trusts the offsets in a bag's index and
// reads past its buffers on a damaged file (a SIGBUS was seen with one flipped
// bit), so a bag is only handed to it after this check passed; a bag that
// fails it is read from the chunks that were found intact, those after the
// damage included (see ScanBagFile and OpenBagMessageReader).

struct BagConnection {
  std::string topic;
  std::string datatype;  // e.g. "sensor_msgs/LaserScan"
  std::string md5sum;
};

// One message data record inside a chunk.
struct BagMessageRecord {
  uint32_t connection = 0;
  common::Time time;    // the time the recorder received it
  uint32_t offset = 0;  // of the serialized message in the chunk's data
  uint32_t size = 0;    // bytes
};

struct BagChunk {
  uint64_t position = 0;    // byte offset of the chunk record in the file
  std::string compression;  // "none", "bz2" or "lz4"
  uint64_t data_position = 0;
  uint32_t compressed_size = 0;
  uint32_t uncompressed_size = 0;
  std::vector<BagMessageRecord> messages;  // in file order
};

// A part of a bag that could not be read and was skipped: a damaged chunk
// record, a damaged index, a truncated tail, a damaged bag header.
struct BagDamage {
  uint64_t position = 0;  // byte offset in the file where it starts
  uint64_t size = 0;      // bytes skipped from there
  // Messages (on all topics) lost with it; -1 when no intact index says.
  int64_t messages_lost = -1;
  std::string reason;  // what is wrong, e.g. "damaged bz2 chunk at byte ..."
};

struct BagFileScan {
  std::string path;
  uint64_t file_size = 0;
  std::map<uint32_t, BagConnection> connections;
  // The chunks whose records are intact, in file order (also those after a
  // damaged part).
  std::vector<BagChunk> chunks;
  int64_t message_count = 0;  // in 'chunks'
  // The damaged parts, in file order. Empty when the whole file, its index
  // included, is consistent, so that librosbag can read it safely.
  std::vector<BagDamage> damage;
};

// Scans the bag at 'path'. A file that is not a ROS bag at all, or one of the
// old format 1.2 ("#ROSRECORD V1.2"), is an error (InvalidArgument /
// Unimplemented) naming the file. Damage after the version line is reported
// in BagFileScan::damage: after a damaged part the scan goes on at the next
// intact record (a chunk the index names, else the next plausible record
// header, each read and checked whole before it is trusted), so only the
// damaged chunks' messages are lost.
absl::StatusOr<BagFileScan> ScanBagFile(const std::string& path);

// The decompressed data of 'chunk'.
absl::StatusOr<std::vector<uint8_t>> ReadChunkData(const BagFileScan& scan,
                                                   const BagChunk& chunk);

// One serialized message of a bag.
struct RawBagMessage {
  std::string topic;
  std::string datatype;
  std::string md5sum;
  common::Time bag_time;
  std::vector<uint8_t> bytes;
};

// Reads the messages of one bag on the topics 'topic_filter' accepts.
class BagMessageReader {
 public:
  virtual ~BagMessageReader() = default;
  // The next message, nullopt at the end; an error names the file and the
  // position (message number and bag time, or byte offset).
  virtual absl::StatusOr<std::optional<RawBagMessage>> Next() = 0;
  // Messages this reader will deliver if nothing fails.
  virtual int64_t total_messages() const = 0;
  // The parts of the bag skipped as damaged (known when it is opened).
  virtual const std::vector<BagDamage>& damage() const = 0;
};

using TopicFilter = std::function<bool(const std::string& topic)>;

// An intact bag is read with librosbag (rosbag::Bag, rosbag::View, in time
// order); a damaged one from its intact chunks, in time order too (as the
// View merges them), without the messages of its damaged parts (damage()).
absl::StatusOr<std::unique_ptr<BagMessageReader>> OpenBagMessageReader(
    const std::string& path, const TopicFilter& topic_filter);

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_ROSBAG_FILE_H_
