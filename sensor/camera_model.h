#ifndef THERMAL_SLAM_SENSOR_CAMERA_MODEL_H_
#define THERMAL_SLAM_SENSOR_CAMERA_MODEL_H_

#include <optional>
#include <string>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "opencv2/core/mat.hpp"
#include "proto/sensor_options.pb.h"
#include "sensor/camera_calibration.h"

namespace thermal_slam {
namespace sensor {

// The calibration given in Lua (a camera without CameraInfo on its bag).
// Errors name the problem (non-positive focal length, wrong number of
// distortion coefficients, ...).
absl::StatusOr<CameraCalibration> CameraCalibrationFromOptions(
    const proto::CameraIntrinsicsOptions& options, const std::string& frame_id);

// Checks a calibration: positive size and focal lengths, finite values, and
// the number of coefficients of its model (plumb_bob 4 or 5,
// equidistant 4; none 0 or all zero).
absl::Status CheckCameraCalibration(const CameraCalibration& calibration);

// A pinhole camera with lens distortion, on OpenCV: plumb_bob through
// cv::projectPoints / cv::undistortPoints, equidistant through cv::fisheye.
// Points are in the camera's optical frame (z forward, x right, y down);
// pixel (0, 0) is the centre of the top-left pixel, so the image spans
// [-0.5, width - 0.5) x [-0.5, height - 0.5).
class CameraModel {
 public:
  static absl::StatusOr<CameraModel> Create(
      const CameraCalibration& calibration);

  // The pixel 'point' is seen at; nullopt when it is behind the camera
  // (z <= 0), outside the field of view the image covers, or projects outside
  // the image.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& point) const;

  // The unit ray (z > 0) through 'pixel', distortion removed.
  Eigen::Vector3d Unproject(const Eigen::Vector2d& pixel) const;

  bool InFieldOfView(const Eigen::Vector3d& point) const {
    return Project(point).has_value();
  }
  bool InImage(const Eigen::Vector2d& pixel) const;

  const CameraCalibration& calibration() const { return calibration_; }

 private:
  explicit CameraModel(const CameraCalibration& calibration);

  // Distortion applied to a normalized point (x/z, y/z), in pixels.
  Eigen::Vector2d Distort(const Eigen::Vector2d& normalized) const;
  Eigen::Vector2d Undistort(const Eigen::Vector2d& pixel) const;

  CameraCalibration calibration_;
  cv::Mat camera_matrix_;  // 3x3 CV_64F
  cv::Mat distortion_;     // 1xN CV_64F
  // The largest tangent of the angle off the optical axis of any pixel of the
  // image (from its border). Projecting points beyond it is refused: the
  // distortion polynomial folds back there and would put them in the image.
  double max_tan_angle_ = 0.;
};

}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_CAMERA_MODEL_H_
