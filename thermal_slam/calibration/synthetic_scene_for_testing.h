#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_SYNTHETIC_SCENE_FOR_TESTING_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_SYNTHETIC_SCENE_FOR_TESTING_H_

// A synthetic room for the calibration's tests: four textured concrete walls,
// a floor and a ceiling, a robot driving an ellipse (or standing still) and a
// 160 x 120 camera whose true mounting and time offset differ from the
// stated ones by a known correction. Header-only, for tests.

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "common/math.h"
#include "common/rigid_transform.h"
#include "thermal_slam/calibration/calibration_data.h"
#include "thermal_slam/calibration/camera_correction.h"

namespace thermal_slam {
namespace calibration {
namespace testing {

struct SyntheticSceneOptions {
  double room_x = 10.;  // m: the room is [0, room_x] x [0, room_y]
  double room_y = 8.;
  double ceiling = 3.;
  double laser_height = 0.4;
  double duration_s = 24.;  // one lap of the ellipse
  double image_rate_hz = 8.7;
  double noise_celsius = 0.05;
  bool flat_temperature = false;  // every surface at one temperature
  bool standing_still = false;
  // The true mounting is the stated one corrected by this; the true
  // exposure of an image stamped t is t + true_correction.time_offset.
  CameraCorrection true_correction;
};

// The stated mounting: sim_robot.lua's forward-looking camera.
inline common::Rigid3d SyntheticStatedLaserFromCamera() {
  return common::Rigid3d(Eigen::Vector3d(0.05, 0., 0.10),
                         Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5));
}

inline sensor::CameraCalibration SyntheticCameraCalibration() {
  sensor::CameraCalibration calibration;
  calibration.width = 160;
  calibration.height = 120;
  calibration.K << 147., 0., 79.5, 0., 147., 59.5, 0., 0., 1.;
  return calibration;
}

// The surface temperature of wall 'face' at 's' m along it and height z.
inline double SyntheticWallTemperature(const int face, const double s,
                                       const double z) {
  const double pi = common::kPi;
  return 25. +
         1.2 * std::sin(2. * pi * s / 1.7 + face) *
             std::cos(2. * pi * z / 2.3) +
         0.8 * std::sin(2. * pi * (s / 0.9 + z / 1.3) + 2. * face) +
         0.5 * std::cos(2. * pi * s / 0.45 - 1.1 * z);
}

// The laser's pose (gravity-aligned = laser frame: a level floor) at 't' s.
inline common::Rigid3d SyntheticLaserPose(const SyntheticSceneOptions& o,
                                          const double t) {
  const double cx = 0.5 * o.room_x, cy = 0.5 * o.room_y;
  if (o.standing_still) {
    return common::Rigid3d(
        Eigen::Vector3d(cx, cy, o.laser_height),
        Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())));
  }
  // A lap with speed changes (so that a time offset differs from a shift).
  const double omega = 2. * common::kPi / o.duration_s;
  const double phase = omega * t + 0.25 * std::sin(0.7 * t);
  const double rate = omega + 0.25 * 0.7 * std::cos(0.7 * t);
  const double ax = 0.28 * o.room_x, ay = 0.25 * o.room_y;
  const Eigen::Vector2d velocity(-ax * std::sin(phase) * rate,
                                 ay * std::cos(phase) * rate);
  const double heading = std::atan2(velocity.y(), velocity.x());
  return common::Rigid3d(
      Eigen::Vector3d(cx + ax * std::cos(phase), cy + ay * std::sin(phase),
                      o.laser_height),
      Eigen::Quaterniond(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ())));
}

// The temperature the ray from 'origin' along 'direction' sees.
inline double SyntheticRay(const SyntheticSceneOptions& o,
                           const Eigen::Vector3d& origin,
                           const Eigen::Vector3d& direction) {
  double best = std::numeric_limits<double>::infinity();
  double temperature = 0.;
  const auto consider = [&](const double t, const double value) {
    if (t > 1e-6 && t < best) {
      best = t;
      temperature = value;
    }
  };
  // Walls: x = 0 (face 0), x = room_x (1), y = 0 (2), y = room_y (3).
  const double planes[4] = {0., o.room_x, 0., o.room_y};
  for (int face = 0; face < 4; ++face) {
    const int axis = face < 2 ? 0 : 1;
    if (std::abs(direction[axis]) < 1e-12) continue;
    const double t = (planes[face] - origin[axis]) / direction[axis];
    const Eigen::Vector3d hit = origin + t * direction;
    if (hit.z() < 0. || hit.z() > o.ceiling) continue;
    const double s = hit[1 - axis];
    consider(t, o.flat_temperature
                    ? 25.
                    : SyntheticWallTemperature(face, s, hit.z()));
  }
  if (std::abs(direction.z()) > 1e-12) {
    consider(-origin.z() / direction.z(), o.flat_temperature ? 25. : 17.);
    consider((o.ceiling - origin.z()) / direction.z(),
             o.flat_temperature ? 25. : 16.);
  }
  return temperature;
}

