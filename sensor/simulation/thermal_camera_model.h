#ifndef THERMAL_SLAM_SENSOR_SIMULATION_THERMAL_CAMERA_MODEL_H_
#define THERMAL_SLAM_SENSOR_SIMULATION_THERMAL_CAMERA_MODEL_H_

#include <random>
#include <vector>

#include "Eigen/Core"
#include "common/rigid_transform.h"
#include "common/thread_pool.h"
#include "common/time.h"
#include "proto/simulation_options.pb.h"
#include "sensor/camera_calibration.h"
#include "sensor/simulation/scene.h"
#include "sensor/simulation/temperature_field.h"
#include "sensor/simulation/trajectory.h"
#include "sensor/thermal_image.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {

// Degrees Celsius <-> FLIR Lepton TLinear centikelvin.
constexpr double kZeroCelsiusInKelvin = 273.15;
uint16_t CelsiusToCentikelvin(double celsius);

// OpenCV's plumb_bob model: distorts normalized image coordinates (x/z, y/z)
// with k1 k2 p1 p2 k3, and inverts it by fixed-point iteration.
Eigen::Vector2d DistortPlumbBob(const Eigen::Vector2d& undistorted,
                                const std::vector<double>& coefficients);
Eigen::Vector2d UndistortPlumbBob(const Eigen::Vector2d& distorted,
                                  const std::vector<double>& coefficients);

// A radiometric thermal camera (FLIR Lepton 3.5 class): every pixel's ray is
// cast into the scene from the camera pose at the frame's stamp and reports
// the surface temperature it meets plus NETD noise, as 16UC1 centikelvin.
class ThermalCameraModel {
 public:
  ThermalCameraModel(const proto::SimThermalCameraOptions& options,
                     const Scene* scene, const TemperatureField* field,
                     const Trajectory* trajectory);

  // Intrinsics as published in CameraInfo (plumb_bob).
  CameraCalibration Calibration(common::Time time) const;
  const common::Rigid3d& laser_from_camera() const {
    return laser_from_camera_;
  }

  // The frame at 'run_start' + 'elapsed'. When 'faces' is not null, it gets
  // the face each pixel looked at (box -1 for floor, ceiling and sky). Rays
  // are cast on 'pool' (inline when null); the image does not depend on it.
  ThermalImage Render(common::Time run_start, double elapsed,
                      std::mt19937_64* random, std::vector<FaceId>* faces,
                      common::ThreadPool* pool = nullptr) const;

  // The unit ray of pixel (u, v) in the optical frame.
  const Eigen::Vector3d& PixelRay(int u, int v) const {
    return rays_[static_cast<size_t>(v) * options_.width() + u];
  }

 private:
  const proto::SimThermalCameraOptions& options_;
  const Scene* scene_;
  const TemperatureField* field_;
  const Trajectory* trajectory_;
  common::Rigid3d laser_from_camera_;
  Eigen::Matrix3d K_;
  std::vector<double> distortion_;
  std::vector<Eigen::Vector3d> rays_;
};

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_SIMULATION_THERMAL_CAMERA_MODEL_H_
