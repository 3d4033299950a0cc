#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_WALL_VISIBILITY_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_WALL_VISIBILITY_H_

#include <vector>

#include "Eigen/Core"
#include "common/rigid_transform.h"
#include "thermal_slam/calibration/calibration_data.h"
#include "thermal_slam/calibration/view_projection.h"

namespace thermal_slam {
namespace calibration {

// A wall point (a column of WallModel at one of its heights) and the views
// that see it.
struct WallPointViews {
  Eigen::Vector3d position;  // map frame
  int column = 0;
  int height = 0;          // index into WallModel::heights
  std::vector<int> views;  // indices into the views, ascending
};

// A view of the foot (or the head) of a wall column: there the laser's wall
// meets the floor (the ceiling), a line the thermal image shows as an edge.
struct EdgeView {
  int view = 0;
  int column = 0;
  bool ceiling = false;
};

// What the views see of the walls.
struct WallVisibility {
  std::vector<WallPointViews> points;  // seen by at least two views
  std::vector<EdgeView> edges;
  // Median distance from the camera of the points seen (m); 0 if none.
  double median_depth = 0.;
};

// The thermal plugin's visibility (thermal::ComputeThermalCloud with
// data.projection: field of view, range, incidence, occlusion, column
// continuity) of every wall point in every view, the camera placed with
// 'laser_from_camera' and the time offset stated + 'time_offset_change'.
// A point counts as seen by a view only inside the wall's image: where the
// wall grid continues, seen by the view, on all four sides as far as a
// sample of it reaches in the image (kInterpolationBorder plus one pixel,
// plus three blur sigmas of 'world_blur' metres at its depth), so that a
// sample never reads across a wall's end, an occlusion, the floor or the
// ceiling. A view sees a column's foot (head) when it sees the column down
// to (up to) 'edge_reach' metres from its lowest (highest) height. Runs on
// 'num_threads' threads.
struct VisibilityOptions {
  double edge_reach = 0.;
  double world_blur = 0.;
  int num_threads = 1;
};
WallVisibility ComputeWallVisibility(const CalibrationData& data,
                                     const std::vector<ViewPose>& views,
                                     const common::Rigid3d& laser_from_camera,
                                     double time_offset_change,
                                     const VisibilityOptions& options);

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_WALL_VISIBILITY_H_
