#include "thermal_slam/thermal/camera_projector.h"

#include <algorithm>
#include <cmath>

#include "sensor/camera_model.h"

namespace thermal_slam {
namespace thermal {

absl::StatusOr<CameraProjector> CameraProjector::Create(
    const sensor::CameraCalibration& calibration) {
  absl::StatusOr<sensor::CameraModel> model =
      sensor::CameraModel::Create(calibration);
  if (!model.ok()) return model.status();
  // The widest ray of the image, from its border (the model's own undistortion
  // gives the rays).
  double max_tan = 0.;
  const int w = calibration.width;
  const int h = calibration.height;
  const auto consider = [&](double u, double v) {
    const Eigen::Vector3d ray = model->Unproject(Eigen::Vector2d(u, v));
    max_tan = std::max(max_tan, ray.head<2>().norm() / ray.z());
  };
  for (int u = 0; u <= w; ++u) {
    consider(u - 0.5, -0.5);
    consider(u - 0.5, h - 0.5);
  }
  for (int v = 0; v <= h; ++v) {
    consider(-0.5, v - 0.5);
    consider(w - 0.5, v - 0.5);
  }
  return CameraProjector(calibration, max_tan);
}

std::optional<Eigen::Vector2d> CameraProjector::Project(
    const Eigen::Vector3d& point, const double border) const {
  if (!(point.z() > 0.)) return std::nullopt;
  const Eigen::Vector2d normalized = point.head<2>() / point.z();
  if (normalized.norm() > max_tan_angle_) return std::nullopt;
  const Eigen::Vector2d d = Distort(normalized);
  const Eigen::Matrix3d& K = calibration_.K;
  const Eigen::Vector2d pixel(K(0, 0) * d.x() + K(0, 1) * d.y() + K(0, 2),
                              K(1, 1) * d.y() + K(1, 2));
  if (pixel.x() < border - 0.5 || pixel.x() >= width() - 0.5 - border ||
      pixel.y() < border - 0.5 || pixel.y() >= height() - 0.5 - border) {
    return std::nullopt;
  }
  return pixel;
}

}  // namespace thermal
}  // namespace thermal_slam
