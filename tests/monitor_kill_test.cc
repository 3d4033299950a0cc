// The site database under a killed or concurrent `monitor add`: the add of a
// second site_floor session is killed with SIGKILL at 20 moments spread over
// its measured duration, and `monitor status` / `monitor report` run while it
// works. Each killed database must pass PRAGMA integrity_check and hold the
// state before the add or the state after a clean add, row for row; readers
// must succeed and see one of the two.

#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "gtest/gtest.h"
#include "sqlite3.h"
#include "tests/testing/run_program.h"
#include "tests/testing/simulated_session.h"

namespace thermal_slam {
namespace {

using Clock = std::chrono::steady_clock;

// A database's whole content as text (every row of every table, sorted),
// read with SQLite itself, independent of io::SiteDatabase. Opening runs the
// recovery the next `monitor` command would run. 'integrity' gets the result
// of PRAGMA integrity_check.
std::string DumpDatabase(const std::string& path, std::string* integrity) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) !=
      SQLITE_OK) {
    *integrity = "cannot open: " + std::string(sqlite3_errmsg(db));
    sqlite3_close(db);
    return "";
  }
  auto rows_of = [db](const std::string& sql) {
    std::vector<std::string> rows;
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr) !=
        SQLITE_OK) {
      rows.push_back("error: " + std::string(sqlite3_errmsg(db)));
    }
    while (statement != nullptr && sqlite3_step(statement) == SQLITE_ROW) {
      std::string row;
      for (int i = 0; i < sqlite3_column_count(statement); ++i) {
        char value[64];
        switch (sqlite3_column_type(statement, i)) {
          case SQLITE_INTEGER:
            std::snprintf(value, sizeof(value), "%lld",
                          sqlite3_column_int64(statement, i));
            row += value;
            break;
          case SQLITE_FLOAT:
            std::snprintf(value, sizeof(value), "%.17g",
                          sqlite3_column_double(statement, i));
            row += value;
            break;
          case SQLITE_NULL:
            row += "NULL";
            break;
          default:
            row += reinterpret_cast<const char*>(
                sqlite3_column_text(statement, i));
        }
        row += "|";
      }
      rows.push_back(row);
    }
    sqlite3_finalize(statement);
    return rows;
  };
  const std::vector<std::string> check = rows_of("PRAGMA integrity_check");
  // Rows end in '|'.
  *integrity =
      check.empty() ? "no result" : check[0].substr(0, check[0].size() - 1);
  std::string dump;
  for (const std::string& table :
       rows_of("SELECT name FROM sqlite_master WHERE type = 'table' ORDER "
               "BY name")) {
    const std::string name = table.substr(0, table.size() - 1);
    std::vector<std::string> rows = rows_of("SELECT * FROM " + name);
    std::sort(rows.begin(), rows.end());
    dump += "table " + name + "\n";
    for (const std::string& row : rows) dump += row + "\n";
  }
  sqlite3_close(db);
  return dump;
}

int64_t CountSessions(const std::string& dump) {
  const size_t begin = dump.find("table sessions\n");
  if (begin == std::string::npos) return -1;
  const size_t end = dump.find("table ", begin + 1);
  const std::string rows = dump.substr(begin, end - begin);
  return std::count(rows.begin(), rows.end(), '\n') - 1;
}

// Two site_floor sessions, the first in 'base' (closed, so the database is
// the one file), the second to be added.
struct Site {
  std::string directory;
  std::string base;
  std::string second_state;
};

Site MakeSite(const std::string& name) {
  Site site;
  const std::string first = testing::SimulateAndMap("site_floor", 1, 24.);
  site.second_state = testing::SimulateAndMap("site_floor", 2, 48.);
  site.directory = testing::MakeTemporaryDirectory(name);
  site.base = site.directory + "/base.db";
  const auto result = testing::RunThermalSlam(
      "monitor add --site=" + site.base + " --state=" + first);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_FALSE(std::filesystem::exists(site.base + "-wal"));
  return site;
}

std::vector<std::string> AddArguments(const Site& site,
                                      const std::string& database) {
  return {"monitor", "add", "--site=" + database,
          "--state=" + site.second_state, "--time=2026-06-03T08:00:00Z"};
}

// A copy of the base database at 'path' (and no log beside it).
void CopyBase(const Site& site, const std::string& path) {
  for (const char* suffix : {"", "-wal", "-shm"}) {
    std::filesystem::remove(path + suffix);
  }
  std::filesystem::copy_file(site.base, path);
}

