#include "io/rosbag2_db3.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/strip.h"
#include "io/atomic_file.h"
#include "sqlite3.h"

namespace thermal_slam {
namespace io {
namespace {

constexpr char kActiveSuffix[] = ".active";
// Recovery gives up after this many unreadable id ranges (a file so damaged
// is mostly noise, and each range costs up to ~120 B-tree seeks).
constexpr size_t kMaxDamagedRanges = 100;
constexpr char kSqliteMagic[] = "SQLite format 3";  // and a NUL: 16 bytes

// Column indexes of a statement by name.
std::map<std::string, int> Columns(sqlite3_stmt* statement) {
  std::map<std::string, int> columns;
  for (int i = 0; i < sqlite3_column_count(statement); ++i) {
    columns[sqlite3_column_name(statement, i)] = i;
  }
  return columns;
}

std::string Text(sqlite3_stmt* statement, int column) {
  const unsigned char* text = sqlite3_column_text(statement, column);
  return text == nullptr ? std::string()
                         : std::string(reinterpret_cast<const char*>(text));
}

}  // namespace

Db3Reader::~Db3Reader() {
  if (messages_ != nullptr) sqlite3_finalize(messages_);
  if (db_ != nullptr) sqlite3_close(db_);
}

absl::StatusOr<std::unique_ptr<Db3Reader>> Db3Reader::Open(
    const std::string& path) {
  std::ifstream probe(path, std::ios::binary);
  if (!probe.is_open()) {
    return absl::NotFoundError(absl::StrCat(path, ": no such rosbag2 file"));
  }
  char magic[sizeof(kSqliteMagic)] = {};
  probe.read(magic, sizeof(magic));
  if (!probe || std::memcmp(magic, kSqliteMagic, sizeof(magic)) != 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        path, ": not a rosbag2 SQLite file (no \"SQLite format 3\" header)"));
  }
  auto reader = std::unique_ptr<Db3Reader>(new Db3Reader(path));
  std::error_code ignored;
  reader->file_size_ = std::filesystem::file_size(path, ignored);
  if (absl::Status s = reader->Prepare(); !s.ok()) return s;
  return reader;
}

absl::Status Db3Reader::Prepare() {
  if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) !=
      SQLITE_OK) {
    return absl::DataLossError(
        absl::StrCat(path_, ": SQLite cannot open it: ", sqlite3_errmsg(db_)));
  }
  const auto fail = [&](const std::string& what) {
    return absl::InvalidArgumentError(
        absl::StrCat(path_, ": ", what, " (", sqlite3_errmsg(db_), ")"));
  };
  sqlite3_stmt* topics = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT * FROM topics", -1, &topics, nullptr) !=
      SQLITE_OK) {
    return fail("no readable topics table: not a rosbag2 file, or damaged");
  }
  std::map<std::string, int> columns = Columns(topics);
  for (const char* name : {"id", "name", "type", "serialization_format"}) {
    if (!columns.count(name)) {
      sqlite3_finalize(topics);
      return absl::InvalidArgumentError(
          absl::StrCat(path_, ": the topics table has no column '", name, "'"));
    }
  }
  int step;
  while ((step = sqlite3_step(topics)) == SQLITE_ROW) {
    topics_[sqlite3_column_int64(topics, columns["id"])] =
        Topic{Text(topics, columns["name"]), Text(topics, columns["type"]),
              Text(topics, columns["serialization_format"])};
  }
  sqlite3_finalize(topics);
  if (step != SQLITE_DONE) {
    return absl::DataLossError(absl::StrCat(path_, ": damaged topics table (",
                                            sqlite3_errmsg(db_), ")"));
  }
  sqlite3_stmt* count = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT COUNT(*) FROM messages", -1, &count,
                         nullptr) == SQLITE_OK &&
      sqlite3_step(count) == SQLITE_ROW) {
    total_ = sqlite3_column_int64(count, 0);
  }
  sqlite3_finalize(count);
  if (sqlite3_prepare_v2(db_, "SELECT * FROM messages ORDER BY timestamp, id",
                         -1, &messages_, nullptr) != SQLITE_OK) {
    return fail("no readable messages table");
  }
  columns = Columns(messages_);
  for (const char* name : {"id", "topic_id", "timestamp", "data"}) {
    if (!columns.count(name)) {
      return absl::InvalidArgumentError(absl::StrCat(
          path_, ": the messages table has no column '", name, "'"));
    }
  }
  id_column_ = columns["id"];
  topic_column_ = columns["topic_id"];
  timestamp_column_ = columns["timestamp"];
  data_column_ = columns["data"];
  return absl::OkStatus();
}