// The walls' columns every 0.1 m (normals inwards), heights every 0.1 m.
inline WallModel SyntheticWalls(const SyntheticSceneOptions& o) {
  WallModel walls;
  for (double x = 0.05; x < o.room_x; x += 0.1) {
    walls.columns.push_back({Eigen::Vector2f(x, 0.f), Eigen::Vector2f(0, 1)});
    walls.columns.push_back(
        {Eigen::Vector2f(x, o.room_y), Eigen::Vector2f(0, -1)});
  }
  for (double y = 0.05; y < o.room_y; y += 0.1) {
    walls.columns.push_back({Eigen::Vector2f(0.f, y), Eigen::Vector2f(1, 0)});
    walls.columns.push_back(
        {Eigen::Vector2f(o.room_x, y), Eigen::Vector2f(-1, 0)});
  }
  for (double z = 0.05; z < o.ceiling; z += 0.1) walls.heights.push_back(z);
  walls.ceiling_height = o.ceiling;
  LinkWallColumns(0.1, &walls);
  return walls;
}

// The thermal plugin's projection defaults (configuration_files/thermal.lua)
// without the column continuity test.
inline proto::ThermalProjectionOptions SyntheticProjectionOptions() {
  proto::ThermalProjectionOptions projection;
  projection.set_max_image_time_offset_s(0.1);
  projection.set_max_viewing_range(14.);
  projection.set_max_incidence_angle(common::DegToRad(75.));
  projection.set_border_pixels(1.);
  projection.set_occlusion_splat_size(0.08);
  projection.set_occlusion_depth_tolerance(0.15);
  projection.set_occlusion_relative_depth_tolerance(0.03);
  projection.set_normal_estimation_half_window(3);
  projection.set_normal_estimation_radius(0.15);
  return projection;
}

// The room, its trajectory (scans at 20 Hz from 0 to duration_s) and the
// images rendered with the true mounting at their true exposures.
inline CalibrationData MakeSyntheticData(const SyntheticSceneOptions& o) {
  CalibrationData data;
  const sensor::CameraCalibration calibration = SyntheticCameraCalibration();
  data.camera = *thermal::CameraProjector::Create(calibration);
  data.stated_laser_from_camera = SyntheticStatedLaserFromCamera();
  data.walls = SyntheticWalls(o);
  data.projection = SyntheticProjectionOptions();
  const common::Time start = common::TimeFromSeconds(1000.);
  std::vector<io::TimedPose> scans;
  for (double t = 0.; t <= o.duration_s + 1e-9; t += 0.05) {
    scans.push_back({start + common::FromSeconds(t), SyntheticLaserPose(o, t)});
  }
  data.trajectory = FixedTrajectory(scans, {});
  const common::Rigid3d true_mounting = CorrectedLaserFromCamera(
      data.stated_laser_from_camera, o.true_correction);
  std::mt19937 random(42);
  std::normal_distribution<double> noise(0., o.noise_celsius);
  for (double t = 0.4; t < o.duration_s - 0.4; t += 1. / o.image_rate_hz) {
    const common::Rigid3d map_from_camera =
        SyntheticLaserPose(o, t + o.true_correction.time_offset[0]) *
        true_mounting;
    CalibrationImage image;
    image.stamp = start + common::FromSeconds(t);
    image.celsius = cv::Mat(calibration.height, calibration.width, CV_32FC1);
    for (int v = 0; v < calibration.height; ++v) {
      for (int u = 0; u < calibration.width; ++u) {
        const Eigen::Vector3d ray((u - 79.5) / 147., (v - 59.5) / 147., 1.);
        const Eigen::Vector3d direction = map_from_camera.rotation() * ray;
        image.celsius.at<float>(v, u) = static_cast<float>(
            SyntheticRay(o, map_from_camera.translation(), direction) +
            noise(random));
      }
    }
    data.images.push_back(image);
  }
  return data;
}

}  // namespace testing
}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_SYNTHETIC_SCENE_FOR_TESTING_H_
