#include "io/site_database.h"

#include <filesystem>
#include <functional>

#include "absl/strings/str_cat.h"
#include "sqlite3.h"

namespace thermal_slam {
namespace io {
namespace {

// Version 1. Samples are clustered by point (WITHOUT ROWID, primary key
// (point_id, session_id)): a point's series is one range scan; the session
// index serves per-session reads and deletes.
constexpr char kSchemaVersion1[] = R"sql(
CREATE TABLE site (
  id INTEGER PRIMARY KEY CHECK (id = 1),
  name TEXT NOT NULL
);
CREATE TABLE sessions (
  id INTEGER PRIMARY KEY,
  time_ns INTEGER NOT NULL,
  state_path TEXT NOT NULL,
  state_sha256 TEXT NOT NULL UNIQUE,
  site_name TEXT NOT NULL,
  hours_since_pour REAL,
  site_from_session_x REAL NOT NULL,
  site_from_session_y REAL NOT NULL,
  site_from_session_yaw REAL NOT NULL,
  registration_rms REAL NOT NULL,
  registration_fitness REAL NOT NULL,
  registration_coarse_score REAL NOT NULL
);
CREATE INDEX sessions_by_time ON sessions (time_ns, id);
CREATE TABLE walls (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL,
  start_x REAL NOT NULL, start_y REAL NOT NULL,
  end_x REAL NOT NULL, end_y REAL NOT NULL,
  normal_x REAL NOT NULL, normal_y REAL NOT NULL,
  floor_z REAL NOT NULL, height REAL NOT NULL,
  first_session_id INTEGER NOT NULL REFERENCES sessions (id)
);
CREATE TABLE measurement_points (
  id INTEGER PRIMARY KEY,
  wall_id INTEGER NOT NULL REFERENCES walls (id),
  x REAL NOT NULL, y REAL NOT NULL, z REAL NOT NULL,
  u REAL NOT NULL, v REAL NOT NULL
);
CREATE INDEX measurement_points_by_wall ON measurement_points (wall_id);
CREATE TABLE samples (
  point_id INTEGER NOT NULL REFERENCES measurement_points (id),
  session_id INTEGER NOT NULL REFERENCES sessions (id),
  temperature REAL NOT NULL,
  standard_deviation REAL NOT NULL,
  num_views INTEGER NOT NULL,
  PRIMARY KEY (point_id, session_id)
) WITHOUT ROWID;
CREATE INDEX samples_by_session ON samples (session_id);
CREATE TABLE reference_points (
  id INTEGER PRIMARY KEY,
  session_id INTEGER NOT NULL REFERENCES sessions (id),
  x REAL NOT NULL, y REAL NOT NULL,
  normal_x REAL NOT NULL, normal_y REAL NOT NULL
);
)sql";

// Version 2: what version 1 lacks.
constexpr char kSchemaVersion1To2[] = R"sql(
CREATE TABLE session_maps (
  session_id INTEGER PRIMARY KEY REFERENCES sessions (id),
  resolution REAL NOT NULL,
  origin_x REAL NOT NULL, origin_y REAL NOT NULL,
  png BLOB NOT NULL
);
)sql";

// Version 3: what version 2 lacks.
constexpr char kSchemaVersion2To3[] = R"sql(
CREATE TABLE session_probes (
  session_id INTEGER NOT NULL REFERENCES sessions (id),
  csv_line INTEGER NOT NULL,
  x REAL NOT NULL, y REAL NOT NULL, z REAL NOT NULL,
  reference REAL NOT NULL,
  measured REAL NOT NULL,
  corrected REAL NOT NULL,
  num_points INTEGER NOT NULL,
  PRIMARY KEY (session_id, csv_line)
);
)sql";

constexpr const char* kTables[] = {
    "site",    "sessions",         "walls",        "measurement_points",
    "samples", "reference_points", "session_maps", "session_probes"};

