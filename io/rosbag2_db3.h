#ifndef THERMAL_SLAM_IO_ROSBAG2_DB3_H_
#define THERMAL_SLAM_IO_ROSBAG2_DB3_H_

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

struct sqlite3;
struct sqlite3_stmt;

namespace thermal_slam {
namespace io {

// One message of a rosbag2 SQLite file.
struct Db3Message {
  std::string topic;
  std::string type;                  // e.g. "sensor_msgs/msg/Imu"
  std::string serialization_format;  // e.g. "cdr"
  int64_t timestamp = 0;             // nanoseconds (the recorder's clock)
  int64_t row_id = 0;
  std::vector<uint8_t> data;
};

// Reads a rosbag2 SQLite file (.db3) in timestamp order (ties in row order).
// Columns are read by name, so the schema versions of Foxy to Jazzy (with or
// without the schema table, offered_qos_profiles, type_description_hash) all
// work. When SQLite fails on a damaged page, the reader goes on through the
// messages table's own B-tree by row id: it skips the id ranges it cannot
// read, sorts the rows after the last delivered by (timestamp, id) and
// delivers them too. Then Next() returns a DataLoss error naming the file,
// where SQLite failed, the id ranges lost and how many rows were recovered.
class Db3Reader {
 public:
  // InvalidArgument for a file that is not SQLite or has no topics/messages
  // table (naming the missing table or column).
  static absl::StatusOr<std::unique_ptr<Db3Reader>> Open(
      const std::string& path);
  ~Db3Reader();

  absl::StatusOr<std::optional<Db3Message>> Next();
  int64_t total_messages() const { return total_; }
  int64_t read() const { return read_; }

 private:
  struct Topic {
    std::string name, type, serialization_format;
  };
  explicit Db3Reader(std::string path) : path_(std::move(path)) {}
  absl::Status Prepare();
  // After SQLite failed in the timestamp-ordered query: collects the keys of
  // the rows after the last delivered by row id (recovery_), noting damage_.
  void StartRecovery();
  // A seek for the first row id >= 'id': 'readable' is false when SQLite
  // fails on the way (a damaged page), 'row' is empty when there is none.
  struct RowSeek {
    bool readable = false;
    std::optional<int64_t> row;
  };
  RowSeek SeekRowId(int64_t id);
  // The next recovered row, or nullopt at their end.
  std::optional<Db3Message> NextRecovered();
  // A message from a row of a "SELECT * FROM messages" statement, or an
  // error when its topic id is unknown.
  absl::StatusOr<Db3Message> MessageFromRow(sqlite3_stmt* statement);

  std::string path_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* messages_ = nullptr;
  int topic_column_ = -1, timestamp_column_ = -1, data_column_ = -1,
      id_column_ = -1;
  std::map<int64_t, Topic> topics_;
  int64_t total_ = 0;
  int64_t read_ = 0;
  int64_t last_timestamp_ = 0;
  int64_t last_row_id_ = 0;
  uint64_t file_size_ = 0;  // bounds the rows recovery may collect
  absl::Status error_;
  bool done_ = false;
  // Recovery after damage: what went wrong, and the (timestamp, id) of the
  // rows still to deliver, in order.
  bool recovering_ = false;
  std::vector<std::string> damage_;
  std::vector<std::pair<int64_t, int64_t>> recovery_;
  size_t next_recovered_ = 0;
  int64_t num_recovered_ = 0;
  int64_t num_unreadable_recovered_ = 0;  // keys found, row then unreadable
};

// Writes a rosbag2 SQLite file with Humble's schema (version 3: tables schema,
// metadata, topics, messages, and the index on timestamp). Written to
// 'path'.active and renamed by Close().
class Db3Writer {
 public:
  static absl::StatusOr<std::unique_ptr<Db3Writer>> Open(
      const std::string& path);
  ~Db3Writer();  // discards an unclosed file

  // The id of 'topic', added on first use.
  absl::StatusOr<int64_t> AddTopic(const std::string& topic,
                                   const std::string& type);
  absl::Status Write(int64_t topic_id, int64_t timestamp,
                     const std::vector<uint8_t>& data);
  absl::Status Close();

  // Per topic name: type and message count (for metadata.yaml).
  struct TopicCount {
    std::string type;
    int64_t messages = 0;
  };
  const std::map<std::string, TopicCount>& topics() const { return counts_; }
  int64_t first_timestamp() const { return first_; }
  int64_t last_timestamp() const { return last_; }
  int64_t messages_written() const { return written_; }

 private:
  explicit Db3Writer(std::string path) : path_(std::move(path)) {}
  absl::Status Execute(const std::string& sql);

  std::string path_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_ = nullptr;
  std::map<std::string, int64_t> topic_ids_;
  std::map<std::string, TopicCount> counts_;
  std::map<int64_t, std::string> topic_names_;
  int64_t first_ = 0, last_ = 0, written_ = 0;
  bool closed_ = false;
};

// What a rosbag2 folder's metadata.yaml says that a reader needs. Parsed by a
// minimal reader of these keys only (there is no YAML library here).
struct Rosbag2Metadata {
  std::string storage_identifier;  // "sqlite3" or "mcap"
  std::vector<std::string> relative_file_paths;
  int64_t message_count = -1;
  std::string compression_mode;  // "" when not compressed
};

absl::StatusOr<Rosbag2Metadata> ParseRosbag2Metadata(const std::string& text,
                                                     const std::string& path);

// Writes metadata.yaml (rosbag2 metadata version 5) for one .db3 file.
absl::Status WriteRosbag2Metadata(const std::string& folder,
                                  const std::string& db3_name,
                                  const Db3Writer& writer);

// The files of a rosbag2 folder, in order: those metadata.yaml lists, or,
// without metadata.yaml, its .db3 and .mcap files sorted by name. NotFound when
// it has none.
absl::StatusOr<std::vector<std::string>> Rosbag2FolderFiles(
    const std::string& folder);

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_ROSBAG2_DB3_H_