absl::StatusOr<Db3Message> Db3Reader::MessageFromRow(
    sqlite3_stmt* const statement) {
  Db3Message message;
  message.row_id = sqlite3_column_int64(statement, id_column_);
  message.timestamp = sqlite3_column_int64(statement, timestamp_column_);
  const int64_t topic_id = sqlite3_column_int64(statement, topic_column_);
  const auto topic = topics_.find(topic_id);
  if (topic == topics_.end()) {
    return absl::DataLossError(
        absl::StrCat(path_, ": damaged: message row ", message.row_id,
                     " (timestamp ", message.timestamp, " ns) is on topic id ",
                     topic_id, ", which the topics table does not hold"));
  }
  message.topic = topic->second.name;
  message.type = topic->second.type;
  message.serialization_format = topic->second.serialization_format;
  const auto* blob =
      static_cast<const uint8_t*>(sqlite3_column_blob(statement, data_column_));
  const int size = sqlite3_column_bytes(statement, data_column_);
  if (blob != nullptr && size > 0) message.data.assign(blob, blob + size);
  return message;
}

absl::StatusOr<std::optional<Db3Message>> Db3Reader::Next() {
  if (!error_.ok()) return error_;
  if (done_) return std::nullopt;
  if (recovering_) {
    std::optional<Db3Message> message = NextRecovered();
    if (message.has_value()) return message;
    const std::string unreadable =
        num_unreadable_recovered_ > 1
            ? absl::StrCat("; ", num_unreadable_recovered_, " such rows in all")
            : "";
    error_ = absl::DataLossError(absl::StrCat(
        path_, ": damaged: ", absl::StrJoin(damage_, "; "), unreadable, "; ",
        num_recovered_,
        " messages after the damage were recovered by row id and delivered"));
    return error_;
  }
  const int step = sqlite3_step(messages_);
  if (step == SQLITE_DONE) {
    done_ = true;
    return std::nullopt;
  }
  if (step != SQLITE_ROW) {
    damage_.push_back(absl::StrCat(
        "SQLite fails after ", read_, " messages in timestamp order (the last ",
        "at timestamp ", last_timestamp_, " ns): ", sqlite3_errmsg(db_)));
    StartRecovery();
    return Next();
  }
  absl::StatusOr<Db3Message> message = MessageFromRow(messages_);
  if (!message.ok()) {
    error_ = message.status();
    return error_;
  }
  ++read_;
  last_timestamp_ = message->timestamp;
  last_row_id_ = message->row_id;
  return *std::move(message);
}

Db3Reader::RowSeek Db3Reader::SeekRowId(const int64_t id) {
  RowSeek seek;
  sqlite3_stmt* probe = nullptr;
  if (sqlite3_prepare_v2(db_,
                         "SELECT id FROM messages WHERE id >= ? ORDER BY id "
                         "LIMIT 1",
                         -1, &probe, nullptr) != SQLITE_OK) {
    return seek;
  }
  sqlite3_bind_int64(probe, 1, id);
  const int step = sqlite3_step(probe);
  seek.readable = step == SQLITE_ROW || step == SQLITE_DONE;
  if (step == SQLITE_ROW) seek.row = sqlite3_column_int64(probe, 0);
  sqlite3_finalize(probe);
  return seek;
}