// Milliseconds a connection waits for another process's lock before failing.
// In WAL mode readers never wait for a writer; writers wait for each other
// and everyone waits briefly for a checkpoint or a log recovery.
constexpr int kBusyTimeoutMs = 10000;

// A prepared statement, finalized on destruction.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    status_ = sqlite3_prepare_v2(db, sql, -1, &statement_, nullptr);
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  bool ok() const { return status_ == SQLITE_OK; }
  sqlite3_stmt* get() { return statement_; }
  void Bind(int i, int64_t value) { sqlite3_bind_int64(statement_, i, value); }
  void Bind(int i, double value) { sqlite3_bind_double(statement_, i, value); }
  void Bind(int i, const std::string& value) {
    sqlite3_bind_text(statement_, i, value.data(),
                      static_cast<int>(value.size()), SQLITE_TRANSIENT);
  }
  void BindNull(int i) { sqlite3_bind_null(statement_, i); }
  void BindBlob(int i, const std::string& value) {
    sqlite3_bind_blob(statement_, i, value.data(),
                      static_cast<int>(value.size()), SQLITE_TRANSIENT);
  }
  std::string Blob(int column) {
    const void* data = sqlite3_column_blob(statement_, column);
    const int size = sqlite3_column_bytes(statement_, column);
    return data == nullptr ? std::string()
                           : std::string(static_cast<const char*>(data), size);
  }
  // SQLITE_ROW, SQLITE_DONE or an error code.
  int Step() { return sqlite3_step(statement_); }
  void Reset() {
    sqlite3_reset(statement_);
    sqlite3_clear_bindings(statement_);
  }
  int64_t Int(int column) { return sqlite3_column_int64(statement_, column); }
  double Double(int column) {
    return sqlite3_column_double(statement_, column);
  }
  bool IsNull(int column) {
    return sqlite3_column_type(statement_, column) == SQLITE_NULL;
  }
  std::string Text(int column) {
    const unsigned char* text = sqlite3_column_text(statement_, column);
    return text == nullptr ? std::string()
                           : std::string(reinterpret_cast<const char*>(text));
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* statement_ = nullptr;
  int status_;
};

SiteSessionRow ReadSession(Statement* s) {
  SiteSessionRow row;
  row.id = s->Int(0);
  row.time_ns = s->Int(1);
  row.state_path = s->Text(2);
  row.state_sha256 = s->Text(3);
  row.site_name = s->Text(4);
  if (!s->IsNull(5)) row.hours_since_pour = s->Double(5);
  row.site_from_session_x = s->Double(6);
  row.site_from_session_y = s->Double(7);
  row.site_from_session_yaw = s->Double(8);
  row.registration_rms = s->Double(9);
  row.registration_fitness = s->Double(10);
  row.registration_coarse_score = s->Double(11);
  return row;
}

constexpr char kSessionColumns[] =
    "id, time_ns, state_path, state_sha256, site_name, hours_since_pour, "
    "site_from_session_x, site_from_session_y, site_from_session_yaw, "
    "registration_rms, registration_fitness, registration_coarse_score";

// WAL: a session is committed by appending its pages and a commit record to
// the log, so a process killed at any point leaves either the old state (an
// incomplete log tail is ignored by the next opener) or the new one, and
// readers keep reading the last committed state meanwhile. synchronous=FULL
// syncs the log at every commit: a reported add survives a power cut too
// (NORMAL would be enough for kill -9; one fsync per session costs nothing).
constexpr char kJournalSettings[] =
    "PRAGMA journal_mode = WAL; PRAGMA synchronous = FULL";

SiteSampleRow ReadSample(Statement* s) {
  SiteSampleRow row;
  row.point_id = s->Int(0);
  row.session_id = s->Int(1);
  row.temperature = static_cast<float>(s->Double(2));
  row.standard_deviation = static_cast<float>(s->Double(3));
  row.num_views = static_cast<int32_t>(s->Int(4));
  return row;
}

}  // namespace

