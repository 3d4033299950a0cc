#ifndef THERMAL_SLAM_IO_SITE_DATABASE_H_
#define THERMAL_SLAM_IO_SITE_DATABASE_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

struct sqlite3;

namespace thermal_slam {
namespace io {

// The curing monitor's site database: one SQLite file per site holding its
// walls, the fixed measurement points on them, every registered session and
// each session's temperature at each point. Plain rows only (io/ knows no
// SLAM types); thermal_slam/monitor/ converts them to curing::SiteSeries.
//
// Schema version (PRAGMA user_version) kSiteDatabaseSchemaVersion; a newer
// file is refused. Every write runs in one transaction, so a failure or a
// killed process leaves the database as it was before the write.
//
// The file is in WAL mode (write-ahead log, beside it as '<path>-wal' and
// '<path>-shm' while a connection is open), so readers work while a session
// is being added: a read transaction (ReadConsistently) sees the state
// before or after the add, never a part of it, and never waits for it.

// Version 2 added session_maps, version 3 session_probes; an older file is
// upgraded when opened.
inline constexpr int kSiteDatabaseSchemaVersion = 3;

struct SiteWallRow {
  int64_t id = 0;
  std::string name;
  double start_x = 0., start_y = 0., end_x = 0., end_y = 0.;
  double normal_x = 0., normal_y = 0.;
  double floor_z = 0., height = 0.;
  int64_t first_session_id = 0;  // the session that found it
};

struct SitePointRow {
  int64_t id = 0;
  int64_t wall_id = 0;
  double x = 0., y = 0., z = 0.;  // site frame
  double u = 0., v = 0.;          // along the wall, above its bottom edge
};

struct SiteSessionRow {
  int64_t id = 0;
  int64_t time_ns = 0;  // since the Unix epoch
  std::string state_path;
  std::string state_sha256;  // lower-case hex
  std::string site_name;     // from the state file's metadata
  std::optional<double> hours_since_pour;
  // Registration: the session's map frame in the site frame (x, y, yaw) and
  // its quality (the first session defines the site: identity, fitness 1).
  double site_from_session_x = 0., site_from_session_y = 0.;
  double site_from_session_yaw = 0.;
  double registration_rms = 0.;
  double registration_fitness = 0.;
  double registration_coarse_score = 0.;
};

struct SiteSampleRow {
  int64_t point_id = 0;
  int64_t session_id = 0;
  float temperature = 0.f;         // degC
  float standard_deviation = 0.f;  // degC
  int32_t num_views = 0;
};

// A wall point of the site's geometry (site frame, seen from above), the
// reference later sessions are registered against.
struct SiteReferencePointRow {
  double x = 0., y = 0.;
  double normal_x = 0., normal_y = 0.;
};

// A contact probe's reading that anchored a session's temperatures, and the
// residual left (monitor add --reference_temperatures).
struct SiteSessionProbeRow {
  int64_t session_id = 0;
  int64_t csv_line = 0;           // the reading's line in the probes' CSV
  double x = 0., y = 0., z = 0.;  // site frame (m)
  double reference = 0.;          // the probe's degC
  double measured = 0.;           // the session's map there, as measured
  double corrected = 0.;          // the same after the fitted correction
  int64_t num_points = 0;         // map points averaged
};

// A session's occupancy map (ROS map_server convention: 254 free, 0 occupied,
// 205 unknown) as a greyscale PNG, in the session's map frame: the site plan
// places it with the session's site_from_session.
struct SiteSessionMapRow {
  int64_t session_id = 0;
  double resolution = 0.;  // m per pixel
  // The lower-left corner of the lower-left pixel, session map frame (m).
  double origin_x = 0., origin_y = 0.;
  std::string png;
};

// Everything one session adds, written in one transaction. Ids of the new
// session, walls and points are assigned by AddSession.
struct NewSessionRecord {
  SiteSessionRow session;  // id ignored
  std::vector<SiteWallRow>
      walls;  // new walls; ids and first_session_id ignored
  struct Point {
    SitePointRow row;  // id ignored; wall_id used when new_wall_index < 0
    int64_t new_wall_index = -1;  // index into 'walls'
  };
  std::vector<Point> points;  // new points
  struct Sample {
    SiteSampleRow row;             // session_id ignored; point_id used when
                                   // new_point_index < 0
    int64_t new_point_index = -1;  // index into 'points'
  };
  std::vector<Sample> samples;
  std::vector<SiteReferencePointRow> reference_points;  // added to the site's
  // The number of sessions in the database the record was computed from (it
  // numbers walls and names existing points after them); AddSession refuses
  // the record (Aborted, nothing written) when another add committed since.
  // Sessions are never deleted, so the count identifies the state. -1: not
  // checked.
  int64_t based_on_sessions = -1;
  std::optional<SiteSessionMapRow> map;     // session_id ignored
  std::vector<SiteSessionProbeRow> probes;  // session_id ignored
};

class SiteDatabase {
 public:
  // Opens 'path'; creates the file and its schema when it does not exist and
  // 'create_if_missing'. Errors name the file: not a database, a newer schema
  // version, missing tables.
  static absl::StatusOr<std::unique_ptr<SiteDatabase>> Open(
      const std::string& path, bool create_if_missing);
  ~SiteDatabase();
  SiteDatabase(const SiteDatabase&) = delete;
  SiteDatabase& operator=(const SiteDatabase&) = delete;

