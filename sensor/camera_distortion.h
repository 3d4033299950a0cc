#ifndef THERMAL_SLAM_SENSOR_CAMERA_DISTORTION_H_
#define THERMAL_SLAM_SENSOR_CAMERA_DISTORTION_H_

#include <cmath>
#include <cstddef>
#include <vector>

#include "Eigen/Core"
#include "sensor/camera_calibration.h"

namespace thermal_slam {
namespace sensor {

// Lens distortion applied to normalized image coordinates n = (x/z, y/z):
// OpenCV's plumb_bob (cv::projectPoints: k1 k2 p1 p2 [k3]) and equidistant
// (cv::fisheye: k1 k2 k3 k4) models, coefficients past the given ones 0.
// Written out rather than called through OpenCV so that T may be a
// ceres::Jet (the thermal residuals differentiate the projection) and so that
// projecting 10^4 points is not 10^4 library calls. CameraModel, which also
// undistorts, keeps OpenCV; camera_distortion_test checks that both agree.
template <typename T>
Eigen::Matrix<T, 2, 1> DistortNormalized(
    const DistortionModel model, const std::vector<double>& coefficients,
    const Eigen::Matrix<T, 2, 1>& n) {
  using std::atan;
  const auto coefficient = [&coefficients](const size_t i) {
    return i < coefficients.size() ? coefficients[i] : 0.;
  };
  switch (model) {
    case DistortionModel::kNone:
      return n;
    case DistortionModel::kPlumbBob: {
      const double k1 = coefficient(0), k2 = coefficient(1);
      const double p1 = coefficient(2), p2 = coefficient(3);
      const double k3 = coefficient(4);
      const T x = n.x(), y = n.y();
      const T r2 = x * x + y * y;
      const T radial = 1. + r2 * (k1 + r2 * (k2 + r2 * k3));
      return Eigen::Matrix<T, 2, 1>(
          x * radial + 2. * p1 * x * y + p2 * (r2 + 2. * x * x),
          y * radial + p1 * (r2 + 2. * y * y) + 2. * p2 * x * y);
    }
    case DistortionModel::kEquidistant: {
      const T r = n.norm();
      if (r < 1e-12) return n;
      const T theta = atan(r);
      const T t2 = theta * theta;
      const T theta_d =
          theta *
          (1. + t2 * (coefficient(0) +
                      t2 * (coefficient(1) +
                            t2 * (coefficient(2) + t2 * coefficient(3)))));
      return n * (theta_d / r);
    }
  }
  return n;
}

}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_CAMERA_DISTORTION_H_