absl::Status SiteDatabase::Error(const std::string& what) const {
  return absl::InternalError(absl::StrCat("site database '", path_, "': ", what,
                                          ": ", sqlite3_errmsg(db_)));
}

absl::Status SiteDatabase::Execute(const std::string& sql) const {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message == nullptr ? "" : message;
    sqlite3_free(message);
    return absl::InternalError(absl::StrCat("site database '", path_,
                                            "': ", text,
                                            " (in: ", sql.substr(0, 60), ")"));
  }
  return absl::OkStatus();
}

absl::StatusOr<std::unique_ptr<SiteDatabase>> SiteDatabase::Open(
    const std::string& path, const bool create_if_missing) {
  std::error_code error;
  const bool exists = std::filesystem::exists(path, error);
  if (!exists && !create_if_missing) {
    return absl::NotFoundError(
        absl::StrCat("site database '", path, "' does not exist"));
  }
  sqlite3* db = nullptr;
  const int flags =
      SQLITE_OPEN_READWRITE | (create_if_missing ? SQLITE_OPEN_CREATE : 0);
  if (sqlite3_open_v2(path.c_str(), &db, flags, nullptr) != SQLITE_OK) {
    const std::string message =
        db == nullptr ? "out of memory" : sqlite3_errmsg(db);
    sqlite3_close(db);
    return absl::UnavailableError(
        absl::StrCat("cannot open site database '", path, "': ", message));
  }
  std::unique_ptr<SiteDatabase> database(new SiteDatabase(path, db));
  sqlite3_busy_timeout(db, kBusyTimeoutMs);
  absl::Status status = database->Execute("PRAGMA foreign_keys = ON");
  if (!status.ok()) return status;

  int version = -1;
  {
    Statement statement(db, "PRAGMA user_version");
    if (!statement.ok() || statement.Step() != SQLITE_ROW) {
      return absl::DataLossError(absl::StrCat(
          "'", path,
          "' is not a site database (SQLite says: ", sqlite3_errmsg(db), ")"));
    }
    version = static_cast<int>(statement.Int(0));
  }
  if (version > kSiteDatabaseSchemaVersion) {
    return absl::FailedPreconditionError(
        absl::StrCat("site database '", path, "' has schema version ", version,
                     "; this thermal_slam reads up to version ",
                     kSiteDatabaseSchemaVersion, " (update thermal_slam)"));
  }
  if (version == 0) {
    // A new file, or a SQLite file that is not ours: only an empty one is
    // given the schema.
    Statement tables(db, "SELECT count(*) FROM sqlite_master");
    if (!tables.ok() || tables.Step() != SQLITE_ROW) {
      return database->Error("cannot list tables");
    }
    if (tables.Int(0) != 0) {
      return absl::FailedPreconditionError(absl::StrCat(
          "'", path,
          "' is an SQLite database with other tables and no site schema "
          "version; not a site database"));
    }
    status = database->Execute(absl::StrCat(
        "BEGIN IMMEDIATE; ", kSchemaVersion1, kSchemaVersion1To2,
        kSchemaVersion2To3,
        " PRAGMA user_version = ", kSiteDatabaseSchemaVersion, "; COMMIT;"));
    if (!status.ok()) {
      database->Execute("ROLLBACK").IgnoreError();
      return status;
    }
  } else if (version < kSiteDatabaseSchemaVersion) {
    status = database->Execute(absl::StrCat(
        "BEGIN IMMEDIATE; ", version < 2 ? kSchemaVersion1To2 : "",
        kSchemaVersion2To3,
        " PRAGMA user_version = ", kSiteDatabaseSchemaVersion, "; COMMIT;"));
    if (!status.ok()) {
      database->Execute("ROLLBACK").IgnoreError();
      return status;
    }
  }
  for (const char* table : kTables) {
    Statement statement(
        db,
        "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND "
        "name = ?");
    statement.Bind(1, std::string(table));
    if (!statement.ok() || statement.Step() != SQLITE_ROW ||
        statement.Int(0) != 1) {
      return absl::DataLossError(absl::StrCat(
          "site database '", path, "' lacks the table '", table, "'"));
    }
  }
  // Only now, with the file known to be ours, is its journal mode changed.
  status = database->UseWriteAheadLog();
  if (!status.ok()) return status;
  return database;
}

