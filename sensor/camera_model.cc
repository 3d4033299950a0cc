#include "sensor/camera_model.h"

#include <cmath>
#include <vector>

#include "absl/strings/str_cat.h"
#include "opencv2/calib3d.hpp"

namespace thermal_slam {
namespace sensor {
namespace {

// Iterations and tolerance of OpenCV's iterative undistortion: enough to
// invert the distortion to well below a thousandth of a pixel.
constexpr int kUndistortIterations = 100;
constexpr double kUndistortEpsilon = 1e-12;

cv::TermCriteria UndistortCriteria() {
  return cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS,
                          kUndistortIterations, kUndistortEpsilon);
}

}  // namespace

absl::Status CheckCameraCalibration(const CameraCalibration& calibration) {
  const auto error = [&](const std::string& what) {
    return absl::InvalidArgumentError(absl::StrCat(
        "camera calibration of frame '", calibration.frame_id, "': ", what));
  };
  if (calibration.width <= 0 || calibration.height <= 0) {
    return error(absl::StrCat("image size ", calibration.width, "x",
                              calibration.height, " is not positive"));
  }
  if (!calibration.K.allFinite()) return error("K is not finite");
  const Eigen::Matrix3d& K = calibration.K;
  if (!(K(0, 0) > 0.) || !(K(1, 1) > 0.)) {
    return error(absl::StrCat("focal lengths fx=", K(0, 0), " fy=", K(1, 1),
                              " must be positive"));
  }
  if (K(1, 0) != 0. || K(2, 0) != 0. || K(2, 1) != 0. || K(2, 2) != 1.) {
    return error("K must be [fx s cx; 0 fy cy; 0 0 1]");
  }
  const std::vector<double>& d = calibration.distortion_coefficients;
  for (double value : d) {
    if (!std::isfinite(value)) return error("a distortion coefficient is NaN");
  }
  const size_t n = d.size();
  switch (calibration.distortion_model) {
    case DistortionModel::kNone:
      for (double value : d) {
        if (value != 0.) {
          return error(
              "distortion coefficients given without a distortion model");
        }
      }
      return absl::OkStatus();
    case DistortionModel::kPlumbBob:
      // k1 k2 p1 p2 [k3]; OpenCV also takes 8 (rational) but ROS calls that
      // a different model.
      if (n != 4 && n != 5) {
        return error(absl::StrCat(
            "plumb_bob takes 4 or 5 coefficients (k1 k2 p1 p2 [k3]), got ", n));
      }
      return absl::OkStatus();
    case DistortionModel::kEquidistant:
      if (n != 4) {
        return error(absl::StrCat(
            "equidistant takes 4 coefficients (k1 k2 k3 k4), got ", n));
      }
      return absl::OkStatus();
  }
  return error("unknown distortion model");
}

absl::StatusOr<CameraCalibration> CameraCalibrationFromOptions(
    const proto::CameraIntrinsicsOptions& options,
    const std::string& frame_id) {
  CameraCalibration calibration;
  calibration.frame_id = frame_id;
  calibration.width = options.width();
  calibration.height = options.height();
  calibration.K << options.fx(), 0., options.cx(), 0., options.fy(),
      options.cy(), 0., 0., 1.;
  switch (options.distortion_model()) {
    case proto::CameraIntrinsicsOptions::NONE:
      calibration.distortion_model = DistortionModel::kNone;
      break;
    case proto::CameraIntrinsicsOptions::PLUMB_BOB:
      calibration.distortion_model = DistortionModel::kPlumbBob;
      break;
    case proto::CameraIntrinsicsOptions::EQUIDISTANT:
      calibration.distortion_model = DistortionModel::kEquidistant;
      break;
    default:
      return absl::InvalidArgumentError(
          absl::StrCat("intrinsics.distortion_model: unknown value ",
                       options.distortion_model()));
  }
  calibration.distortion_coefficients.assign(
      options.distortion_coefficients().begin(),
      options.distortion_coefficients().end());
  if (absl::Status status = CheckCameraCalibration(calibration); !status.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("intrinsics: ", status.message()));
  }
  return calibration;
}