void Db3Reader::StartRecovery() {
  recovering_ = true;
  sqlite3_finalize(messages_);
  messages_ = nullptr;
  sqlite3_stmt* keys = nullptr;
  if (sqlite3_prepare_v2(db_,
                         "SELECT id, timestamp FROM messages WHERE id >= ? "
                         "ORDER BY id",
                         -1, &keys, nullptr) != SQLITE_OK) {
    damage_.push_back(
        absl::StrCat("no row can be read by id: ", sqlite3_errmsg(db_)));
    return;
  }
  // A row takes at least a few bytes of its page.
  const size_t max_rows = static_cast<size_t>(file_size_ / 4);
  // Ids beyond this are not probed for (rosbag2 numbers rows from 1).
  constexpr int64_t kLastId = std::numeric_limits<int64_t>::max() / 2;
  int64_t from = std::numeric_limits<int64_t>::min();
  for (;;) {
    sqlite3_reset(keys);
    sqlite3_bind_int64(keys, 1, from);
    int step;
    int64_t first_unread = from;
    while ((step = sqlite3_step(keys)) == SQLITE_ROW) {
      const int64_t id = sqlite3_column_int64(keys, 0);
      // A damaged B-tree can lead back to rows already seen (a cycle) or
      // claim more rows than the file can hold: both are damage, not rows.
      if (id < first_unread || recovery_.size() >= max_rows) {
        step = SQLITE_CORRUPT;
        break;
      }
      const std::pair<int64_t, int64_t> key(sqlite3_column_int64(keys, 1), id);
      if (key > std::make_pair(last_timestamp_, last_row_id_)) {
        recovery_.push_back(key);
      }
      first_unread = id < kLastId ? id + 1 : kLastId;
    }
    if (step == SQLITE_DONE) break;
    if (recovery_.size() >= max_rows) {
      damage_.push_back(absl::StrCat("the table claims more rows than its ",
                                     file_size_, " bytes hold"));
      break;
    }
    // Unreadable from first_unread on: find the first readable id after it
    // (steps doubling, then bisection between the last bad and first good).
    int64_t bad = first_unread, good = bad, jump = 1;
    while (good < kLastId && !SeekRowId(good).readable) {
      bad = good;
      good = bad + jump;
      jump = std::min(2 * jump, kLastId);
    }
    if (good >= kLastId) {
      damage_.push_back(
          absl::StrCat("rows from id ", first_unread, " on are unreadable"));
      break;
    }
    while (good - bad > 1) {
      const int64_t middle = bad + (good - bad) / 2;
      (SeekRowId(middle).readable ? good : bad) = middle;
    }
    // Progress even where a seek reads what the scan could not: the scan
    // failed at the first row from first_unread, so that row is skipped.
    if (good == first_unread) {
      const std::optional<int64_t> row = SeekRowId(first_unread).row;
      if (!row.has_value() || *row >= kLastId) break;
      good = *row + 1;
    }
    damage_.push_back(absl::StrCat("rows of ids ", first_unread, " to ",
                                   good - 1, " are unreadable"));
    if (damage_.size() > kMaxDamagedRanges) {
      damage_.push_back(absl::StrCat("recovery stopped after ",
                                     kMaxDamagedRanges, " unreadable ranges"));
      break;
    }
    from = good;
  }
  sqlite3_finalize(keys);
  std::sort(recovery_.begin(), recovery_.end());
}

std::optional<Db3Message> Db3Reader::NextRecovered() {
  sqlite3_stmt* row = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT * FROM messages WHERE id = ?", -1, &row,
                         nullptr) != SQLITE_OK) {
    return std::nullopt;
  }
  std::optional<Db3Message> result;
  while (!result.has_value() && next_recovered_ < recovery_.size()) {
    const int64_t id = recovery_[next_recovered_++].second;
    sqlite3_reset(row);
    sqlite3_bind_int64(row, 1, id);
    absl::StatusOr<Db3Message> message =
        sqlite3_step(row) == SQLITE_ROW
            ? MessageFromRow(row)
            : absl::DataLossError(sqlite3_errmsg(db_));
    if (!message.ok()) {
      if (num_unreadable_recovered_++ == 0) {
        damage_.push_back(absl::StrCat("row ", id, " (found by id) cannot be ",
                                       "read: ", message.status().message()));
      }
      continue;
    }
    ++read_;
    ++num_recovered_;
    result = *std::move(message);
  }
  sqlite3_finalize(row);
  return result;
}

