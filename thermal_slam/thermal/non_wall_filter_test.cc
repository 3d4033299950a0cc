#include "thermal_slam/thermal/non_wall_filter.h"

#include "gtest/gtest.h"

namespace thermal_slam {
namespace thermal {
namespace {

proto::NonWallFilterOptions Options() {
  proto::NonWallFilterOptions options;
  options.set_enabled(true);
  options.set_max_temperature_stddev(1.0);
  options.set_min_viewpoint_baseline(0.5);
  options.set_max_inconsistent_fraction(0.3);
  options.set_min_segment_length(0.3);
  options.set_segment_connection_distance(0.15);
  return options;
}

ThermalMapPoint Point(double x, double y, double z, float stddev,
                      float baseline) {
  ThermalMapPoint p{};
  p.position = Eigen::Vector3f(x, y, z);
  p.normal = Eigen::Vector2f(0.f, 1.f);
  p.temperature = 25.f;
  p.standard_deviation = stddev;
  p.num_views = 6;
  p.viewpoint_baseline = baseline;
  return p;
}

// A wall along y = 0, and a handrail along y = 3 whose extruded columns are
// consistent up to the rail's top (0.65 m) and see the changing background
// above it; a short isolated stub (a pallet's corner seen once).
TEST(NonWallFilterTest, DropsTheRailKeepsTheWall) {
  std::vector<ThermalMapPoint> points;
  int num_wall = 0;
  for (double x = 0.025; x < 5.; x += 0.05) {
    for (double z = 0.05; z < 2.95; z += 0.05) {
      points.push_back(Point(x, 0.025, z, 0.3f, 2.f));
      ++num_wall;
      const float rail_stddev = z < 0.65 ? 0.3f : 2.5f;
      if (x > 1. && x < 4.)
        points.push_back(Point(x, 3.025, z, rail_stddev, 2.f));
    }
  }
  // Seen from one place only (no baseline): cannot be tested, but is short.
  int num_stub = 0;
  for (double z = 0.05; z < 2.95; z += 0.05) {
    points.push_back(Point(7.025, 7.025, z, 0.1f, 0.f));
    points.push_back(Point(7.075, 7.025, z, 0.1f, 0.f));
    num_stub += 2;
  }
  const NonWallFilterResult result =
      FilterNonWallPoints(points, 0.05, Options());
  int kept_wall = 0;
  for (const ThermalMapPoint& p : result.kept) {
    EXPECT_LT(p.position.y(), 0.1f) << "kept " << p.position.transpose();
    ++kept_wall;
  }
  EXPECT_EQ(kept_wall, num_wall);
  EXPECT_GT(result.num_dropped_by_consistency, 0);
  EXPECT_EQ(result.num_dropped_by_segment, num_stub);
}

TEST(NonWallFilterTest, AnInconsistentStreakOnAWallIsKept) {
  // A few noisy points (e.g. a window edge) do not condemn a wall column.
  std::vector<ThermalMapPoint> points;
  for (double x = 0.025; x < 2.; x += 0.05) {
    for (double z = 0.05; z < 2.95; z += 0.05) {
      points.push_back(
          Point(x, 0.025, z, z > 1.0 && z < 1.3 ? 3.f : 0.2f, 2.f));
    }
  }
  const NonWallFilterResult result =
      FilterNonWallPoints(points, 0.05, Options());
  EXPECT_EQ(result.kept.size(), points.size());
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