TEST(MonitorKillTest, KilledAddLeavesTheSessionWhollyInOrOut) {
  const Site site = MakeSite("monitor_kill");
  ASSERT_FALSE(testing::ReadFileOrEmpty(site.base).empty());
  std::string integrity;
  const std::string before = DumpDatabase(site.base, &integrity);
  ASSERT_EQ(integrity, "ok");
  ASSERT_EQ(CountSessions(before), 1);

  // A clean add: the state after, and how long the add takes.
  const std::string clean = site.directory + "/clean.db";
  CopyBase(site, clean);
  const auto start = Clock::now();
  const pid_t clean_pid = testing::StartThermalSlam(
      AddArguments(site, clean), site.directory + "/clean.log");
  ASSERT_GT(clean_pid, 0);
  int status = 0;
  waitpid(clean_pid, &status, 0);
  const Clock::duration duration = Clock::now() - start;
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << testing::ReadFileOrEmpty(site.directory + "/clean.log");
  const std::string after = DumpDatabase(clean, &integrity);
  ASSERT_EQ(integrity, "ok");
  ASSERT_EQ(CountSessions(after), 2);

  constexpr int kPoints = 20;
  int killed = 0, corrupt = 0, half = 0, sessions_in = 0;
  for (int i = 0; i < kPoints; ++i) {
    const std::string path =
        site.directory + "/killed_" + std::to_string(i) + ".db";
    // Spread over the add's duration; if the add finished first (the machine
    // got faster), try again earlier.
    Clock::duration delay = duration * (2 * i + 1) / (2 * kPoints);
    Clock::duration killed_at = delay;
    bool was_killed = false;
    for (int attempt = 0; attempt < 5 && !was_killed; ++attempt) {
      CopyBase(site, path);
      const pid_t pid =
          testing::StartThermalSlam(AddArguments(site, path), path + ".log");
      ASSERT_GT(pid, 0);
      std::this_thread::sleep_for(delay);
      kill(pid, SIGKILL);
      killed_at = delay;
      waitpid(pid, &status, 0);
      was_killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
      delay = delay * 4 / 5;
    }
    killed += was_killed;
    const std::string dump = DumpDatabase(path, &integrity);
    const int64_t sessions = CountSessions(dump);
    const bool is_corrupt = integrity != "ok";
    const bool is_whole =
        (sessions == 1 && dump == before) || (sessions == 2 && dump == after);
    corrupt += is_corrupt;
    half += !is_corrupt && !is_whole;
    sessions_in += sessions == 2;
    EXPECT_EQ(integrity, "ok") << "kill point " << i << ": " << path;
    EXPECT_TRUE(is_whole) << "kill point " << i << " ("
                          << std::chrono::duration<double>(killed_at).count()
                          << " s): " << sessions << " sessions, " << path;
  }
  std::printf(
      "add took %.3f s; %d kill points, %d killed, %d with the session in, "
      "%d corrupt databases, %d half sessions\n",
      std::chrono::duration<double>(duration).count(), kPoints, killed,
      sessions_in, corrupt, half);
  EXPECT_EQ(killed, kPoints);
  EXPECT_EQ(corrupt, 0);
  EXPECT_EQ(half, 0);
}

TEST(MonitorKillTest, StatusAndReportWorkWhileAnAddRuns) {
  const Site site = MakeSite("monitor_concurrent");
  const std::string path = site.directory + "/site.db";
  CopyBase(site, path);
  const std::string status_command = "monitor status --site=" + path;
  const std::string report_command = "monitor report --site=" + path +
                                     " --output_dir=" + site.directory +
                                     "/report";
  const auto status_before = testing::RunThermalSlam(status_command);
  const auto report_before = testing::RunThermalSlam(report_command);
  ASSERT_EQ(status_before.exit_code, 0) << status_before.output;
  ASSERT_EQ(report_before.exit_code, 0) << report_before.output;

  const pid_t pid = testing::StartThermalSlam(AddArguments(site, path),
                                              site.directory + "/add.log");
  ASSERT_GT(pid, 0);
  std::vector<testing::ProgramResult> statuses, reports;
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    statuses.push_back(testing::RunThermalSlam(status_command));
    reports.push_back(testing::RunThermalSlam(report_command));
  }
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << testing::ReadFileOrEmpty(site.directory + "/add.log");
  const auto status_after = testing::RunThermalSlam(status_command);
  const auto report_after = testing::RunThermalSlam(report_command);
  ASSERT_EQ(status_after.exit_code, 0) << status_after.output;
  ASSERT_NE(status_after.output, status_before.output);

  ASSERT_FALSE(statuses.empty()) << "the add ended before a reader started";
  for (const testing::ProgramResult& result : statuses) {
    EXPECT_EQ(result.exit_code, 0) << result.output;
    EXPECT_TRUE(result.output == status_before.output ||
                result.output == status_after.output)
        << result.output;
  }
  for (const testing::ProgramResult& result : reports) {
    EXPECT_EQ(result.exit_code, 0) << result.output;
    EXPECT_TRUE(result.output == report_before.output ||
                result.output == report_after.output)
        << result.output;
  }
  std::printf("%zu status and %zu report runs during the add\n",
              statuses.size(), reports.size());
}

}  // namespace
}  // namespace thermal_slam
