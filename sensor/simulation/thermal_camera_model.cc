#include "sensor/simulation/thermal_camera_model.h"

#include <algorithm>
#include <cmath>

#include "common/math.h"
#include "common/transform_proto.h"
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

}  // namespace

uint16_t CelsiusToCentikelvin(double celsius) {
  const double centikelvin =
      std::round((celsius + kZeroCelsiusInKelvin) * 100.);
  return static_cast<uint16_t>(common::Clamp(centikelvin, 0., 65535.));
}

Eigen::Vector2d DistortPlumbBob(const Eigen::Vector2d& p,
                                const std::vector<double>& c) {
  const double k1 = c[0], k2 = c[1], p1 = c[2], p2 = c[3], k3 = c[4];
  const double x = p.x(), y = p.y();
  const double r2 = x * x + y * y;
  const double radial = 1. + r2 * (k1 + r2 * (k2 + r2 * k3));
  return Eigen::Vector2d(x * radial + 2. * p1 * x * y + p2 * (r2 + 2. * x * x),
                         y * radial + p1 * (r2 + 2. * y * y) + 2. * p2 * x * y);
}

Eigen::Vector2d UndistortPlumbBob(const Eigen::Vector2d& distorted,
                                  const std::vector<double>& c) {
  Eigen::Vector2d p = distorted;
  for (int i = 0; i < kUndistortIterations; ++i) {
    // p <- p - (distort(p) - distorted): converges since distort is close to
    // the identity.
    const Eigen::Vector2d error = DistortPlumbBob(p, c) - distorted;
    p -= error;
    if (error.squaredNorm() < kUndistortTolerance * kUndistortTolerance) break;
  }
  return p;
}

ThermalCameraModel::ThermalCameraModel(
    const proto::SimThermalCameraOptions& options, const Scene* scene,
    const TemperatureField* field, const Trajectory* trajectory)
    : options_(options),
      scene_(scene),
      field_(field),
      trajectory_(trajectory),
      laser_from_camera_(common::ToRigid3(options.laser_from_camera())),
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

ThermalImage ThermalCameraModel::Render(common::Time run_start, double elapsed,
                                        std::mt19937_64* random,
                                        std::vector<FaceId>* faces,
                                        common::ThreadPool* pool) const {
  ThermalImage image;
  image.time = run_start + common::FromSeconds(elapsed);
  image.frame_id = options_.frame_id();
  image.encoding = "16UC1";
  image.pixels = cv::Mat(options_.height(), options_.width(), CV_16UC1);
  const common::Rigid3d world_from_camera =
      trajectory_->WorldFromLaser(elapsed) * laser_from_camera_;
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
