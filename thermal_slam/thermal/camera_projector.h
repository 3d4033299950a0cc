#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_CAMERA_PROJECTOR_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_CAMERA_PROJECTOR_H_

#include <optional>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "sensor/camera_calibration.h"
#include "sensor/camera_distortion.h"

namespace thermal_slam {
namespace thermal {

// Projection of many points into one thermal camera: the same model as
// sensor::CameraModel (pinhole, plumb_bob or equidistant distortion, pixel
// (0, 0) the centre of the top-left pixel), evaluated directly instead of one
// cv::projectPoints call per point (a wall view has ~10^4 points). Points
// farther off the optical axis than any pixel of the image looks are refused
// (the distortion polynomial folds back there), as CameraModel does.
class CameraProjector {
 public:
  // InvalidArgument if the calibration is unusable (see
  // sensor::CheckCameraCalibration).
  static absl::StatusOr<CameraProjector> Create(
      const sensor::CameraCalibration& calibration);

  // The pixel of 'point' (optical frame: z forward, x right, y down), or
  // nullopt if it is behind the camera, outside the field of view, or less
  // than 'border' pixels inside the image: u must lie in
  // [border - 0.5, width - 0.5 - border), likewise v.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& point,
                                         double border) const;

  // The pixel of 'point' (optical frame, in front of the camera) without the
  // field-of-view and border tests, with the arithmetic of Project; T is
  // double or a ceres::Jet (for automatic differentiation).
  template <typename T>
  Eigen::Matrix<T, 2, 1> ProjectUnchecked(
      const Eigen::Matrix<T, 3, 1>& point) const {
    const Eigen::Matrix<T, 2, 1> normalized =
        point.template head<2>() / point.z();
    const Eigen::Matrix<T, 2, 1> d = Distort(normalized);
    const Eigen::Matrix3d& K = calibration_.K;
    return Eigen::Matrix<T, 2, 1>(K(0, 0) * d.x() + K(0, 1) * d.y() + K(0, 2),
                                  K(1, 1) * d.y() + K(1, 2));
  }

  int width() const { return calibration_.width; }
  int height() const { return calibration_.height; }
  double fx() const { return calibration_.K(0, 0); }
  double fy() const { return calibration_.K(1, 1); }
  const sensor::CameraCalibration& calibration() const { return calibration_; }
  // tan of the largest angle off the optical axis that any pixel sees.
  double max_tan_angle() const { return max_tan_angle_; }

 private:
  CameraProjector(const sensor::CameraCalibration& calibration,
                  double max_tan_angle)
      : calibration_(calibration), max_tan_angle_(max_tan_angle) {}

  // Distorted normalized coordinates of the undistorted (x/z, y/z).
  template <typename T>
  Eigen::Matrix<T, 2, 1> Distort(const Eigen::Matrix<T, 2, 1>& n) const {
    return sensor::DistortNormalized(calibration_.distortion_model,
                                     calibration_.distortion_coefficients, n);
  }

  sensor::CameraCalibration calibration_;
  double max_tan_angle_ = 0.;
};

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_CAMERA_PROJECTOR_H_
