#include "sensor/simulation/thermal_camera_model.h"

#include <algorithm>
#include <cmath>

#include "common/math.h"
#include "common/transform_proto.h"
#include "sensor/camera_distortion.h"
#include "sensor/simulation/parallel_for.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {
namespace {

// Fixed-point iterations of the plumb_bob inverse; converges to below 1e-12
// for the mild distortion of small thermal lenses.
constexpr int kUndistortIterations = 100;
constexpr double kUndistortTolerance = 1e-13;
// Rays that meet nothing within this distance see the sky.
constexpr double kCameraMaxDistance = 1000.;

// The undistorted normalized coordinates of 'distorted' under OpenCV's
// plumb_bob model with 'coefficients'.
Eigen::Vector2d UndistortPlumbBob(const Eigen::Vector2d& distorted,
                                  const std::vector<double>& coefficients) {
  Eigen::Vector2d p = distorted;
  for (int i = 0; i < kUndistortIterations; ++i) {
    // p <- p - (distort(p) - distorted): converges since distort is close to
    // the identity.
    const Eigen::Vector2d error =
        DistortNormalized(DistortionModel::kPlumbBob, coefficients, p) -
        distorted;
    p -= error;
    if (error.squaredNorm() < kUndistortTolerance * kUndistortTolerance) break;
  }
  return p;
}

}  // namespace

double ApparentTemperature(const double surface_celsius,
                           const double emissivity,
                           const double reflected_celsius) {
  const double surface = surface_celsius + kZeroCelsiusInKelvin;
  const double reflected = reflected_celsius + kZeroCelsiusInKelvin;
  const double radiance = emissivity * std::pow(surface, 4.) +
                          (1. - emissivity) * std::pow(reflected, 4.);
  return std::pow(radiance, 0.25) - kZeroCelsiusInKelvin;
}

common::Rigid3d TrueLaserFromCamera(
    const common::Rigid3d& stated,
    const proto::SimCameraRealismOptions& realism) {
  const proto::Vector3d& degrees = realism.mounting_error_degrees();
  const common::Rigid3d error = common::Rigid3d::FromRollPitchYaw(
      Eigen::Vector3d::Zero(), common::DegToRad(degrees.x()),
      common::DegToRad(degrees.y()), common::DegToRad(degrees.z()));
  const proto::Vector3d& t = realism.mounting_error_translation();
  return common::Rigid3d(
      stated.translation() + Eigen::Vector3d(t.x(), t.y(), t.z()),
      (error.rotation() * stated.rotation()).normalized());
}

uint16_t CelsiusToCentikelvin(double celsius) {
  const double centikelvin =
      std::round((celsius + kZeroCelsiusInKelvin) * 100.);
  return static_cast<uint16_t>(common::Clamp(centikelvin, 0., 65535.));
}

ThermalCameraModel::ThermalCameraModel(
    const proto::SimThermalCameraOptions& options, const Scene* scene,
    const TemperatureField* field, const Trajectory* trajectory)
    : options_(options),
      scene_(scene),
      field_(field),
      trajectory_(trajectory),
      laser_from_camera_(
          options.has_realism()
              ? TrueLaserFromCamera(
                    common::ToRigid3(options.laser_from_camera()),
                    options.realism())
              : common::ToRigid3(options.laser_from_camera())),
      distortion_(options.distortion_coefficients().begin(),
                  options.distortion_coefficients().end()) {
  const double f =
      0.5 * options.width() /
      std::tan(0.5 * common::DegToRad(options.horizontal_fov_degrees()));
  // Pixel centres at integer coordinates (ROS/OpenCV): the optical axis meets
  // the image centre ((width - 1) / 2, (height - 1) / 2).
  K_ << f, 0., 0.5 * (options.width() - 1), 0., f, 0.5 * (options.height() - 1),
      0., 0., 1.;
  rays_.resize(static_cast<size_t>(options.width()) * options.height());
  for (int v = 0; v < options.height(); ++v) {
    for (int u = 0; u < options.width(); ++u) {
      const Eigen::Vector2d distorted((u - K_(0, 2)) / K_(0, 0),
                                      (v - K_(1, 2)) / K_(1, 1));
      const Eigen::Vector2d p = UndistortPlumbBob(distorted, distortion_);
      rays_[static_cast<size_t>(v) * options.width() + u] =
          Eigen::Vector3d(p.x(), p.y(), 1.).normalized();
    }
  }
}

CameraCalibration ThermalCameraModel::Calibration(common::Time time) const {
  CameraCalibration calibration;
  calibration.time = time;
  calibration.frame_id = options_.frame_id();
  calibration.width = options_.width();
  calibration.height = options_.height();
  calibration.K = K_;
  calibration.distortion_model = DistortionModel::kPlumbBob;
  calibration.distortion_coefficients = distortion_;
  return calibration;
}

