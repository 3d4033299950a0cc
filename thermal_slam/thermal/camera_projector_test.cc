#include "thermal_slam/thermal/camera_projector.h"

#include <random>

#include "gtest/gtest.h"
#include "sensor/camera_model.h"

namespace thermal_slam {
namespace thermal {
namespace {

sensor::CameraCalibration Pinhole() {
  sensor::CameraCalibration calibration;
  calibration.width = 160;
  calibration.height = 120;
  calibration.K << 100., 0., 80., 0., 100., 60., 0., 0., 1.;
  return calibration;
}

TEST(CameraProjectorTest, HandComputedPixel) {
  const auto projector = CameraProjector::Create(Pinhole());
  ASSERT_TRUE(projector.ok()) << projector.status();
  // u = fx * x / z + cx = 100 * 0.5 / 2 + 80, v = 100 * -0.25 / 2 + 60.
  const auto pixel = projector->Project(Eigen::Vector3d(0.5, -0.25, 2.), 0.);
  ASSERT_TRUE(pixel.has_value());
  EXPECT_NEAR(pixel->x(), 105., 1e-12);
  EXPECT_NEAR(pixel->y(), 47.5, 1e-12);
}

TEST(CameraProjectorTest, RefusesBehindOutsideAndBorder) {
  const auto projector = CameraProjector::Create(Pinhole());
  ASSERT_TRUE(projector.ok());
  EXPECT_FALSE(projector->Project(Eigen::Vector3d(0., 0., -1.), 0.));
  EXPECT_FALSE(projector->Project(Eigen::Vector3d(0., 0., 0.), 0.));
  // u = 100 * 0.8 + 80 = 160: just outside [-0.5, 159.5).
  EXPECT_FALSE(projector->Project(Eigen::Vector3d(0.8, 0., 1.), 0.));
  // u = 158.5 is inside, but not 2 pixels inside the border.
  EXPECT_TRUE(projector->Project(Eigen::Vector3d(0.785, 0., 1.), 0.));
  EXPECT_FALSE(projector->Project(Eigen::Vector3d(0.785, 0., 1.), 2.));
}

TEST(CameraProjectorTest, MatchesCameraModelWithPlumbBobDistortion) {
  sensor::CameraCalibration calibration = Pinhole();
  calibration.distortion_model = sensor::DistortionModel::kPlumbBob;
  calibration.distortion_coefficients = {-0.08, 0.012, 0.0005, -0.0003, 0.};
  const auto projector = CameraProjector::Create(calibration);
  const auto model = sensor::CameraModel::Create(calibration);
  ASSERT_TRUE(projector.ok() && model.ok());
  std::mt19937 random(7);
  std::uniform_real_distribution<double> lateral(-1.2, 1.2);
  int num_inside = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p(lateral(random), lateral(random), 1.);
    const auto ours = projector->Project(p, 0.);
    const auto theirs = model->Project(p);
    ASSERT_EQ(ours.has_value(), theirs.has_value()) << p.transpose();
    if (!ours.has_value()) continue;
    ++num_inside;
    EXPECT_NEAR(ours->x(), theirs->x(), 1e-6);
    EXPECT_NEAR(ours->y(), theirs->y(), 1e-6);
  }
  EXPECT_GT(num_inside, 200);
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