absl::StatusOr<CameraModel> CameraModel::Create(
    const CameraCalibration& calibration) {
  if (absl::Status status = CheckCameraCalibration(calibration); !status.ok()) {
    return status;
  }
  return CameraModel(calibration);
}

CameraModel::CameraModel(const CameraCalibration& calibration)
    : calibration_(calibration) {
  camera_matrix_ = cv::Mat(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      camera_matrix_.at<double>(r, c) = calibration.K(r, c);
    }
  }
  if (calibration.distortion_model == DistortionModel::kNone) {
    distortion_ = cv::Mat::zeros(1, 4, CV_64F);
  } else {
    distortion_ = cv::Mat(calibration.distortion_coefficients, true)
                      .reshape(1, 1)
                      .clone();
  }
  // Every pixel's ray lies inside the cone through the border pixels (for a
  // distortion that is monotonic over the image, as a calibration's is).
  const double w = calibration.width - 0.5;
  const double h = calibration.height - 0.5;
  std::vector<Eigen::Vector2d> border;
  for (int u = 0; u <= calibration.width; ++u) {
    border.emplace_back(u - 0.5, -0.5);
    border.emplace_back(u - 0.5, h);
  }
  for (int v = 0; v <= calibration.height; ++v) {
    border.emplace_back(-0.5, v - 0.5);
    border.emplace_back(w, v - 0.5);
  }
  for (const Eigen::Vector2d& pixel : border) {
    const Eigen::Vector2d normalized = Undistort(pixel);
    max_tan_angle_ = std::max(max_tan_angle_, normalized.norm());
  }
}

Eigen::Vector2d CameraModel::Distort(const Eigen::Vector2d& normalized) const {
  std::vector<cv::Point3d> points{
      cv::Point3d(normalized.x(), normalized.y(), 1.)};
  std::vector<cv::Point2d> pixels;
  const cv::Mat zero = cv::Mat::zeros(3, 1, CV_64F);
  if (calibration_.distortion_model == DistortionModel::kEquidistant) {
    cv::fisheye::projectPoints(points, pixels, zero, zero, camera_matrix_,
                               distortion_);
  } else {
    cv::projectPoints(points, zero, zero, camera_matrix_, distortion_, pixels);
  }
  return Eigen::Vector2d(pixels[0].x, pixels[0].y);
}

Eigen::Vector2d CameraModel::Undistort(const Eigen::Vector2d& pixel) const {
  std::vector<cv::Point2d> in{cv::Point2d(pixel.x(), pixel.y())};
  std::vector<cv::Point2d> out;
  if (calibration_.distortion_model == DistortionModel::kEquidistant) {
    cv::fisheye::undistortPoints(in, out, camera_matrix_, distortion_,
                                 cv::noArray(), cv::noArray(),
                                 UndistortCriteria());
  } else {
    cv::undistortPoints(in, out, camera_matrix_, distortion_, cv::noArray(),
                        cv::noArray(), UndistortCriteria());
  }
  return Eigen::Vector2d(out[0].x, out[0].y);
}

bool CameraModel::InImage(const Eigen::Vector2d& pixel) const {
  return pixel.x() >= -0.5 && pixel.x() < calibration_.width - 0.5 &&
         pixel.y() >= -0.5 && pixel.y() < calibration_.height - 0.5;
}

std::optional<Eigen::Vector2d> CameraModel::Project(
    const Eigen::Vector3d& point) const {
  if (!point.allFinite() || !(point.z() > 0.)) return std::nullopt;
  const Eigen::Vector2d normalized = point.head<2>() / point.z();
  if (normalized.norm() > max_tan_angle_) return std::nullopt;
  const Eigen::Vector2d pixel = Distort(normalized);
  if (!InImage(pixel)) return std::nullopt;
  return pixel;
}

Eigen::Vector3d CameraModel::Unproject(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d normalized = Undistort(pixel);
  return Eigen::Vector3d(normalized.x(), normalized.y(), 1.).normalized();
}

}  // namespace sensor
}  // namespace thermal_slam
