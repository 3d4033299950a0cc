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

// The temperature a camera sees on a surface of 'emissivity' at
// 'surface_celsius' that reflects surroundings at 'reflected_celsius': the
// Stefan-Boltzmann mix of SimCameraRealismOptions (radiance ~ T^4, kelvin).
double ApparentTemperature(double surface_celsius, double emissivity,
                           double reflected_celsius);

// The true mounting of a camera whose stated mounting is 'stated' and whose
// realism options give the mounting error (translation added in the laser
// frame, rotation Rz(yaw) Ry(pitch) Rx(roll) applied after the stated one).
common::Rigid3d TrueLaserFromCamera(
    const common::Rigid3d& stated,
    const proto::SimCameraRealismOptions& realism);

// A radiometric thermal camera (FLIR Lepton 3.5 class): every pixel's ray is
// cast into the scene from the camera pose at the frame's exposure and reports
// the surface temperature it meets plus NETD noise, as 16UC1 centikelvin.
// With options.realism, the errors of a real camera are added (see
// SimCameraRealismOptions); without, the camera is ideal.
class ThermalCameraModel {
 public:
  ThermalCameraModel(const proto::SimThermalCameraOptions& options,
                     const Scene* scene, const TemperatureField* field,
                     const Trajectory* trajectory);

  // Intrinsics as published in CameraInfo (plumb_bob).
  CameraCalibration Calibration(common::Time time) const;
  // The true mounting the images are rendered with (the stated one plus the
  // realism's mounting error).
  const common::Rigid3d& laser_from_camera() const {
    return laser_from_camera_;
  }

  // Draws the flat-field steps of a run of 'duration_s' (with realism and a
  // flat-field interval; otherwise nothing). Call once before Render.
  void DrawFlatFieldSteps(double duration_s, std::mt19937_64* random);
  // The sum of the flat-field steps up to 'exposure_s' since the run start.
  double FlatFieldOffset(double exposure_s) const;
  // What pixel (u, v) reads for an apparent temperature at 'exposure_s' since
  // the run start, before noise: the identity without realism.
  double Reading(double apparent_celsius, int u, int v,
                 double exposure_s) const;

  // The frame stamped 'run_start' + 'elapsed' (exposed time_offset_s
  // earlier with realism). When 'faces' is not null, it gets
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
  // The realism's emissivity of 'material'.
  double Emissivity(Material material) const;

  const proto::SimThermalCameraOptions& options_;
  const Scene* scene_;
  const TemperatureField* field_;
  const Trajectory* trajectory_;
  common::Rigid3d laser_from_camera_;
  Eigen::Matrix3d K_;
  std::vector<double> distortion_;
  std::vector<Eigen::Vector3d> rays_;
  // Sum of the flat-field steps before segment k (0 for the first).
  std::vector<double> flat_field_offsets_;
};

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_SIMULATION_THERMAL_CAMERA_MODEL_H_