  const std::string& path() const { return path_; }

  // Adds a session with its walls, points, samples and reference points in
  // one transaction; returns the session's id. AlreadyExists (and nothing
  // written) when a session with the same state_sha256 is in the database;
  // InvalidArgument for an index out of range or a reference to a wall/point
  // that does not exist.
  absl::StatusOr<int64_t> AddSession(const NewSessionRecord& record);

  absl::StatusOr<std::optional<SiteSessionRow>> FindSessionBySha256(
      const std::string& sha256) const;
  // In time order (then id).
  absl::StatusOr<std::vector<SiteSessionRow>> Sessions() const;
  absl::StatusOr<std::vector<SiteWallRow>> Walls() const;    // id order
  absl::StatusOr<std::vector<SitePointRow>> Points() const;  // id order
  // Every sample, by point id then session time.
  absl::StatusOr<std::vector<SiteSampleRow>> Samples() const;
  absl::StatusOr<std::vector<SiteSampleRow>> SamplesOfPoint(
      int64_t point_id) const;
  absl::StatusOr<std::vector<SiteSampleRow>> SamplesOfSession(
      int64_t session_id) const;
  absl::StatusOr<std::vector<SiteReferencePointRow>> ReferencePoints() const;
  // Session order (by time, then id); sessions without a map have no row.
  absl::StatusOr<std::vector<SiteSessionMapRow>> SessionMaps() const;
  // Every session's probes, in session then CSV line order.
  absl::StatusOr<std::vector<SiteSessionProbeRow>> SessionProbes() const;
  absl::StatusOr<int64_t> CountSamples() const;

  // PRAGMA integrity_check and foreign_key_check: OK or the first problem.
  absl::Status CheckIntegrity() const;

  // Runs 'read' in one read transaction: all its queries see the same state
  // of the database, even while another process adds a session. Returns the
  // first error of 'read' or of the transaction. Not nested.
  absl::Status ReadConsistently(
      const std::function<absl::Status()>& read) const;

 private:
  SiteDatabase(std::string path, sqlite3* db)
      : path_(std::move(path)), db_(db) {}
  absl::Status Execute(const std::string& sql) const;
  absl::Status UseWriteAheadLog();
  absl::Status Error(const std::string& what) const;
  absl::StatusOr<int64_t> AddSessionInTransaction(
      const NewSessionRecord& record);

  std::string path_;
  sqlite3* db_;
};

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_SITE_DATABASE_H_