absl::Status SiteDatabase::UseWriteAheadLog() {
  absl::Status status = Execute(kJournalSettings);
  if (!status.ok()) return status;
  // journal_mode reports the mode it got: a file system without shared
  // memory (e.g. some network mounts) keeps the old one.
  Statement mode(db_, "PRAGMA journal_mode");
  if (!mode.ok() || mode.Step() != SQLITE_ROW) {
    return Error("cannot read the journal mode");
  }
  if (mode.Text(0) != "wal") {
    return absl::FailedPreconditionError(
        absl::StrCat("site database '", path_,
                     "': expected journal mode 'wal' (so that readers work "
                     "during 'monitor add'), SQLite kept '",
                     mode.Text(0), "'; is the file on a local file system?"));
  }
  return absl::OkStatus();
}

SiteDatabase::~SiteDatabase() { sqlite3_close(db_); }

absl::StatusOr<int64_t> SiteDatabase::AddSession(
    const NewSessionRecord& record) {
  // IMMEDIATE: take the write lock now, so the duplicate check and the
  // inserts see the same database.
  absl::Status status = Execute("BEGIN IMMEDIATE");
  if (!status.ok()) return status;
  absl::StatusOr<int64_t> id = AddSessionInTransaction(record);
  if (!id.ok()) {
    Execute("ROLLBACK").IgnoreError();
    return id.status();
  }
  status = Execute("COMMIT");
  if (!status.ok()) {
    Execute("ROLLBACK").IgnoreError();
    return status;
  }
  return id;
}