Db3Writer::~Db3Writer() {
  if (insert_ != nullptr) sqlite3_finalize(insert_);
  if (db_ != nullptr) sqlite3_close(db_);
  if (!closed_) {
    std::error_code ignored;
    std::filesystem::remove(path_ + kActiveSuffix, ignored);
  }
}

absl::Status Db3Writer::Execute(const std::string& sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error == nullptr ? "?" : error;
    sqlite3_free(error);
    return absl::UnavailableError(
        absl::StrCat(path_, kActiveSuffix, ": ", message, " (", sql, ")"));
  }
  return absl::OkStatus();
}

absl::StatusOr<std::unique_ptr<Db3Writer>> Db3Writer::Open(
    const std::string& path) {
  auto writer = std::unique_ptr<Db3Writer>(new Db3Writer(path));
  const std::string active = path + kActiveSuffix;
  std::error_code ignored;
  std::filesystem::remove(active, ignored);
  if (sqlite3_open(active.c_str(), &writer->db_) != SQLITE_OK) {
    return absl::UnavailableError(
        absl::StrCat("cannot create the rosbag2 file '", active, "'"));
  }
  // One transaction for the whole file: it is renamed into place only when
  // complete, so there is nothing to journal.
  for (const char* sql : {
           "PRAGMA journal_mode=OFF",
           "PRAGMA synchronous=OFF",
           "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, "
           "ros_distro TEXT NOT NULL)",
           "INSERT INTO schema VALUES(3, 'humble')",
           "CREATE TABLE metadata(id INTEGER PRIMARY KEY, metadata_version "
           "INTEGER NOT NULL, metadata TEXT NOT NULL)",
           "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, "
           "type TEXT NOT NULL, serialization_format TEXT NOT NULL, "
           "offered_qos_profiles TEXT NOT NULL)",
           "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER "
           "NOT NULL, timestamp INTEGER NOT NULL, data BLOB NOT NULL)",
           "CREATE INDEX timestamp_idx ON messages (timestamp ASC)",
           "BEGIN TRANSACTION",
       }) {
    if (absl::Status s = writer->Execute(sql); !s.ok()) return s;
  }
  if (sqlite3_prepare_v2(writer->db_,
                         "INSERT INTO messages (topic_id, timestamp, data) "
                         "VALUES (?, ?, ?)",
                         -1, &writer->insert_, nullptr) != SQLITE_OK) {
    return absl::InternalError(sqlite3_errmsg(writer->db_));
  }
  return writer;
}

