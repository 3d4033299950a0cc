// Fuzzes the import of a site database file (io/site_database.h): opening it
// (schema checks, the version 1 upgrade) and reading every table as
// `thermal_slam monitor status` and `report` do.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "io/site_database.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace io = thermal_slam::io;
  static thermal_slam::fuzz::FuzzInputFile file("fuzz_site.db");
  // A log left by the previous input would be replayed into this one.
  std::filesystem::remove(file.path() + "-wal");
  std::filesystem::remove(file.path() + "-shm");
  absl::StatusOr<std::unique_ptr<io::SiteDatabase>> database =
      io::SiteDatabase::Open(file.Write(data, size),
                             /*create_if_missing=*/false);
  if (!database.ok()) return 0;
  const io::SiteDatabase& db = **database;
  (void)db.ReadConsistently([&]() -> absl::Status {
    (void)db.Sessions();
    (void)db.Walls();
    (void)db.Points();
    (void)db.Samples();
    (void)db.SamplesOfPoint(1);
    (void)db.SamplesOfSession(1);
    (void)db.ReferencePoints();
    (void)db.SessionMaps();
    (void)db.CountSamples();
    (void)db.FindSessionBySha256(std::string(64, '0'));
    return absl::OkStatus();
  });
  (void)db.CheckIntegrity();
  return 0;
}
