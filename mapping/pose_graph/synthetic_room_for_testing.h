#ifndef THERMAL_SLAM_MAPPING_POSE_GRAPH_SYNTHETIC_ROOM_FOR_TESTING_H_
#define THERMAL_SLAM_MAPPING_POSE_GRAPH_SYNTHETIC_ROOM_FOR_TESTING_H_

// Test helpers (header only): a 12 m x 8 m room with a few asymmetric
// obstacles, a 2D laser ray-cast in it, and a loop drive through it.

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "Eigen/Core"
#include "common/math.h"
#include "common/rigid_transform.h"
#include "sensor/range_data.h"

namespace thermal_slam {
namespace mapping {
namespace testing {

struct Segment {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
};

// Wall coordinates are offset from round numbers so that walls do not lie on
// grid cell boundaries (which would bias every hit to one side).
inline std::vector<Segment> SyntheticRoom() {
  const Eigen::Vector2d offset(0.0137, -0.0071);
  const auto box = [](double x0, double y0, double x1, double y1,
                      std::vector<Segment>* walls) {
    walls->push_back({{x0, y0}, {x1, y0}});
    walls->push_back({{x1, y0}, {x1, y1}});
    walls->push_back({{x1, y1}, {x0, y1}});
    walls->push_back({{x0, y1}, {x0, y0}});
  };
  std::vector<Segment> walls;
  box(-6., -4., 6., 4., &walls);               // outer walls
  box(1.5, 0.5, 2.5, 1.5, &walls);             // a crate
  box(-3., -1., -2.6, -0.6, &walls);           // a pillar
  walls.push_back({{-1., 4.}, {-1., 2.8}});    // a wall stub
  walls.push_back({{6., -1.}, {5., -1.}});     // another
  walls.push_back({{-4., 2.}, {-3., 3.}});     // a slanted panel
  walls.push_back({{0.5, -4.}, {0.5, -3.6}});  // a low cabinet
  box(-5.6, 3.2, -4.8, 3.6, &walls);           // a bench in one corner
  walls.push_back({{3.4, 4.}, {4.4, 3.3}});    // a slanted corner panel
  box(5.5, -3.8, 5.8, -3.2, &walls);           // a column
  for (Segment& wall : walls) {
    wall.a += offset;
    wall.b += offset;
  }
  return walls;
}

// The first intersection of the ray from 'origin' along 'direction' with a
// wall; infinity if none.
inline double CastRay(const std::vector<Segment>& walls,
                      const Eigen::Vector2d& origin,
                      const Eigen::Vector2d& direction) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& wall : walls) {
    const Eigen::Vector2d edge = wall.b - wall.a;
    const double denominator =
        direction.x() * edge.y() - direction.y() * edge.x();
    if (std::abs(denominator) < 1e-12) continue;
    const Eigen::Vector2d to_a = wall.a - origin;
    const double t = (to_a.x() * edge.y() - to_a.y() * edge.x()) / denominator;
    const double s =
        (to_a.x() * direction.y() - to_a.y() * direction.x()) / denominator;
    if (t > 0. && s >= 0. && s <= 1.) best = std::min(best, t);
  }
  return best;
}

// A 360 degree scan with 'num_beams' beams from 'pose', in the laser frame,
// with Gaussian range noise of 'range_sigma' metres (seeded by 'seed').
inline sensor::PointCloud SimulateScan(const std::vector<Segment>& walls,
                                       const common::Rigid2d& pose,
                                       unsigned seed = 0,
                                       double range_sigma = 0.01,
                                       int num_beams = 360,
                                       double max_range = 15.) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> range_noise(0., range_sigma);
  sensor::PointCloud points;
  for (int i = 0; i < num_beams; ++i) {
    const double angle = 2. * common::kPi * i / num_beams;
    const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
    const double range =
        CastRay(walls, pose.translation(), pose.rotation() * direction) +
        (range_sigma > 0. ? range_noise(rng) : 0.);
    if (range > max_range) continue;
    const Eigen::Vector2d point = range * direction;
    points.emplace_back(static_cast<float>(point.x()),
                        static_cast<float>(point.y()), 0.f);
  }
  return points;
}

// Range data in the local frame for a scan taken at 'local_pose'.
inline sensor::RangeData ToRangeData(const sensor::PointCloud& scan,
                                     const common::Rigid2d& local_pose) {
  sensor::RangeData range_data;
  const common::Rigid3f transform =
      common::Rigid3d::FromRigid2(local_pose).cast<float>();
  range_data.origin = transform.translation();
  range_data.returns = sensor::TransformPointCloud(scan, transform);
  return range_data;
}

// Poses every 'step' metres along a loop around the room's middle (corners
// (-4.5, -2.8), (4.5, -2.8), (4.5, 2.2), (-4.5, 2.2)), heading along the path,
// for 'laps' laps (fractions allowed).
inline std::vector<common::Rigid2d> LoopDrive(double step, double laps) {
  const std::vector<Eigen::Vector2d> corners = {
      {-4.5, -2.8}, {4.5, -2.8}, {4.5, 2.2}, {-4.5, 2.2}};
  double perimeter = 0.;
  for (size_t i = 0; i < corners.size(); ++i) {
    perimeter += (corners[(i + 1) % corners.size()] - corners[i]).norm();
  }
  std::vector<common::Rigid2d> poses;
  for (double s = 0.; s <= laps * perimeter; s += step) {
    double along = std::fmod(s, perimeter);
    for (size_t i = 0; i < corners.size(); ++i) {
      const Eigen::Vector2d edge =
          corners[(i + 1) % corners.size()] - corners[i];
      if (along <= edge.norm()) {
        poses.emplace_back(corners[i] + along * edge.normalized(),
                           std::atan2(edge.y(), edge.x()));
        break;
      }
      along -= edge.norm();
    }
  }
  return poses;
}

}  // namespace testing
}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_POSE_GRAPH_SYNTHETIC_ROOM_FOR_TESTING_H_
