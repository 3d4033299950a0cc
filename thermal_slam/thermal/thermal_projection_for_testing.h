#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_PROJECTION_FOR_TESTING_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_PROJECTION_FOR_TESTING_H_

// Test helper (header only): projection and extrusion options and a small
// camera for the tests that colour wall points from a thermal frame.

#include <cmath>

#include "Eigen/Geometry"
#include "common/rigid_transform.h"
#include "proto/thermal_options.pb.h"
#include "sensor/camera_calibration.h"
#include "thermal_slam/thermal/camera_projector.h"

namespace thermal_slam {
namespace thermal {
namespace testing {

// Projection options as the shipped ones, with 'max_incidence_angle_deg'.
inline proto::ThermalProjectionOptions ProjectionOptions(
    double max_incidence_angle_deg = 75.) {
  proto::ThermalProjectionOptions options;
  options.set_max_image_time_offset_s(0.1);
  options.set_max_viewing_range(10.);
  options.set_max_incidence_angle(max_incidence_angle_deg * M_PI / 180.);
  options.set_border_pixels(1.);
  options.set_occlusion_splat_size(0.08);
  options.set_occlusion_depth_tolerance(0.15);
  options.set_occlusion_relative_depth_tolerance(0.03);
  options.set_normal_estimation_half_window(3);
  options.set_normal_estimation_radius(0.15);
  return options;
}

// Columns repeated every 5 cm, laser returns from 0.3 to 12 m.
inline proto::WallExtrusionOptions ExtrusionOptions() {
  proto::WallExtrusionOptions options;
  options.set_vertical_spacing(0.05);
  options.set_floor_ceiling_margin(0.05);
  options.set_min_range(0.3);
  options.set_max_range(12.);
  return options;
}

// 160 x 120, f = 100 px, principal point at the image centre, no distortion.
inline CameraProjector Camera() {
  sensor::CameraCalibration calibration;
  calibration.width = 160;
  calibration.height = 120;
  calibration.K << 100., 0., 80., 0., 100., 60., 0., 0., 1.;
  return *CameraProjector::Create(calibration);
}

// A camera at the laser looking along the laser's x axis (optical z = x,
// optical x = -y, optical y = -z).
inline common::Rigid3d CameraFromNode() {
  const common::Rigid3d laser_from_camera(
      Eigen::Vector3d::Zero(), Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5));
  return laser_from_camera.inverse();
}

}  // namespace testing
}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_PROJECTION_FOR_TESTING_H_
