#include "io/site_database.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "common/testing/scratch_directory.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace io {
namespace {

std::string TemporaryPath(const std::string& name) {
  const std::filesystem::path directory =
      common::testing::ScratchDirectory("site_database_test");
  const std::filesystem::path path = directory / name;
  std::filesystem::remove(path);
  for (const char* suffix : {"-journal", "-wal", "-shm"}) {
    std::filesystem::remove(path.string() + suffix);
  }
  return path.string();
}

// One session with 'num_walls' new walls of 'points_per_wall' points each,
// every point sampled.
NewSessionRecord FirstSession(const std::string& sha, int num_walls,
                              int points_per_wall) {
  NewSessionRecord record;
  record.session.time_ns = 1000;
  record.session.state_path = "/data/" + sha + ".pbstream";
  record.session.state_sha256 = sha;
  record.session.site_name = "site_floor";
  record.session.hours_since_pour = 24.;
  record.session.registration_fitness = 1.;
  for (int w = 0; w < num_walls; ++w) {
    SiteWallRow wall;
    wall.name = "wall " + std::to_string(w + 1);
    wall.end_x = 4.;
    wall.normal_y = 1.;
    wall.height = 3.;
    record.walls.push_back(wall);
    for (int i = 0; i < points_per_wall; ++i) {
      NewSessionRecord::Point point;
      point.row.x = 0.1 * i;
      point.row.z = 0.1 * w;
      point.row.u = 0.1 * i;
      point.new_wall_index = w;
      record.points.push_back(point);
      NewSessionRecord::Sample sample;
      sample.row.temperature = 20.f + 0.01f * i;
      sample.row.standard_deviation = 0.2f;
      sample.row.num_views = 3;
      sample.new_point_index = static_cast<int64_t>(record.points.size()) - 1;
      record.samples.push_back(sample);
    }
  }
  record.reference_points.push_back({1., 2., 0., 1.});
  return record;
}

TEST(SiteDatabaseTest, CreatesWritesAndReadsBack) {
  const std::string path = TemporaryPath("site.db");
  auto db = SiteDatabase::Open(path, /*create_if_missing=*/true);
  ASSERT_TRUE(db.ok()) << db.status();
  auto id = (*db)->AddSession(FirstSession("aa", 2, 5));
  ASSERT_TRUE(id.ok()) << id.status();

  // A second session samples existing points only.
  NewSessionRecord second;
  second.session.time_ns = 500;  // earlier: sessions come back in time order
  second.session.state_sha256 = "bb";
  second.session.site_name = "site_floor";
  second.session.site_from_session_x = 1.5;
  second.session.site_from_session_yaw = 0.3;
  second.session.registration_rms = 0.01;
  second.session.registration_fitness = 0.9;
  const auto points = (*db)->Points();
  ASSERT_TRUE(points.ok());
  ASSERT_EQ(points->size(), 10u);
  NewSessionRecord::Sample sample;
  sample.row.point_id = (*points)[3].id;
  sample.row.temperature = 31.5f;
  sample.row.num_views = 7;
  second.samples.push_back(sample);
  ASSERT_TRUE((*db)->AddSession(second).ok());
  db->reset();

  db = SiteDatabase::Open(path, /*create_if_missing=*/false);
  ASSERT_TRUE(db.ok()) << db.status();
  const auto sessions = (*db)->Sessions();
  ASSERT_TRUE(sessions.ok());
  ASSERT_EQ(sessions->size(), 2u);
  EXPECT_EQ((*sessions)[0].state_sha256, "bb");
  EXPECT_FALSE((*sessions)[0].hours_since_pour.has_value());
  EXPECT_DOUBLE_EQ((*sessions)[0].site_from_session_x, 1.5);
  EXPECT_DOUBLE_EQ((*sessions)[0].site_from_session_yaw, 0.3);
  EXPECT_EQ((*sessions)[1].state_sha256, "aa");
  EXPECT_DOUBLE_EQ(*(*sessions)[1].hours_since_pour, 24.);
  const auto walls = (*db)->Walls();
  ASSERT_TRUE(walls.ok());
  ASSERT_EQ(walls->size(), 2u);
  EXPECT_EQ((*walls)[1].name, "wall 2");
  EXPECT_EQ((*walls)[1].first_session_id, *id);
  const auto series = (*db)->SamplesOfPoint((*points)[3].id);
  ASSERT_TRUE(series.ok());
  ASSERT_EQ(series->size(), 2u);
  EXPECT_FLOAT_EQ((*series)[0].temperature, 31.5f);  // session "bb" first
  EXPECT_FLOAT_EQ((*series)[1].temperature, 20.03f);
  EXPECT_EQ(*(*db)->CountSamples(), 11);
  EXPECT_EQ((*db)->ReferencePoints()->size(), 1u);
  EXPECT_TRUE((*db)->CheckIntegrity().ok());
}

TEST(SiteDatabaseTest, RefusesTheSameSessionTwiceAndChangesNothing) {
  const std::string path = TemporaryPath("twice.db");
  auto db = SiteDatabase::Open(path, true);
  ASSERT_TRUE(db.ok());
  ASSERT_TRUE((*db)->AddSession(FirstSession("cafe", 1, 4)).ok());
  NewSessionRecord again = FirstSession("cafe", 3, 4);
  again.session.state_path = "/elsewhere/copy.pbstream";
  const auto id = (*db)->AddSession(again);
  ASSERT_FALSE(id.ok());
  EXPECT_EQ(id.status().code(), absl::StatusCode::kAlreadyExists);
  EXPECT_NE(id.status().message().find("/data/cafe.pbstream"),
            std::string::npos)
      << id.status();
  EXPECT_EQ((*db)->Sessions()->size(), 1u);
  EXPECT_EQ((*db)->Walls()->size(), 1u);
  EXPECT_EQ((*db)->Points()->size(), 4u);
  EXPECT_EQ(*(*db)->CountSamples(), 4);
}

TEST(SiteDatabaseTest, AFailedWriteLeavesNothingBehind) {
  const std::string path = TemporaryPath("failed.db");
  auto db = SiteDatabase::Open(path, true);
  ASSERT_TRUE(db.ok());
  NewSessionRecord record = FirstSession("dd", 2, 3);
  record.samples.back().new_point_index = 99;  // out of range, at the end
  const auto id = (*db)->AddSession(record);
  ASSERT_FALSE(id.ok());
  EXPECT_EQ(id.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ((*db)->Sessions()->size(), 0u);
  EXPECT_EQ((*db)->Walls()->size(), 0u);
  EXPECT_EQ(*(*db)->CountSamples(), 0);
  // A reference to a point that does not exist violates the foreign key.
  record = FirstSession("ee", 1, 1);
  record.samples[0].new_point_index = -1;
  record.samples[0].row.point_id = 12345;
  EXPECT_FALSE((*db)->AddSession(record).ok());
  EXPECT_EQ((*db)->Sessions()->size(), 0u);
}

TEST(SiteDatabaseTest, RefusesFilesThatAreNotSiteDatabases) {
  const std::string text = TemporaryPath("text.db");
  { std::ofstream(text) << "this is not a database, just some text\n"; }
  auto db = SiteDatabase::Open(text, true);
  ASSERT_FALSE(db.ok());
  EXPECT_NE(db.status().message().find(text), std::string::npos);
  EXPECT_FALSE(SiteDatabase::Open(TemporaryPath("missing.db"), false).ok());
}

TEST(SiteDatabaseTest, KeepsEachSessionsMap) {
  const std::string path = TemporaryPath("maps.db");
  auto db = SiteDatabase::Open(path, true);
  ASSERT_TRUE(db.ok()) << db.status();
  NewSessionRecord record = FirstSession("m1", 1, 2);
  // Bytes with a zero inside: stored as a blob, not text.
  record.map =
      SiteSessionMapRow{0, 0.05, -3.5, 2.25, std::string("\x89PNG\0x", 6)};
  ASSERT_TRUE((*db)->AddSession(record).ok());
  ASSERT_TRUE((*db)->AddSession(FirstSession("m2", 0, 0)).ok());  // no map
  const auto maps = (*db)->SessionMaps();
  ASSERT_TRUE(maps.ok()) << maps.status();
  ASSERT_EQ(maps->size(), 1u);
  EXPECT_EQ((*maps)[0].session_id, (*(*db)->Sessions())[0].id);
  EXPECT_DOUBLE_EQ((*maps)[0].resolution, 0.05);
  EXPECT_DOUBLE_EQ((*maps)[0].origin_x, -3.5);
  EXPECT_DOUBLE_EQ((*maps)[0].origin_y, 2.25);
  EXPECT_EQ((*maps)[0].png, std::string("\x89PNG\0x", 6));
}

TEST(SiteDatabaseTest, KeepsEachSessionsProbes) {
  const std::string path = TemporaryPath("probes.db");
  auto db = SiteDatabase::Open(path, true);
  ASSERT_TRUE(db.ok()) << db.status();
  NewSessionRecord record = FirstSession("q1", 1, 2);
  record.probes.push_back(
      SiteSessionProbeRow{0, 3, 1.5, -2., 0.8, 21.25, 24.5, 21.3, 17});
  record.probes.push_back(
      SiteSessionProbeRow{0, 2, 4., 0.5, 1.2, 18., 21.1, 18.05, 9});
  ASSERT_TRUE((*db)->AddSession(record).ok());
  ASSERT_TRUE((*db)->AddSession(FirstSession("q2", 0, 0)).ok());  // none
  const auto probes = (*db)->SessionProbes();
  ASSERT_TRUE(probes.ok()) << probes.status();
  ASSERT_EQ(probes->size(), 2u);
  const SiteSessionProbeRow& first = (*probes)[0];  // CSV line order
  EXPECT_EQ(first.session_id, (*(*db)->Sessions())[0].id);
  EXPECT_EQ(first.csv_line, 2);
  EXPECT_DOUBLE_EQ(first.x, 4.);
  EXPECT_DOUBLE_EQ(first.z, 1.2);
  EXPECT_DOUBLE_EQ(first.reference, 18.);
  EXPECT_DOUBLE_EQ(first.measured, 21.1);
  EXPECT_DOUBLE_EQ(first.corrected, 18.05);
  EXPECT_EQ(first.num_points, 9);
  EXPECT_EQ((*probes)[1].csv_line, 3);
}

// A file written before session_probes existed (version 2) opens, gains the
// table and keeps its sessions and maps.
TEST(SiteDatabaseTest, UpgradesVersion2) {
  const std::string path = TemporaryPath("version2.db");
  {
    auto db = SiteDatabase::Open(path, true);
    ASSERT_TRUE(db.ok());
    NewSessionRecord record = FirstSession("v2", 1, 3);
    record.map = SiteSessionMapRow{0, 0.1, 0., 0., "png"};
    ASSERT_TRUE((*db)->AddSession(record).ok());
  }
  ASSERT_EQ(
      std::system(("python3 -c \"import sqlite3; c = sqlite3.connect('" + path +
                   "'); c.execute('DROP TABLE session_probes'); "
                   "c.execute('PRAGMA user_version = 2'); c.commit()\"")
                      .c_str()),
      0);
  auto db = SiteDatabase::Open(path, false);
  ASSERT_TRUE(db.ok()) << db.status();
  EXPECT_EQ((*db)->SessionMaps()->size(), 1u);
  EXPECT_TRUE((*db)->SessionProbes()->empty());
  NewSessionRecord record = FirstSession("v2b", 0, 0);
  record.probes.push_back(
      SiteSessionProbeRow{0, 2, 0., 0., 1., 20., 23., 20., 5});
  ASSERT_TRUE((*db)->AddSession(record).ok());
  EXPECT_EQ((*db)->SessionProbes()->size(), 1u);
  EXPECT_TRUE((*db)->CheckIntegrity().ok());
}

// A file written before session_maps existed (version 1) opens, gains the
// table and keeps its sessions.
TEST(SiteDatabaseTest, UpgradesVersion1) {
  const std::string path = TemporaryPath("version1.db");
  {
    auto db = SiteDatabase::Open(path, true);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE((*db)->AddSession(FirstSession("v1", 1, 3)).ok());
  }
  ASSERT_EQ(
      std::system(("python3 -c \"import sqlite3; c = sqlite3.connect('" + path +
                   "'); c.execute('DROP TABLE session_maps'); "
                   "c.execute('DROP TABLE session_probes'); "
                   "c.execute('PRAGMA user_version = 1'); c.commit()\"")
                      .c_str()),
      0);
  auto db = SiteDatabase::Open(path, false);
  ASSERT_TRUE(db.ok()) << db.status();
  EXPECT_EQ((*db)->Sessions()->size(), 1u);
  EXPECT_TRUE((*db)->SessionMaps()->empty());
  EXPECT_TRUE((*db)->SessionProbes()->empty());
  NewSessionRecord record = FirstSession("v1b", 0, 0);
  record.map = SiteSessionMapRow{0, 0.1, 0., 0., "png"};
  ASSERT_TRUE((*db)->AddSession(record).ok());
  EXPECT_EQ((*db)->SessionMaps()->size(), 1u);
  EXPECT_TRUE((*db)->CheckIntegrity().ok());
}

TEST(SiteDatabaseTest, RefusesANewerSchemaVersion) {
  const std::string path = TemporaryPath("newer.db");
  ASSERT_TRUE(SiteDatabase::Open(path, true).ok());
  ASSERT_EQ(std::system(("sqlite3 " + path +
                         " 'PRAGMA user_version = 99' 2>/dev/null || "
                         "python3 -c \"import sqlite3; "
                         "sqlite3.connect('" +
                         path + "').execute('PRAGMA user_version = 99')\"")
                            .c_str()),
            0);
  const auto db = SiteDatabase::Open(path, false);
  ASSERT_FALSE(db.ok());
  EXPECT_NE(db.status().message().find("schema version 99"), std::string::npos)
      << db.status();
}

TEST(SiteDatabaseTest, UsesTheWriteAheadLog) {
  const std::string path = TemporaryPath("wal.db");
  auto db = SiteDatabase::Open(path, true);
  ASSERT_TRUE(db.ok()) << db.status();
  ASSERT_TRUE((*db)->AddSession(FirstSession("aa", 1, 3)).ok());
  // Writes go to the log beside the file while a connection is open...
  EXPECT_TRUE(std::filesystem::exists(path + "-wal"));
  db->reset();
  // ... and the last one to close copies them into the file and removes it.
  EXPECT_FALSE(std::filesystem::exists(path + "-wal"));
  db = SiteDatabase::Open(path, false);
  ASSERT_TRUE(db.ok()) << db.status();
  EXPECT_EQ((*db)->Points()->size(), 3u);
}

TEST(SiteDatabaseTest, RefusesARecordComputedFromAnOlderState) {
  const std::string path = TemporaryPath("stale.db");
  auto db = SiteDatabase::Open(path, true);
  ASSERT_TRUE(db.ok());
  NewSessionRecord first = FirstSession("first", 1, 3);
  first.based_on_sessions = 0;
  ASSERT_TRUE((*db)->AddSession(first).ok());
  // Computed when the database was empty, like 'first': another add won.
  NewSessionRecord late = FirstSession("late", 1, 3);
  late.session.time_ns = 2000;
  late.based_on_sessions = 0;
  const auto id = (*db)->AddSession(late);
  ASSERT_FALSE(id.ok());
  EXPECT_EQ(id.status().code(), absl::StatusCode::kAborted);
  EXPECT_NE(id.status().message().find(path), std::string::npos) << id.status();
  EXPECT_EQ((*db)->Sessions()->size(), 1u);
  EXPECT_EQ((*db)->Walls()->size(), 1u);
  late.based_on_sessions = 1;
  EXPECT_TRUE((*db)->AddSession(late).ok());
}

// Starts a child process that adds 'num_sessions' sessions of 'num_walls'
// walls x 2000 sampled points each to 'path'; returns its pid.
pid_t StartWriter(const std::string& path, int num_sessions, int num_walls) {
  const pid_t child = fork();
  if (child != 0) return child;
  auto db = SiteDatabase::Open(path, false);
  if (!db.ok()) _exit(2);
  for (int i = 0; i < num_sessions; ++i) {
    NewSessionRecord record =
        FirstSession("big" + std::to_string(i), num_walls, 2000);
    record.session.time_ns = 2000 + i;
    if (!(*db)->AddSession(record).ok()) _exit(3);
  }
  _exit(0);
}

// Readers in this process while a child adds large sessions: no read fails
// (no SQLITE_BUSY) and each snapshot holds whole sessions only.
TEST(SiteDatabaseTest, ReadersSeeWholeSessionsWhileAWriterRuns) {
  const std::string path = TemporaryPath("concurrent.db");
  {
    auto db = SiteDatabase::Open(path, true);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE((*db)->AddSession(FirstSession("first", 1, 10)).ok());
  }
  constexpr int kSessions = 8, kWalls = 50;
  const pid_t child = StartWriter(path, kSessions, kWalls);
  ASSERT_GE(child, 0);
  int reads = 0, max_sessions_seen = 1;
  int status = 0;
  while (waitpid(child, &status, WNOHANG) == 0) {
    auto db = SiteDatabase::Open(path, false);
    ASSERT_TRUE(db.ok()) << db.status();
    int64_t sessions = 0, samples = 0;
    const absl::Status read = (*db)->ReadConsistently([&]() -> absl::Status {
      const auto rows = (*db)->Sessions();
      if (!rows.ok()) return rows.status();
      sessions = static_cast<int64_t>(rows->size());
      const auto count = (*db)->CountSamples();
      if (!count.ok()) return count.status();
      samples = *count;
      return absl::OkStatus();
    });
    ASSERT_TRUE(read.ok()) << read;
    EXPECT_EQ(samples, 10 + (sessions - 1) * kWalls * 2000);
    max_sessions_seen = std::max(max_sessions_seen, static_cast<int>(sessions));
    ++reads;
  }
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  // Some reads saw the writer half way through its sessions.
  EXPECT_GT(reads, kSessions);
  auto db = SiteDatabase::Open(path, false);
  ASSERT_TRUE(db.ok());
  EXPECT_EQ((*db)->Sessions()->size(), 1u + kSessions);
}

// A child process writes a large session and is killed with SIGKILL while
// the transaction is open; the reopened database holds the first session only
// and passes the integrity checks.
TEST(SiteDatabaseTest, KilledWriterLeavesTheDatabaseConsistent) {
  const std::string path = TemporaryPath("killed.db");
  {
    auto db = SiteDatabase::Open(path, true);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE((*db)->AddSession(FirstSession("first", 1, 10)).ok());
  }
  // Long enough (millions of rows) that the parent kills it half way.
  const pid_t child = StartWriter(path, 100, 200);
  ASSERT_GE(child, 0);
  // Wait until the child's open transaction has spilled pages into the
  // write-ahead log (more than a megabyte of it).
  const std::string log = path + "-wal";
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::seconds(60);
  bool log_grew = false;
  while (std::chrono::steady_clock::now() < deadline) {
    std::error_code error;
    if (std::filesystem::exists(log, error) &&
        std::filesystem::file_size(log, error) > (1u << 20)) {
      log_grew = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(log_grew);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the child finished before the kill";

  auto db = SiteDatabase::Open(path, false);
  ASSERT_TRUE(db.ok()) << db.status();
  EXPECT_TRUE((*db)->CheckIntegrity().ok());
  const auto sessions = (*db)->Sessions();
  ASSERT_TRUE(sessions.ok());
  // Whole sessions only: 10 samples of the first plus 400000 per completed one.
  const int64_t completed = static_cast<int64_t>(sessions->size()) - 1;
  EXPECT_EQ(*(*db)->CountSamples(), 10 + completed * 200 * 2000);
  EXPECT_EQ(static_cast<int64_t>((*db)->Points()->size()),
            10 + completed * 200 * 2000);
  // And it still takes writes.
  EXPECT_TRUE((*db)->AddSession(FirstSession("after", 1, 2)).ok());
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
