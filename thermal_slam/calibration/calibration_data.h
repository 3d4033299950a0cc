#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATION_DATA_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATION_DATA_H_

#include <array>
#include <optional>
#include <vector>

#include "common/rigid_transform.h"
#include "common/time.h"
#include "opencv2/core/mat.hpp"
#include "proto/thermal_options.pb.h"
#include "thermal_slam/calibration/fixed_trajectory.h"
#include "thermal_slam/thermal/camera_projector.h"
#include "thermal_slam/thermal/thermal_cloud.h"

namespace thermal_slam {
namespace calibration {

// One thermal image of the recording.
struct CalibrationImage {
  common::Time stamp;  // as recorded (before any time offset)
  cv::Mat celsius;     // CV_32FC1, degC
};

// The laser's walls that the calibration holds fixed: wall columns with
// their positions and normals in the map frame's x, y (thermal::WallColumn),
// each extruded at 'heights' (map z: the floor at 0); the ceiling at
// ceiling_height (0: unknown).
struct WallModel {
  std::vector<thermal::WallColumn> columns;
  std::vector<float> heights;
  double ceiling_height = 0.;
  // Per column, the next column along the wall on either side (the wall's
  // tangent turned from the normal by -90 and +90 degrees), -1 at a wall's
  // end (LinkWallColumns).
  std::vector<std::array<int, 2>> neighbours;
};

// Fills walls->neighbours: a column's neighbour on a side is the column
// nearest to 'spacing' metres along the wall that way, within half a
// spacing of it and facing the same way (normals within 45 degrees).
void LinkWallColumns(double spacing, WallModel* walls);

// Everything the calibration looks at, held fixed while the extrinsic and the
// time offset move.
struct CalibrationData {
  // The images' intrinsics.
  std::optional<thermal::CameraProjector> camera;
  // What the robot file states (sensors.thermal_camera.laser_from_camera and
  // time_offset): the calibration estimates corrections of these.
  common::Rigid3d stated_laser_from_camera;
  double stated_time_offset = 0.;
  FixedTrajectory trajectory;
  WallModel walls;
  std::vector<CalibrationImage> images;  // in stamp order
  // The thermal plugin's visibility tests (field of view, range, incidence,
  // occlusion, column continuity) decide which wall points an image sees.
  proto::ThermalProjectionOptions projection;
};

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATION_DATA_H_
