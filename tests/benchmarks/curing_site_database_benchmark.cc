// The site database at scale: 10^5 measurement points x 100 sessions (10^7
// samples). Builds the database once (the time per AddSession is printed),
// then times the reads the monitor and the report do.
//
//   build-X/benchmarks/curing_site_database_benchmark

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>

#include "benchmark/benchmark.h"
#include "io/site_database.h"

namespace thermal_slam {
namespace {

constexpr int kNumPoints = 100000;
constexpr int kNumSessions = 100;
constexpr int kPointsPerWall = 1000;

io::SiteDatabase* Database() {
  static io::SiteDatabase* database = [] {
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() /
        ("curing_site_database_benchmark_" + std::to_string(getpid()) + ".db");
    std::filesystem::remove(path);
    auto db = io::SiteDatabase::Open(path.string(), true);
    if (!db.ok()) {
      std::fprintf(stderr, "%s\n", std::string(db.status().message()).c_str());
      std::exit(1);
    }
    std::mt19937 rng(1);
    std::normal_distribution<float> noise(0.f, 0.3f);
    double first_s = 0., later_s = 0.;
    for (int s = 0; s < kNumSessions; ++s) {
      io::NewSessionRecord record;
      record.session.time_ns = int64_t{3600} * 1000000000 * (24 + s);
      record.session.state_sha256 = "session" + std::to_string(s);
      record.session.site_name = "benchmark";
      if (s == 0) {
        for (int w = 0; w < kNumPoints / kPointsPerWall; ++w) {
          io::SiteWallRow wall;
          wall.name = "wall " + std::to_string(w + 1);
          record.walls.push_back(wall);
          for (int i = 0; i < kPointsPerWall; ++i) {
            io::NewSessionRecord::Point point;
            point.row.x = 0.1 * (i % 100);
            point.row.z = 0.1 * (i / 100);
            point.new_wall_index = w;
            record.points.push_back(point);
          }
        }
      }
      for (int p = 0; p < kNumPoints; ++p) {
        io::NewSessionRecord::Sample sample;
        if (s == 0) {
          sample.new_point_index = p;
        } else {
          sample.row.point_id = p + 1;  // ids are assigned from 1
        }
        sample.row.temperature = 30.f - 0.1f * s + noise(rng);
        sample.row.standard_deviation = 0.2f;
        sample.row.num_views = 3;
        record.samples.push_back(sample);
      }
      const auto start = std::chrono::steady_clock::now();
      const auto id = (*db)->AddSession(record);
      const double seconds = std::chrono::duration<double>(
                                 std::chrono::steady_clock::now() - start)
                                 .count();
      if (!id.ok()) {
        std::fprintf(stderr, "%s\n",
                     std::string(id.status().message()).c_str());
        std::exit(1);
      }
      (s == 0 ? first_s : later_s) += seconds;
    }
    std::printf(
        "built %d points x %d sessions: first session (walls, points, "
        "samples) %.2f s, later sessions %.3f s each on average; file %.0f "
        "MB\n",
        kNumPoints, kNumSessions, first_s, later_s / (kNumSessions - 1),
        std::filesystem::file_size(path) / 1e6);
    return db->release();
  }();
  return database;
}

void BM_PointSeries(benchmark::State& state) {
  io::SiteDatabase* db = Database();
  std::mt19937 rng(2);
  std::uniform_int_distribution<int64_t> point(1, kNumPoints);
  for (auto _ : state) {
    const auto samples = db->SamplesOfPoint(point(rng));
    if (!samples.ok() || samples->size() != kNumSessions) {
      state.SkipWithError("wrong series");
    }
    benchmark::DoNotOptimize(samples);
  }
}
BENCHMARK(BM_PointSeries)->Unit(benchmark::kMicrosecond);

void BM_SessionSamples(benchmark::State& state) {
  io::SiteDatabase* db = Database();
  for (auto _ : state) {
    const auto samples = db->SamplesOfSession(kNumSessions / 2);
    if (!samples.ok() || samples->size() != kNumPoints) {
      state.SkipWithError("wrong session");
    }
    benchmark::DoNotOptimize(samples);
  }
}
BENCHMARK(BM_SessionSamples)->Unit(benchmark::kMillisecond);

void BM_DuplicateCheck(benchmark::State& state) {
  io::SiteDatabase* db = Database();
  for (auto _ : state) {
    const auto session = db->FindSessionBySha256("session42");
    benchmark::DoNotOptimize(session);
  }
}
BENCHMARK(BM_DuplicateCheck)->Unit(benchmark::kMicrosecond);

// What `monitor report` reads: every sample, by point then time.
void BM_AllSamples(benchmark::State& state) {
  io::SiteDatabase* db = Database();
  for (auto _ : state) {
    const auto samples = db->Samples();
    if (!samples.ok() ||
        samples->size() != static_cast<size_t>(kNumPoints) * kNumSessions) {
      state.SkipWithError("wrong count");
    }
    benchmark::DoNotOptimize(samples);
  }
}
BENCHMARK(BM_AllSamples)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace thermal_slam

BENCHMARK_MAIN();