absl::StatusOr<int64_t> Db3Writer::AddTopic(const std::string& topic,
                                            const std::string& type) {
  const auto it = topic_ids_.find(topic);
  if (it != topic_ids_.end()) {
    // rosbag2 holds one type per topic.
    if (counts_[topic].type != type) {
      return absl::InvalidArgumentError(
          absl::StrCat(path_, ": topic ", topic, " was added as ",
                       counts_[topic].type, ", not ", type));
    }
    return it->second;
  }
  const int64_t id = static_cast<int64_t>(topic_ids_.size()) + 1;
  sqlite3_stmt* insert = nullptr;
  sqlite3_prepare_v2(db_,
                     "INSERT INTO topics (id, name, type, "
                     "serialization_format, offered_qos_profiles) VALUES (?, "
                     "?, ?, 'cdr', '')",
                     -1, &insert, nullptr);
  sqlite3_bind_int64(insert, 1, id);
  sqlite3_bind_text(insert, 2, topic.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(insert, 3, type.c_str(), -1, SQLITE_TRANSIENT);
  const int step = sqlite3_step(insert);
  sqlite3_finalize(insert);
  if (step != SQLITE_DONE) {
    return absl::UnavailableError(absl::StrCat(path_, kActiveSuffix,
                                               ": adding topic ", topic, ": ",
                                               sqlite3_errmsg(db_)));
  }
  topic_ids_[topic] = id;
  topic_names_[id] = topic;
  counts_[topic].type = type;
  return id;
}

absl::Status Db3Writer::Write(int64_t topic_id, int64_t timestamp,
                              const std::vector<uint8_t>& data) {
  const auto name = topic_names_.find(topic_id);
  if (closed_ || name == topic_names_.end()) {
    return absl::FailedPreconditionError(
        absl::StrCat(path_, ": closed, or topic id ", topic_id, " not added"));
  }
  sqlite3_reset(insert_);
  sqlite3_bind_int64(insert_, 1, topic_id);
  sqlite3_bind_int64(insert_, 2, timestamp);
  sqlite3_bind_blob(insert_, 3, data.data(), static_cast<int>(data.size()),
                    SQLITE_STATIC);
  if (sqlite3_step(insert_) != SQLITE_DONE) {
    return absl::UnavailableError(absl::StrCat(
        path_, kActiveSuffix, ": writing a message: ", sqlite3_errmsg(db_)));
  }
  if (written_ == 0) first_ = last_ = timestamp;
  first_ = std::min(first_, timestamp);
  last_ = std::max(last_, timestamp);
  ++written_;
  ++counts_[name->second].messages;
  return absl::OkStatus();
}

absl::Status Db3Writer::Close() {
  if (closed_) return absl::OkStatus();
  if (absl::Status s = Execute("COMMIT"); !s.ok()) return s;
  sqlite3_finalize(insert_);
  insert_ = nullptr;
  if (sqlite3_close(db_) != SQLITE_OK) {
    return absl::UnavailableError(
        absl::StrCat(path_, kActiveSuffix, ": closing failed"));
  }
  db_ = nullptr;
  closed_ = true;
  std::error_code error;
  std::filesystem::rename(path_ + kActiveSuffix, path_, error);
  if (error) {
    return absl::UnavailableError(absl::StrCat("renaming '", path_,
                                               kActiveSuffix, "' to '", path_,
                                               "' failed: ", error.message()));
  }
  return absl::OkStatus();
}

absl::StatusOr<Rosbag2Metadata> ParseRosbag2Metadata(const std::string& text,
                                                     const std::string& path) {
  Rosbag2Metadata metadata;
  std::istringstream lines(text);
  std::string line;
  // Indentation of "relative_file_paths:" while its list is being read.
  int list_indent = -1;
  int top_indent = -1;  // of the keys under rosbag2_bagfile_information
  bool in_bagfile_information = false;
  int line_number = 0;
  while (std::getline(lines, line)) {
    ++line_number;
    const size_t comment = line.find(" #");
    if (comment != std::string::npos) line.resize(comment);
    const absl::string_view content = absl::StripAsciiWhitespace(line);
    if (content.empty() || content[0] == '#') continue;
    const int indent = static_cast<int>(line.find_first_not_of(' '));
    if (list_indent >= 0) {
      if (indent >= list_indent && absl::StartsWith(content, "- ")) {
        std::string item(absl::StripAsciiWhitespace(content.substr(2)));
        if (item.size() >= 2 && (item[0] == '"' || item[0] == '\'') &&
            item.back() == item[0]) {
          item = item.substr(1, item.size() - 2);
        }
        metadata.relative_file_paths.push_back(item);
        continue;
      }
      list_indent = -1;
    }
    const size_t colon = content.find(':');
    if (colon == absl::string_view::npos) continue;
    const std::string key(content.substr(0, colon));
    std::string value(absl::StripAsciiWhitespace(content.substr(colon + 1)));
    if (value.size() >= 2 && (value[0] == '"' || value[0] == '\'') &&
        value.back() == value[0]) {
      value = value.substr(1, value.size() - 2);
    }
    if (key == "rosbag2_bagfile_information") {
      in_bagfile_information = true;
      continue;
    }
    if (!in_bagfile_information) continue;
    if (top_indent < 0) top_indent = indent;
    if (indent != top_indent) continue;  // nested keys (files:, topics ...)
    if (key == "storage_identifier") {
      metadata.storage_identifier = value;
    } else if (key == "compression_mode") {
      metadata.compression_mode = value;
    } else if (key == "message_count") {
      if (!absl::SimpleAtoi(value, &metadata.message_count)) {
        return absl::InvalidArgumentError(
            absl::StrCat(path, ":", line_number, ": message_count '", value,
                         "' is not a number"));
      }
    } else if (key == "relative_file_paths") {
      if (value == "[]") continue;
      if (!value.empty()) {
        return absl::InvalidArgumentError(absl::StrCat(
            path, ":", line_number,
            ": relative_file_paths: expected a list of '- FILE' lines"));
      }
      list_indent = indent;
    }
  }
  if (!in_bagfile_information) {
    return absl::InvalidArgumentError(absl::StrCat(
        path, ": no 'rosbag2_bagfile_information:' key: not rosbag2 metadata"));
  }
  if (metadata.relative_file_paths.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": relative_file_paths lists no file"));
  }
  return metadata;
}

