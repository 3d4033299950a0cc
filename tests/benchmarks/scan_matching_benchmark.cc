// Speed of the 2D scan matchers on a realistic submap: an office floor of 24 x
// 16 m (rooms, a corridor, an L-shaped obstacle, a pillar) mapped at 5 cm from
// 180 scans (2 x num_range_data) of a 361-beam 180-degree laser with 1 cm range
// noise, as the MIT CSAIL log's SICK; the matched scan has 181 points (what the
// adaptive voxel filter leaves). Options: the shipped Lua defaults.
//
//   build/benchmarks/scan_matching_benchmark --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true

#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "benchmark/benchmark.h"
#include "common/lua_configuration.h"
#include "common/math.h"
#include "glog/logging.h"
#include "mapping/probability_grid.h"
#include "mapping/range_data_inserter_2d.h"
#include "mapping/scan_matching/ceres_scan_matcher_2d.h"
#include "mapping/scan_matching/fast_correlative_scan_matcher_2d.h"
#include "mapping/scan_matching/real_time_correlative_scan_matcher_2d.h"
#include "mapping/submap_2d.h"
#include "mapping/testing/synthetic_room.h"
#include "proto/scan_matching_options.pb.h"
#include "proto/submaps_options.pb.h"

namespace thermal_slam {
namespace mapping {
namespace {

using testing::Segment;

constexpr int kNumBeams = 361;
constexpr double kFieldOfView = common::kPi;
constexpr double kMaxRange = 30.;
constexpr double kRangeNoise = 0.01;
constexpr double kMissLength = 5.;

std::vector<Segment> OfficeFloor() {
  std::vector<Segment> segments = testing::RoomWithLShapedObstacle(24., 16.);
  // A corridor along y = 8 with door gaps, and room partitions.
  const auto wall = [&](double x0, double y0, double x1, double y1) {
    segments.push_back({{x0, y0}, {x1, y1}});
  };
  wall(0., 7., 4., 7.);
  wall(5.5, 7., 11., 7.);
  wall(12.5, 7., 24., 7.);
  wall(0., 9., 8., 9.);
  wall(9.5, 9., 17., 9.);
  wall(18.5, 9., 24., 9.);
  wall(8., 9., 8., 16.);
  wall(17., 9., 17., 16.);
  wall(11., 0., 11., 3.);
  wall(20., 2., 22., 2.5);
  // Clutter along the corridor (cabinets, a bench), irregularly spaced.
  const auto box = [&](double x0, double y0, double x1, double y1) {
    wall(x0, y0, x1, y0);
    wall(x1, y0, x1, y1);
    wall(x1, y1, x0, y1);
    wall(x0, y1, x0, y0);
  };
  box(1.0, 8.6, 1.6, 9.0);
  box(6.2, 7.0, 7.4, 7.3);
  box(13.9, 8.5, 14.3, 9.0);
  box(15.5, 7.0, 16.1, 7.5);
  box(19.2, 8.7, 20.8, 9.0);
  return segments;
}

struct Scan {
  sensor::RangeData range_data_in_world;
  sensor::PointCloud matching_points;  // laser frame, every other beam
};

Scan SimulateScan(const std::vector<Segment>& segments,
                  const common::Rigid2d& pose, std::mt19937* rng) {
  std::normal_distribution<double> noise(0., kRangeNoise);
  Scan scan;
  scan.range_data_in_world.origin =
      Eigen::Vector3f(pose.translation().x(), pose.translation().y(), 0.f);
  for (int i = 0; i < kNumBeams; ++i) {
    const double angle =
        -kFieldOfView / 2. + kFieldOfView * i / (kNumBeams - 1);
    const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
    const double range = testing::RayCast(segments, pose.translation(),
                                          pose.rotation() * direction) +
                         noise(*rng);
    const bool is_return = range <= kMaxRange;
    const Eigen::Vector2d local = (is_return ? range : kMissLength) * direction;
    const Eigen::Vector2d world = pose * local;
    const Eigen::Vector3f world3(world.x(), world.y(), 0.f);
    if (!is_return) {
      scan.range_data_in_world.misses.push_back(world3);
      continue;
    }
    scan.range_data_in_world.returns.push_back(world3);
    if (i % 2 == 0) {
      scan.matching_points.emplace_back(local.x(), local.y(), 0.f);
    }
  }
  return scan;
}

// The robot's path: along the corridor and into two rooms, 180 poses.
common::Rigid2d PathPose(const int i) {
  const double s = i / 179.;
  return common::Rigid2d({2. + 18. * s, 8. + 0.6 * std::sin(6. * s)},
                         0.4 * std::sin(9. * s));
}

template <typename Message>
Message LoadDefaults(const std::string& table) {
  const common::ConfigurationFileResolver resolver(
      {std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files"});
  Message options;
  const absl::Status status = common::LoadLuaConfigurationFromString(
      resolver, "include \"mapping_2d.lua\"\nreturn " + table,
      "scan_matching_benchmark.lua", &options);
  CHECK(status.ok()) << status;
  return options;
}

struct World {
  World() : segments(OfficeFloor()), rng(1) {
    const auto submaps_options =
        LoadDefaults<proto::SubmapsOptions>("SUBMAPS_2D");
    const ProbabilityGridRangeDataInserter2D inserter(
        submaps_options.range_data_inserter());
    const double resolution = submaps_options.resolution();
    const int size = submaps_options.initial_size_in_cells();
    const Eigen::Vector2f origin = PathPose(0).translation().cast<float>();
    submap = std::make_unique<Submap2D>(
        origin, std::make_unique<ProbabilityGrid>(MapLimits(
                    resolution,
                    origin.cast<double>() +
                        0.5 * size * resolution * Eigen::Vector2d::Ones(),
                    CellLimits{size, size})));
    for (int i = 0; i < 2 * submaps_options.num_range_data(); ++i) {
      submap->InsertRangeData(
          SimulateScan(segments, PathPose(i % 180), &rng).range_data_in_world,
          inserter, /*max_side_in_cells=*/std::numeric_limits<int>::max());
    }
    submap->Finish();
    true_pose = common::Rigid2d({11.3, 8.2}, 0.25);
    scan = SimulateScan(segments, true_pose, &rng);
    // A local SLAM-sized prediction error (constant velocity at 5 Hz).
    initial_pose =
        common::Rigid2d(true_pose.translation() + Eigen::Vector2d(0.02, -0.015),
                        true_pose.rotation().angle() + common::DegToRad(0.5));
    // A loop-closure-sized one.
    loop_closure_initial_pose =
        common::Rigid2d(true_pose.translation() + Eigen::Vector2d(1.3, -0.8),
                        true_pose.rotation().angle() + common::DegToRad(12.));
  }

  std::vector<Segment> segments;
  std::mt19937 rng;
  std::unique_ptr<Submap2D> submap;
  common::Rigid2d true_pose;
  common::Rigid2d initial_pose;
  common::Rigid2d loop_closure_initial_pose;
  Scan scan;
};

const World& GetWorld() {
  static const World* const world = new World();
  return *world;
}

void ReportError(benchmark::State& state, const common::Rigid2d& pose) {
  const World& world = GetWorld();
  state.counters["error_mm"] =
      1e3 * (pose.translation() - world.true_pose.translation()).norm();
  state.counters["error_deg"] =
      common::RadToDeg(std::abs(common::NormalizeAngleDifference(
          pose.rotation().angle() - world.true_pose.rotation().angle())));
  state.counters["points"] = world.scan.matching_points.size();
}

void BM_CeresScanMatcher2D(benchmark::State& state) {
  const World& world = GetWorld();
  const scan_matching::CeresScanMatcher2D matcher(
      LoadDefaults<proto::CeresScanMatcherOptions2D>("CERES_SCAN_MATCHER_2D"));
  common::Rigid2d pose;
  for (auto _ : state) {
    matcher.Match(world.initial_pose.translation(), world.initial_pose,
                  world.scan.matching_points, world.submap->grid(), &pose,
                  nullptr);
    benchmark::DoNotOptimize(pose);
  }
  ReportError(state, pose);
}
BENCHMARK(BM_CeresScanMatcher2D)->Unit(benchmark::kMicrosecond);

void BM_RealTimeCorrelativeScanMatcher2D(benchmark::State& state) {
  const World& world = GetWorld();
  const scan_matching::RealTimeCorrelativeScanMatcher2D matcher(
      LoadDefaults<proto::RealTimeCorrelativeScanMatcherOptions2D>(
          "REAL_TIME_CORRELATIVE_SCAN_MATCHER_2D"));
  common::Rigid2d pose;
  for (auto _ : state) {
    benchmark::DoNotOptimize(matcher.Match(world.initial_pose,
                                           world.scan.matching_points,
                                           world.submap->grid(), &pose));
  }
  ReportError(state, pose);
}
BENCHMARK(BM_RealTimeCorrelativeScanMatcher2D)->Unit(benchmark::kMicrosecond);

proto::FastCorrelativeScanMatcherOptions2D FastOptions() {
  return LoadDefaults<proto::FastCorrelativeScanMatcherOptions2D>(
      "FAST_CORRELATIVE_SCAN_MATCHER_2D");
}

void BM_FastCorrelativePrecomputation2D(benchmark::State& state) {
  const World& world = GetWorld();
  const auto options = FastOptions();
  for (auto _ : state) {
    scan_matching::FastCorrelativeScanMatcher2D matcher(world.submap->grid(),
                                                        options);
    benchmark::DoNotOptimize(&matcher);
  }
  const CellLimits& limits = world.submap->grid().limits().cell_limits();
  state.counters["cells"] = limits.num_x_cells * limits.num_y_cells;
}
BENCHMARK(BM_FastCorrelativePrecomputation2D)->Unit(benchmark::kMillisecond);

void BM_FastCorrelativeScanMatcher2D(benchmark::State& state) {
  const World& world = GetWorld();
  const scan_matching::FastCorrelativeScanMatcher2D matcher(
      world.submap->grid(), FastOptions());
  float score = 0.f;
  common::Rigid2d pose;
  for (auto _ : state) {
    CHECK(matcher.Match(world.loop_closure_initial_pose,
                        world.scan.matching_points, 0.5f, &score, &pose));
  }
  ReportError(state, pose);
  state.counters["score"] = score;
}
BENCHMARK(BM_FastCorrelativeScanMatcher2D)->Unit(benchmark::kMillisecond);

void BM_FastCorrelativeScanMatcher2DFullSubmap(benchmark::State& state) {
  const World& world = GetWorld();
  const scan_matching::FastCorrelativeScanMatcher2D matcher(
      world.submap->grid(), FastOptions());
  float score = 0.f;
  common::Rigid2d pose;
  for (auto _ : state) {
    CHECK(matcher.MatchFullSubmap(world.scan.matching_points, 0.5f, &score,
                                  &pose));
  }
  ReportError(state, pose);
  state.counters["score"] = score;
}
BENCHMARK(BM_FastCorrelativeScanMatcher2DFullSubmap)
    ->Unit(benchmark::kMillisecond);

void BM_InsertRangeData2D(benchmark::State& state) {
  const World& world = GetWorld();
  const auto submaps_options =
      LoadDefaults<proto::SubmapsOptions>("SUBMAPS_2D");
  const ProbabilityGridRangeDataInserter2D inserter(
      submaps_options.range_data_inserter());
  ProbabilityGrid grid = world.submap->grid();
  for (auto _ : state) {
    inserter.Insert(world.scan.range_data_in_world, &grid);
  }
}
BENCHMARK(BM_InsertRangeData2D)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam

BENCHMARK_MAIN();
