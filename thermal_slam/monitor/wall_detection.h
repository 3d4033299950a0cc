#ifndef THERMAL_SLAM_THERMAL_SLAM_MONITOR_WALL_DETECTION_H_
#define THERMAL_SLAM_THERMAL_SLAM_MONITOR_WALL_DETECTION_H_

#include <vector>

#include "Eigen/Core"
#include "absl/status/status.h"
#include "proto/monitor_options.pb.h"
#include "thermal_slam/monitor/surface_points.h"

namespace thermal_slam {
namespace monitor {

// A planar wall face: the segment start -> end in the floor plane (the normal
// is to its left, pointing to the side it was seen from), from floor_z up to
// floor_z + height.
struct WallFace {
  Eigen::Vector2d start;
  Eigen::Vector2d end;
  Eigen::Vector2d normal;
  double floor_z;
  double height;

  Eigen::Vector2d direction() const { return (end - start).normalized(); }
  double length() const { return (end - start).norm(); }
};

// One measurement point on a wall: u along it from its start, v above its
// bottom edge.
struct GridPoint {
  Eigen::Vector3d position;
  double u;
  double v;
};

absl::Status ValidateMeasurementGridOptions(
    const proto::MonitorMeasurementGridOptions& options);

// Finds the planar faces among the points (2D line segments of their x, y
// with consistent normals): the points are thinned in x, y; repeatedly the
// most populated (normal angle, offset) bin seeds a line, which is refitted
// to the compatible points near it (principal axis), split at gaps, and each
// piece long and dense enough becomes a wall; its height range is the 2nd to
// 98th percentile of the z of the original points on it; faces lower than
// min_wall_height are dropped. Largest walls first.
std::vector<WallFace> DetectWalls(
    const std::vector<SurfacePoint>& points,
    const proto::MonitorMeasurementGridOptions& options);

// The regular grid on a wall: (i + 1/2) spacing along it and up, on its plane.
std::vector<GridPoint> LayMeasurementGrid(const WallFace& wall, double spacing);

// True if the point lies on one of 'walls' (options.coverage_distance of its
// plane, within its extent plus coverage_margin, compatible normal).
bool IsCovered(const SurfacePoint& point, const std::vector<WallFace>& walls,
               const proto::MonitorMeasurementGridOptions& options);

}  // namespace monitor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_MONITOR_WALL_DETECTION_H_