absl::Status WriteRosbag2Metadata(const std::string& folder,
                                  const std::string& db3_name,
                                  const Db3Writer& writer) {
  const int64_t start = writer.first_timestamp();
  const int64_t duration = writer.last_timestamp() - start;
  std::string text = absl::StrCat(
      "rosbag2_bagfile_information:\n"
      "  version: 5\n"
      "  storage_identifier: sqlite3\n"
      "  duration:\n"
      "    nanoseconds: ",
      duration,
      "\n"
      "  starting_time:\n"
      "    nanoseconds_since_epoch: ",
      start, "\n  message_count: ", writer.messages_written(),
      "\n  topics_with_message_count:\n");
  for (const auto& [name, topic] : writer.topics()) {
    absl::StrAppend(&text,
                    "    - topic_metadata:\n"
                    "        name: ",
                    name, "\n        type: ", topic.type,
                    "\n"
                    "        serialization_format: cdr\n"
                    "        offered_qos_profiles: \"\"\n"
                    "      message_count: ",
                    topic.messages, "\n");
  }
  absl::StrAppend(&text,
                  "  compression_format: \"\"\n"
                  "  compression_mode: \"\"\n"
                  "  relative_file_paths:\n"
                  "    - ",
                  db3_name,
                  "\n"
                  "  files:\n"
                  "    - path: ",
                  db3_name,
                  "\n"
                  "      starting_time:\n"
                  "        nanoseconds_since_epoch: ",
                  start,
                  "\n"
                  "      duration:\n"
                  "        nanoseconds: ",
                  duration,
                  "\n      message_count: ", writer.messages_written(), "\n");
  return WriteFileAtomically(
      (std::filesystem::path(folder) / "metadata.yaml").string(), text);
}

absl::StatusOr<std::vector<std::string>> Rosbag2FolderFiles(
    const std::string& folder) {
  const std::filesystem::path root(folder);
  const std::filesystem::path metadata_path = root / "metadata.yaml";
  std::vector<std::string> files;
  std::error_code error;
  if (std::filesystem::is_regular_file(metadata_path, error)) {
    std::ifstream in(metadata_path);
    std::stringstream text;
    text << in.rdbuf();
    absl::StatusOr<Rosbag2Metadata> metadata =
        ParseRosbag2Metadata(text.str(), metadata_path.string());
    if (!metadata.ok()) return metadata.status();
    if (!metadata->compression_mode.empty()) {
      return absl::UnimplementedError(absl::StrCat(
          metadata_path.string(), ": compression_mode '",
          metadata->compression_mode,
          "': compressed rosbag2 files are not read; decompress them first "
          "(ros2 bag convert)"));
    }
    for (const std::string& file : metadata->relative_file_paths) {
      files.push_back((root / file).string());
    }
    return files;
  }
  // No metadata.yaml (a recorder killed before writing it): the folder's
  // storage files by name.
  for (const auto& entry : std::filesystem::directory_iterator(root, error)) {
    const std::string extension = entry.path().extension().string();
    if (entry.is_regular_file() &&
        (extension == ".db3" || extension == ".mcap")) {
      files.push_back(entry.path().string());
    }
  }
  // name_2.db3 before name_10.db3.
  std::sort(files.begin(), files.end(),
            [](const std::string& a, const std::string& b) {
              return a.size() != b.size() ? a.size() < b.size() : a < b;
            });
  if (files.empty()) {
    return absl::NotFoundError(absl::StrCat(
        folder,
        ": a folder without metadata.yaml and without .db3 or .mcap "
        "files: not a rosbag2 recording"));
  }
  return files;
}

}  // namespace io
}  // namespace thermal_slam
