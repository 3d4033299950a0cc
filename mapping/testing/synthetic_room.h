#ifndef THERMAL_SLAM_MAPPING_TESTING_SYNTHETIC_ROOM_H_
#define THERMAL_SLAM_MAPPING_TESTING_SYNTHETIC_ROOM_H_

// A synthetic 2D world for tests and benchmarks of grids and scan matchers: a
// rectangular room with an L-shaped obstacle and a pillar, scanned by an ideal
// 2D laser.

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "Eigen/Core"
#include "common/math.h"
#include "common/rigid_transform.h"
#include "mapping/probability_grid.h"
#include "mapping/range_data_inserter_2d.h"
#include "sensor/range_data.h"

namespace thermal_slam {
namespace mapping {
namespace testing {

struct Segment {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
};

// Room [0, width] x [0, height]; an L of two 0.2 m thick arms near one corner;
// a 0.4 m square pillar.
inline std::vector<Segment> RoomWithLShapedObstacle(const double width = 10.,
                                                    const double height = 7.) {
  std::vector<Segment> segments;
  const auto add_box = [&](double x0, double y0, double x1, double y1) {
    segments.push_back({{x0, y0}, {x1, y0}});
    segments.push_back({{x1, y0}, {x1, y1}});
    segments.push_back({{x1, y1}, {x0, y1}});
    segments.push_back({{x0, y1}, {x0, y0}});
  };
  add_box(0., 0., width, height);
  // The L: a horizontal arm and a vertical arm sharing a corner.
  add_box(0.6 * width, 0.25 * height, 0.85 * width, 0.25 * height + 0.2);
  add_box(0.6 * width, 0.25 * height, 0.6 * width + 0.2, 0.6 * height);
  add_box(0.25 * width, 0.65 * height, 0.25 * width + 0.4, 0.65 * height + 0.4);
  return segments;
}

// Distance along the ray from 'origin' in 'direction' (unit) to the nearest
// segment, or infinity.
inline double RayCast(const std::vector<Segment>& segments,
                      const Eigen::Vector2d& origin,
                      const Eigen::Vector2d& direction) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& segment : segments) {
    const Eigen::Vector2d e = segment.b - segment.a;
    const double denominator = direction.x() * e.y() - direction.y() * e.x();
    if (std::abs(denominator) < 1e-12) continue;
    const Eigen::Vector2d w = segment.a - origin;
    const double t = (w.x() * e.y() - w.y() * e.x()) / denominator;
    const double u =
        (w.x() * direction.y() - w.y() * direction.x()) / denominator;
    if (t > 0. && u >= 0. && u <= 1. && t < best) best = t;
  }
  return best;
}

// A scan of 'num_beams' beams over 360 degrees from 'pose' (the laser frame in
// the world), as points in the laser frame; beams beyond 'max_range' give no
// point.
inline sensor::PointCloud ScanFrom(const std::vector<Segment>& segments,
                                   const common::Rigid2d& pose,
                                   const int num_beams = 360,
                                   const double max_range = 30.) {
  sensor::PointCloud points;
  for (int i = 0; i < num_beams; ++i) {
    const double angle = -common::kPi + 2. * common::kPi * i / num_beams;
    const Eigen::Vector2d local_direction(std::cos(angle), std::sin(angle));
    const Eigen::Vector2d world_direction = pose.rotation() * local_direction;
    const double range = RayCast(segments, pose.translation(), world_direction);
    if (range > max_range) continue;
    const Eigen::Vector2d point = range * local_direction;
    points.emplace_back(static_cast<float>(point.x()),
                        static_cast<float>(point.y()), 0.f);
  }
  return points;
}

// The scan from 'pose' as range data in the world frame.
inline sensor::RangeData RangeDataFrom(const std::vector<Segment>& segments,
                                       const common::Rigid2d& pose,
                                       const int num_beams = 360) {
  sensor::RangeData range_data;
  range_data.origin =
      Eigen::Vector3f(static_cast<float>(pose.translation().x()),
                      static_cast<float>(pose.translation().y()), 0.f);
  const common::Rigid3f pose3 = common::Rigid3d::FromRigid2(pose).cast<float>();
  for (const Eigen::Vector3f& point : ScanFrom(segments, pose, num_beams)) {
    range_data.returns.push_back(pose3 * point);
  }
  return range_data;
}

inline proto::RangeDataInserterOptions2D DefaultInserterOptions() {
  proto::RangeDataInserterOptions2D options;
  options.set_hit_probability(0.55);
  options.set_miss_probability(0.49);
  options.set_insert_free_space(true);
  return options;
}

// A grid of the room built from scans at 'poses', each inserted
// 'repetitions' times (as a submap gets many scans). The room's walls (on
// multiples of 5 cm) run through cell centres for resolutions 0.05 / n, so
// the grid has no half-cell bias.
inline std::unique_ptr<ProbabilityGrid> MakeRoomGrid(
    const std::vector<Segment>& segments,
    const std::vector<common::Rigid2d>& poses, const double resolution,
    const int repetitions = 10) {
  auto grid = std::make_unique<ProbabilityGrid>(
      MapLimits(resolution,
                Eigen::Vector2d(2.5 + 0.5 * resolution, 2.5 + 0.5 * resolution),
                CellLimits{100, 100}));
  const ProbabilityGridRangeDataInserter2D inserter(DefaultInserterOptions());
  for (int r = 0; r < repetitions; ++r) {
    for (const common::Rigid2d& pose : poses) {
      inserter.Insert(RangeDataFrom(segments, pose), grid.get());
    }
  }
  return grid;
}

inline std::vector<common::Rigid2d> DefaultScanPoses() {
  return {common::Rigid2d({2., 2.}, 0.1), common::Rigid2d({4., 5.}, -0.5),
          common::Rigid2d({8., 1.2}, 1.), common::Rigid2d({8.5, 5.5}, 2.5),
          common::Rigid2d({3., 4.5}, -2.)};
}

}  // namespace testing
}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_TESTING_SYNTHETIC_ROOM_H_