absl::StatusOr<int64_t> SiteDatabase::AddSessionInTransaction(
    const NewSessionRecord& record) {
  const SiteSessionRow& session = record.session;
  {
    Statement find(db_,
                   "SELECT id, state_path FROM sessions WHERE "
                   "state_sha256 = ?");
    find.Bind(1, session.state_sha256);
    const int result = find.Step();
    if (result == SQLITE_ROW) {
      return absl::AlreadyExistsError(absl::StrCat(
          "site database '", path_,
          "' already holds this state file as "
          "session ",
          find.Int(0), " (added from '", find.Text(1), "', SHA-256 ",
          session.state_sha256, "); nothing was changed"));
    }
    if (result != SQLITE_DONE) return Error("cannot look up the session");
  }
  if (record.based_on_sessions >= 0) {
    Statement count(db_, "SELECT count(*) FROM sessions");
    if (!count.ok() || count.Step() != SQLITE_ROW) {
      return Error("cannot count the sessions");
    }
    if (count.Int(0) != record.based_on_sessions) {
      return absl::AbortedError(absl::StrCat(
          "site database '", path_,
          "' changed while the session was being computed (expected ",
          record.based_on_sessions, " sessions, found ", count.Int(0),
          ": another add ran meanwhile); nothing was changed, add it again"));
    }
  }
  {
    Statement site(db_, "INSERT OR IGNORE INTO site (id, name) VALUES (1, ?)");
    site.Bind(1, session.site_name);
    if (site.Step() != SQLITE_DONE) return Error("cannot write the site");
  }
  Statement insert_session(
      db_,
      "INSERT INTO sessions (time_ns, state_path, state_sha256, site_name, "
      "hours_since_pour, site_from_session_x, site_from_session_y, "
      "site_from_session_yaw, registration_rms, registration_fitness, "
      "registration_coarse_score) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!insert_session.ok()) return Error("cannot prepare the session insert");
  insert_session.Bind(1, session.time_ns);
  insert_session.Bind(2, session.state_path);
  insert_session.Bind(3, session.state_sha256);
  insert_session.Bind(4, session.site_name);
  if (session.hours_since_pour) {
    insert_session.Bind(5, *session.hours_since_pour);
  } else {
    insert_session.BindNull(5);
  }
  insert_session.Bind(6, session.site_from_session_x);
  insert_session.Bind(7, session.site_from_session_y);
  insert_session.Bind(8, session.site_from_session_yaw);
  insert_session.Bind(9, session.registration_rms);
  insert_session.Bind(10, session.registration_fitness);
  insert_session.Bind(11, session.registration_coarse_score);
  if (insert_session.Step() != SQLITE_DONE) {
    return Error("cannot write the session");
  }
  const int64_t session_id = sqlite3_last_insert_rowid(db_);

  std::vector<int64_t> wall_ids;
  {
    Statement insert(
        db_,
        "INSERT INTO walls (name, start_x, start_y, end_x, end_y, normal_x, "
        "normal_y, floor_z, height, first_session_id) VALUES (?, ?, ?, ?, ?, "
        "?, ?, ?, ?, ?)");
    if (!insert.ok()) return Error("cannot prepare the wall insert");
    for (const SiteWallRow& wall : record.walls) {
      insert.Reset();
      insert.Bind(1, wall.name);
      insert.Bind(2, wall.start_x);
      insert.Bind(3, wall.start_y);
      insert.Bind(4, wall.end_x);
      insert.Bind(5, wall.end_y);
      insert.Bind(6, wall.normal_x);
      insert.Bind(7, wall.normal_y);
      insert.Bind(8, wall.floor_z);
      insert.Bind(9, wall.height);
      insert.Bind(10, session_id);
      if (insert.Step() != SQLITE_DONE) return Error("cannot write a wall");
      wall_ids.push_back(sqlite3_last_insert_rowid(db_));
    }
  }
  std::vector<int64_t> point_ids;
  {
    Statement insert(db_,
                     "INSERT INTO measurement_points (wall_id, x, y, z, u, v) "
                     "VALUES (?, ?, ?, ?, ?, ?)");
    if (!insert.ok()) return Error("cannot prepare the point insert");
    for (size_t i = 0; i < record.points.size(); ++i) {
      const NewSessionRecord::Point& point = record.points[i];
      int64_t wall_id = point.row.wall_id;
      if (point.new_wall_index >= 0) {
        if (point.new_wall_index >= static_cast<int64_t>(wall_ids.size())) {
          return absl::InvalidArgumentError(
              absl::StrCat("new point ", i, " names new wall ",
                           point.new_wall_index, " of ", wall_ids.size()));
        }
        wall_id = wall_ids[point.new_wall_index];
      }
      insert.Reset();
      insert.Bind(1, wall_id);
      insert.Bind(2, point.row.x);
      insert.Bind(3, point.row.y);
      insert.Bind(4, point.row.z);
      insert.Bind(5, point.row.u);
      insert.Bind(6, point.row.v);
      if (insert.Step() != SQLITE_DONE) {
        return Error(
            absl::StrCat("cannot write point ", i, " (wall ", wall_id, ")"));
      }
      point_ids.push_back(sqlite3_last_insert_rowid(db_));
    }
  }
  {
    Statement insert(db_,
                     "INSERT INTO samples (point_id, session_id, temperature, "
                     "standard_deviation, num_views) VALUES (?, ?, ?, ?, ?)");
    if (!insert.ok()) return Error("cannot prepare the sample insert");
    for (size_t i = 0; i < record.samples.size(); ++i) {
      const NewSessionRecord::Sample& sample = record.samples[i];
      int64_t point_id = sample.row.point_id;
      if (sample.new_point_index >= 0) {
        if (sample.new_point_index >= static_cast<int64_t>(point_ids.size())) {
          return absl::InvalidArgumentError(
              absl::StrCat("sample ", i, " names new point ",
                           sample.new_point_index, " of ", point_ids.size()));
        }
        point_id = point_ids[sample.new_point_index];
      }
      insert.Reset();
      insert.Bind(1, point_id);
      insert.Bind(2, session_id);
      insert.Bind(3, static_cast<double>(sample.row.temperature));
      insert.Bind(4, static_cast<double>(sample.row.standard_deviation));
      insert.Bind(5, static_cast<int64_t>(sample.row.num_views));
      if (insert.Step() != SQLITE_DONE) {
        return Error(
            absl::StrCat("cannot write sample ", i, " (point ", point_id, ")"));
      }
    }
  }
  {
    Statement insert(db_,
                     "INSERT INTO reference_points (session_id, x, y, "
                     "normal_x, normal_y) VALUES (?, ?, ?, ?, ?)");
    if (!insert.ok()) return Error("cannot prepare the reference insert");
    for (const SiteReferencePointRow& point : record.reference_points) {
      insert.Reset();
      insert.Bind(1, session_id);
      insert.Bind(2, point.x);
      insert.Bind(3, point.y);
      insert.Bind(4, point.normal_x);
      insert.Bind(5, point.normal_y);
      if (insert.Step() != SQLITE_DONE) {
        return Error("cannot write a reference point");
      }
    }
  }
  if (record.map.has_value()) {
    Statement insert(db_,
                     "INSERT INTO session_maps (session_id, resolution, "
                     "origin_x, origin_y, png) VALUES (?, ?, ?, ?, ?)");
    if (!insert.ok()) return Error("cannot prepare the map insert");
    insert.Bind(1, session_id);
    insert.Bind(2, record.map->resolution);
    insert.Bind(3, record.map->origin_x);
    insert.Bind(4, record.map->origin_y);
    insert.BindBlob(5, record.map->png);
    if (insert.Step() != SQLITE_DONE) return Error("cannot write the map");
  }
  if (!record.probes.empty()) {
    Statement insert(db_,
                     "INSERT INTO session_probes (session_id, csv_line, x, y, "
                     "z, reference, measured, corrected, num_points) VALUES "
                     "(?, ?, ?, ?, ?, ?, ?, ?, ?)");
    if (!insert.ok()) return Error("cannot prepare the probe insert");
    for (const SiteSessionProbeRow& probe : record.probes) {
      insert.Reset();
      insert.Bind(1, session_id);
      insert.Bind(2, probe.csv_line);
      insert.Bind(3, probe.x);
      insert.Bind(4, probe.y);
      insert.Bind(5, probe.z);
      insert.Bind(6, probe.reference);
      insert.Bind(7, probe.measured);
      insert.Bind(8, probe.corrected);
      insert.Bind(9, probe.num_points);
      if (insert.Step() != SQLITE_DONE) return Error("cannot write a probe");
    }
  }
  return session_id;
}

absl::StatusOr<std::vector<SiteSessionProbeRow>> SiteDatabase::SessionProbes()
    const {
  Statement s(db_,
              "SELECT p.session_id, p.csv_line, p.x, p.y, p.z, p.reference, "
              "p.measured, p.corrected, p.num_points FROM session_probes p "
              "JOIN sessions ON sessions.id = p.session_id ORDER BY "
              "sessions.time_ns, sessions.id, p.csv_line");
  if (!s.ok()) return Error("cannot prepare the probe query");
  std::vector<SiteSessionProbeRow> rows;
  int result;
  while ((result = s.Step()) == SQLITE_ROW) {
    rows.push_back(SiteSessionProbeRow{s.Int(0), s.Int(1), s.Double(2),
                                       s.Double(3), s.Double(4), s.Double(5),
                                       s.Double(6), s.Double(7), s.Int(8)});
  }
  if (result != SQLITE_DONE) return Error("cannot read the probes");
  return rows;
}

absl::StatusOr<std::vector<SiteSessionMapRow>> SiteDatabase::SessionMaps()
    const {
  Statement s(db_,
              "SELECT m.session_id, m.resolution, m.origin_x, m.origin_y, "
              "m.png FROM session_maps m JOIN sessions ON sessions.id = "
              "m.session_id ORDER BY sessions.time_ns, sessions.id");
  if (!s.ok()) return Error("cannot prepare the map query");
  std::vector<SiteSessionMapRow> rows;
  int result;
  while ((result = s.Step()) == SQLITE_ROW) {
    rows.push_back(SiteSessionMapRow{s.Int(0), s.Double(1), s.Double(2),
                                     s.Double(3), s.Blob(4)});
  }
  if (result != SQLITE_DONE) return Error("cannot read the maps");
  return rows;
}

absl::StatusOr<std::optional<SiteSessionRow>> SiteDatabase::FindSessionBySha256(
    const std::string& sha256) const {
  Statement s(db_, absl::StrCat("SELECT ", kSessionColumns,
                                " FROM sessions WHERE state_sha256 = ?")
                       .c_str());
  if (!s.ok()) return Error("cannot prepare the session query");
  s.Bind(1, sha256);
  const int result = s.Step();
  if (result == SQLITE_ROW)
    return std::optional<SiteSessionRow>(ReadSession(&s));
  if (result == SQLITE_DONE) return std::optional<SiteSessionRow>();
  return Error("cannot read the sessions");
}

absl::StatusOr<std::vector<SiteSessionRow>> SiteDatabase::Sessions() const {
  Statement s(db_, absl::StrCat("SELECT ", kSessionColumns,
                                " FROM sessions ORDER BY time_ns, id")
                       .c_str());
  if (!s.ok()) return Error("cannot prepare the session query");
  std::vector<SiteSessionRow> rows;
  int result;
  while ((result = s.Step()) == SQLITE_ROW) rows.push_back(ReadSession(&s));
  if (result != SQLITE_DONE) return Error("cannot read the sessions");
  return rows;
}

absl::StatusOr<std::vector<SiteWallRow>> SiteDatabase::Walls() const {
  Statement s(db_,
              "SELECT id, name, start_x, start_y, end_x, end_y, normal_x, "
              "normal_y, floor_z, height, first_session_id FROM walls ORDER "
              "BY id");
  if (!s.ok()) return Error("cannot prepare the wall query");
  std::vector<SiteWallRow> rows;
  int result;
  while ((result = s.Step()) == SQLITE_ROW) {
    SiteWallRow row;
    row.id = s.Int(0);
    row.name = s.Text(1);
    row.start_x = s.Double(2);
    row.start_y = s.Double(3);
    row.end_x = s.Double(4);
    row.end_y = s.Double(5);
    row.normal_x = s.Double(6);
    row.normal_y = s.Double(7);
    row.floor_z = s.Double(8);
    row.height = s.Double(9);
    row.first_session_id = s.Int(10);
    rows.push_back(row);
  }
  if (result != SQLITE_DONE) return Error("cannot read the walls");
  return rows;
}

absl::StatusOr<std::vector<SitePointRow>> SiteDatabase::Points() const {
  Statement s(db_,
              "SELECT id, wall_id, x, y, z, u, v FROM measurement_points "
              "ORDER BY id");
  if (!s.ok()) return Error("cannot prepare the point query");
  std::vector<SitePointRow> rows;
  int result;
  while ((result = s.Step()) == SQLITE_ROW) {
    rows.push_back(SitePointRow{s.Int(0), s.Int(1), s.Double(2), s.Double(3),
                                s.Double(4), s.Double(5), s.Double(6)});
  }
  if (result != SQLITE_DONE) return Error("cannot read the points");
  return rows;
}

namespace {

// False on a read error; the caller names the file (Error()).
bool ReadSamples(Statement* s, std::vector<SiteSampleRow>* rows) {
  int result;
  while ((result = s->Step()) == SQLITE_ROW) rows->push_back(ReadSample(s));
  return result == SQLITE_DONE;
}

constexpr char kSampleQuery[] =
    "SELECT samples.point_id, samples.session_id, samples.temperature, "
    "samples.standard_deviation, samples.num_views FROM samples JOIN "
    "sessions ON sessions.id = samples.session_id";

}  // namespace

absl::StatusOr<std::vector<SiteSampleRow>> SiteDatabase::Samples() const {
  Statement s(db_, absl::StrCat(kSampleQuery,
                                " ORDER BY samples.point_id, "
                                "sessions.time_ns, sessions.id")
                       .c_str());
  if (!s.ok()) return Error("cannot prepare the sample query");
  std::vector<SiteSampleRow> rows;
  if (!ReadSamples(&s, &rows)) return Error("cannot read the samples");
  return rows;
}

absl::StatusOr<std::vector<SiteSampleRow>> SiteDatabase::SamplesOfPoint(
    const int64_t point_id) const {
  Statement s(db_, absl::StrCat(kSampleQuery,
                                " WHERE samples.point_id = ? ORDER BY "
                                "sessions.time_ns, sessions.id")
                       .c_str());
  if (!s.ok()) return Error("cannot prepare the sample query");
  s.Bind(1, point_id);
  std::vector<SiteSampleRow> rows;
  if (!ReadSamples(&s, &rows))
    return Error("cannot read the samples of a point");
  return rows;
}

absl::StatusOr<std::vector<SiteSampleRow>> SiteDatabase::SamplesOfSession(
    const int64_t session_id) const {
  Statement s(db_, absl::StrCat(kSampleQuery,
                                " WHERE samples.session_id = ? ORDER BY "
                                "samples.point_id")
                       .c_str());
  if (!s.ok()) return Error("cannot prepare the sample query");
  s.Bind(1, session_id);
  std::vector<SiteSampleRow> rows;
  if (!ReadSamples(&s, &rows))
    return Error("cannot read the samples of a session");
  return rows;
}

absl::StatusOr<std::vector<SiteReferencePointRow>>
SiteDatabase::ReferencePoints() const {
  Statement s(db_,
              "SELECT x, y, normal_x, normal_y FROM reference_points ORDER "
              "BY id");
  if (!s.ok()) return Error("cannot prepare the reference query");
  std::vector<SiteReferencePointRow> rows;
  int result;
  while ((result = s.Step()) == SQLITE_ROW) {
    rows.push_back(SiteReferencePointRow{s.Double(0), s.Double(1), s.Double(2),
                                         s.Double(3)});
  }
  if (result != SQLITE_DONE) return Error("cannot read the reference points");
  return rows;
}

absl::StatusOr<int64_t> SiteDatabase::CountSamples() const {
  Statement s(db_, "SELECT count(*) FROM samples");
  if (!s.ok() || s.Step() != SQLITE_ROW) return Error("cannot count samples");
  return s.Int(0);
}

absl::Status SiteDatabase::ReadConsistently(
    const std::function<absl::Status()>& read) const {
  // DEFERRED: the snapshot is taken by the first read and kept until COMMIT;
  // in WAL mode it takes no lock that a writer waits for.
  absl::Status status = Execute("BEGIN DEFERRED");
  if (!status.ok()) return status;
  const absl::Status read_status = read();
  status = Execute("COMMIT");
  if (!read_status.ok()) return read_status;
  return status;
}

absl::Status SiteDatabase::CheckIntegrity() const {
  {
    Statement s(db_, "PRAGMA integrity_check");
    if (!s.ok() || s.Step() != SQLITE_ROW) {
      return Error("cannot run the integrity check");
    }
    const std::string result = s.Text(0);
    if (result != "ok") {
      return absl::DataLossError(
          absl::StrCat("site database '", path_, "' is damaged: ", result));
    }
  }
  Statement s(db_, "PRAGMA foreign_key_check");
  if (!s.ok()) return Error("cannot run the foreign key check");
  if (s.Step() == SQLITE_ROW) {
    return absl::DataLossError(
        absl::StrCat("site database '", path_, "': table ", s.Text(0), " row ",
                     s.Int(1), " refers to a missing row of ", s.Text(2)));
  }
  return absl::OkStatus();
}

}  // namespace io
}  // namespace thermal_slam
