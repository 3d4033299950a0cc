#include "sensor/camera_distortion.h"

#include <vector>

#include "Eigen/Core"
#include "gtest/gtest.h"
#include "opencv2/calib3d.hpp"

namespace thermal_slam {
namespace sensor {
namespace {

// Normalized coordinates over a 60 x 45 degree field of view.
std::vector<Eigen::Vector2d> Grid() {
  std::vector<Eigen::Vector2d> points;
  for (double x = -0.58; x <= 0.58; x += 0.058) {
    for (double y = -0.41; y <= 0.41; y += 0.041) points.emplace_back(x, y);
  }
  return points;
}

Eigen::Vector2d WithOpenCv(const DistortionModel model,
                           const std::vector<double>& coefficients,
                           const Eigen::Vector2d& n) {
  const std::vector<cv::Point3d> points{cv::Point3d(n.x(), n.y(), 1.)};
  std::vector<cv::Point2d> pixels;
  const cv::Mat zero = cv::Mat::zeros(3, 1, CV_64F);
  const cv::Mat identity = cv::Mat::eye(3, 3, CV_64F);
  if (model == DistortionModel::kEquidistant) {
    cv::fisheye::projectPoints(points, pixels, zero, zero, identity,
                               coefficients);
  } else {
    cv::projectPoints(points, zero, zero, identity, coefficients, pixels);
  }
  return Eigen::Vector2d(pixels[0].x, pixels[0].y);
}

// DistortNormalized agrees with OpenCV to 1e-12 over the grid.
void ExpectOpenCvsDistortion(const DistortionModel model,
                             const std::vector<double>& coefficients) {
  for (const Eigen::Vector2d& n : Grid()) {
    const Eigen::Vector2d expected = WithOpenCv(model, coefficients, n);
    const Eigen::Vector2d distorted = DistortNormalized(model, coefficients, n);
    EXPECT_NEAR(distorted.x(), expected.x(), 1e-12) << n.transpose();
    EXPECT_NEAR(distorted.y(), expected.y(), 1e-12) << n.transpose();
  }
}

TEST(CameraDistortionTest, PlumbBobIsOpenCvs) {
  ExpectOpenCvsDistortion(DistortionModel::kPlumbBob,
                          {-0.21, 0.08, 0.002, -0.001, -0.015});
}

TEST(CameraDistortionTest, EquidistantIsOpenCvsFisheye) {
  ExpectOpenCvsDistortion(DistortionModel::kEquidistant,
                          {0.05, -0.02, 0.004, -0.001});
}

TEST(CameraDistortionTest, MissingCoefficientsAreZero) {
  const Eigen::Vector2d n(0.3, -0.2);
  EXPECT_EQ(DistortNormalized(DistortionModel::kPlumbBob, {-0.2, 0.05}, n),
            DistortNormalized(DistortionModel::kPlumbBob,
                              {-0.2, 0.05, 0., 0., 0.}, n));
  EXPECT_EQ(DistortNormalized(DistortionModel::kNone, {-0.2, 0.05}, n), n);
  // The optical axis stays where it is.
  EXPECT_EQ(DistortNormalized(DistortionModel::kEquidistant, {0.05},
                              Eigen::Vector2d::Zero().eval()),
            Eigen::Vector2d::Zero());
}

}  // namespace
}  // namespace sensor
}  // namespace thermal_slam