double ThermalCameraModel::Emissivity(const Material material) const {
  const proto::SimEmissivityOptions& e = options_.realism().emissivity();
  switch (material) {
    case Material::kConcrete:
      return e.concrete();
    case Material::kGlass:
      return e.glass();
    case Material::kObstacle:
      return e.obstacle();
    case Material::kFloor:
      return e.floor();
    case Material::kCeiling:
      return e.ceiling();
  }
  return 1.;
}

void ThermalCameraModel::DrawFlatFieldSteps(const double duration_s,
                                            std::mt19937_64* random) {
  flat_field_offsets_.clear();
  if (!options_.has_realism()) return;
  const proto::SimCameraRealismOptions& realism = options_.realism();
  if (!(realism.flat_field_interval_s() > 0.)) return;
  std::uniform_real_distribution<double> step(
      -realism.flat_field_max_step_celsius(),
      realism.flat_field_max_step_celsius());
  const int segments = static_cast<int>(
      std::floor(duration_s / realism.flat_field_interval_s()));
  flat_field_offsets_.push_back(0.);
  for (int k = 1; k <= segments; ++k) {
    flat_field_offsets_.push_back(flat_field_offsets_.back() + step(*random));
  }
}

double ThermalCameraModel::FlatFieldOffset(const double exposure_s) const {
  if (flat_field_offsets_.empty() || !(exposure_s > 0.)) return 0.;
  const size_t segment = static_cast<size_t>(
      std::floor(exposure_s / options_.realism().flat_field_interval_s()));
  return flat_field_offsets_[std::min(segment, flat_field_offsets_.size() - 1)];
}

double ThermalCameraModel::Reading(const double apparent_celsius, const int u,
                                   const int v, const double exposure_s) const {
  if (!options_.has_realism()) return apparent_celsius;
  const proto::SimCameraRealismOptions& realism = options_.realism();
  const double du = u - K_(0, 2), dv = v - K_(1, 2);
  const double corner_squared =
      K_(0, 2) * K_(0, 2) + K_(1, 2) * K_(1, 2);  // centre to pixel (0, 0)
  return realism.gain() * apparent_celsius + realism.offset_celsius() +
         realism.drift_celsius_per_10_min() * exposure_s / 600. +
         FlatFieldOffset(exposure_s) +
         realism.vignetting_corner_celsius() * (du * du + dv * dv) /
             corner_squared;
}

ThermalImage ThermalCameraModel::Render(common::Time run_start, double elapsed,
                                        std::mt19937_64* random,
                                        std::vector<FaceId>* faces,
                                        common::ThreadPool* pool) const {
  ThermalImage image;
  image.time = run_start + common::FromSeconds(elapsed);
  image.frame_id = options_.frame_id();
  image.encoding = "16UC1";
  image.pixels = cv::Mat(options_.height(), options_.width(), CV_16UC1);
  const bool realism = options_.has_realism();
  const double exposure =
      realism ? elapsed - options_.realism().time_offset_s() : elapsed;
  const common::Rigid3d world_from_camera =
      trajectory_->WorldFromLaser(exposure) * laser_from_camera_;
  const Eigen::Matrix3d rotation =
      world_from_camera.rotation().toRotationMatrix();
  const Eigen::Vector3d origin = world_from_camera.translation();
  // The true temperature of every pixel (in parallel), then the noise in
  // pixel order from the one engine: the same image for any thread count.
  std::vector<double> temperatures(rays_.size());
  std::vector<FaceId> pixel_faces(rays_.size());
  ParallelFor(pool, options_.height(), [&](int row_begin, int row_end) {
    for (int v = row_begin; v < row_end; ++v) {
      for (int u = 0; u < options_.width(); ++u) {
        const size_t index = static_cast<size_t>(v) * options_.width() + u;
        const std::optional<RayHit> hit =
            scene_->CastRay(origin, rotation * rays_[index], kCameraMaxDistance,
                            /*through_glass=*/false);
        temperatures[index] = options_.sky_temperature();
        if (hit.has_value()) {
          temperatures[index] = field_->Temperature(*hit);
          pixel_faces[index] = hit->face;
          if (realism) {
            temperatures[index] = ApparentTemperature(
                temperatures[index], Emissivity(hit->material),
                options_.realism().reflected_temperature_celsius());
          }
        }
        if (realism) {
          temperatures[index] = Reading(temperatures[index], u, v, exposure);
        }
      }
    }
  });
  std::normal_distribution<double> noise(0., options_.netd_kelvin());
  for (int v = 0; v < options_.height(); ++v) {
    uint16_t* row = image.pixels.ptr<uint16_t>(v);
    for (int u = 0; u < options_.width(); ++u) {
      const size_t index = static_cast<size_t>(v) * options_.width() + u;
      row[u] = CelsiusToCentikelvin(temperatures[index] + noise(*random));
    }
  }
  if (faces != nullptr) *faces = std::move(pixel_faces);
  return image;
}

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam
