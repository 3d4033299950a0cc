#include "sensor/camera_model.h"

#include <cmath>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace sensor {
namespace {

// A FLIR Lepton 3.5 class camera: 160x120, 57 degrees horizontal field of
// view.
CameraCalibration Lepton(DistortionModel model, std::vector<double> d) {
  CameraCalibration calibration;
  calibration.frame_id = "thermal";
  calibration.width = 160;
  calibration.height = 120;
  calibration.K << 147., 0., 79.5, 0., 147., 59.5, 0., 0., 1.;
  calibration.distortion_model = model;
  calibration.distortion_coefficients = std::move(d);
  return calibration;
}

TEST(CameraModelTest, HandComputedPixelWithoutDistortion) {
  const auto model = CameraModel::Create(Lepton(DistortionModel::kNone, {}));
  ASSERT_TRUE(model.ok()) << model.status();
  // u = fx * x / z + cx = 147 * 0.5 / 2 + 79.5 = 116.25,
  // v = fy * y / z + cy = 147 * (-0.25) / 2 + 59.5 = 41.125.
  const auto pixel = model->Project(Eigen::Vector3d(0.5, -0.25, 2.));
  ASSERT_TRUE(pixel.has_value());
  EXPECT_NEAR(pixel->x(), 116.25, 1e-9);
  EXPECT_NEAR(pixel->y(), 41.125, 1e-9);
}

TEST(CameraModelTest, HandComputedPixelWithPlumbBob) {
  // k1 = 0.1, others 0: x' = x (1 + k1 r^2). Normalized (0.25, -0.125):
  // r^2 = 0.078125, factor 1.0078125; u = 147 * 0.251953125 + 79.5.
  const auto model = CameraModel::Create(
      Lepton(DistortionModel::kPlumbBob, {0.1, 0., 0., 0., 0.}));
  ASSERT_TRUE(model.ok()) << model.status();
  const auto pixel = model->Project(Eigen::Vector3d(0.5, -0.25, 2.));
  ASSERT_TRUE(pixel.has_value());
  EXPECT_NEAR(pixel->x(), 147. * 0.25 * 1.0078125 + 79.5, 1e-9);
  EXPECT_NEAR(pixel->y(), 147. * -0.125 * 1.0078125 + 59.5, 1e-9);
}

TEST(CameraModelTest, HandComputedPixelWithEquidistant) {
  // theta = atan(r); theta_d = theta (1 + k1 theta^2); x' = theta_d / r * x.
  const auto model = CameraModel::Create(
      Lepton(DistortionModel::kEquidistant, {0.05, 0., 0., 0.}));
  ASSERT_TRUE(model.ok()) << model.status();
  const Eigen::Vector3d point(0.5, -0.25, 2.);
  const double r = std::hypot(0.25, 0.125);
  const double theta = std::atan(r);
  const double scale = theta * (1. + 0.05 * theta * theta) / r;
  const auto pixel = model->Project(point);
  ASSERT_TRUE(pixel.has_value());
  EXPECT_NEAR(pixel->x(), 147. * 0.25 * scale + 79.5, 1e-9);
  EXPECT_NEAR(pixel->y(), 147. * -0.125 * scale + 59.5, 1e-9);
}

TEST(CameraModelTest, RoundTripsOverTheWholeImage) {
  const CameraCalibration calibrations[] = {
      Lepton(DistortionModel::kNone, {}),
      Lepton(DistortionModel::kPlumbBob, {-0.35, 0.12, 0.001, -0.002, -0.02}),
      Lepton(DistortionModel::kPlumbBob, {0.08, -0.03, 0., 0.}),
      Lepton(DistortionModel::kEquidistant, {-0.02, 0.01, -0.005, 0.001}),
  };
  for (const CameraCalibration& calibration : calibrations) {
    const auto model = CameraModel::Create(calibration);
    ASSERT_TRUE(model.ok()) << model.status();
    for (double u = 0.; u < 160.; u += 9.5) {
      for (double v = 0.; v < 120.; v += 7.5) {
        const Eigen::Vector2d pixel(u, v);
        const Eigen::Vector3d ray = model->Unproject(pixel);
        EXPECT_NEAR(ray.norm(), 1., 1e-12);
        EXPECT_GT(ray.z(), 0.);
        const auto back = model->Project(3.7 * ray);
        ASSERT_TRUE(back.has_value()) << u << " " << v;
        EXPECT_NEAR((*back - pixel).norm(), 0., 1e-6) << u << " " << v;
      }
    }
  }
}

TEST(CameraModelTest, DistortionMovesPixelsRadially) {
  const auto pinhole = CameraModel::Create(Lepton(DistortionModel::kNone, {}));
  const auto barrel = CameraModel::Create(
      Lepton(DistortionModel::kPlumbBob, {-0.3, 0., 0., 0., 0.}));
  ASSERT_TRUE(pinhole.ok() && barrel.ok());
  const Eigen::Vector3d point(0.4, 0.3, 1.);
  const Eigen::Vector2d center(79.5, 59.5);
  const Eigen::Vector2d p0 = *pinhole->Project(point);
  const Eigen::Vector2d p1 = *barrel->Project(point);
  // Barrel distortion pulls the point towards the centre along its radius.
  EXPECT_LT((p1 - center).norm(), (p0 - center).norm() - 5.);
  const Eigen::Vector2d d0 = (p0 - center).normalized();
  const Eigen::Vector2d d1 = (p1 - center).normalized();
  EXPECT_NEAR(d0.dot(d1), 1., 1e-9);
  // The optical axis is not moved.
  EXPECT_NEAR((*barrel->Project(Eigen::Vector3d(0., 0., 5.)) - center).norm(),
              0., 1e-9);
}

TEST(CameraModelTest, FieldOfView) {
  const auto model = CameraModel::Create(
      Lepton(DistortionModel::kPlumbBob, {-0.35, 0.12, 0., 0., 0.}));
  ASSERT_TRUE(model.ok());
  EXPECT_TRUE(model->InFieldOfView(Eigen::Vector3d(0., 0., 1.)));
  EXPECT_FALSE(model->InFieldOfView(Eigen::Vector3d(0., 0., -1.)));  // behind
  EXPECT_FALSE(model->InFieldOfView(Eigen::Vector3d(0., 0., 0.)));
  EXPECT_FALSE(model->Project(Eigen::Vector3d(0.1, 0.1, -2.)).has_value());
  // Half of 57 degrees is about 28.5: 25 degrees off-axis is in, 35 is not.
  const auto at = [](double degrees) {
    const double a = degrees * M_PI / 180.;
    return Eigen::Vector3d(std::sin(a), 0., std::cos(a));
  };
  EXPECT_TRUE(model->InFieldOfView(at(25.)));
  EXPECT_FALSE(model->InFieldOfView(at(35.)));
  // Far off axis the distortion polynomial folds back into the image; the
  // model must still say "not visible".
  EXPECT_FALSE(model->InFieldOfView(Eigen::Vector3d(10., 0., 1.)));
  EXPECT_FALSE(model->InFieldOfView(Eigen::Vector3d(100., 80., 1.)));
  EXPECT_FALSE(model->InFieldOfView(Eigen::Vector3d(std::nan(""), 0., 1.)));
}

TEST(CameraModelTest, PointsWhereTheDistortionFoldsBackAreNotVisible) {
  // With k1 = -0.35 alone, 1 + k1 r^2 is 0 at r = 1.69: OpenCV maps a point
  // 59 degrees off axis onto the image centre.
  const auto model = CameraModel::Create(
      Lepton(DistortionModel::kPlumbBob, {-0.35, 0., 0., 0., 0.}));
  ASSERT_TRUE(model.ok());
  const double r = std::sqrt(1. / 0.35);
  EXPECT_FALSE(model->Project(Eigen::Vector3d(r, 0., 1.)).has_value());
  EXPECT_FALSE(model->Project(Eigen::Vector3d(0., 1.2 * r, 1.)).has_value());
}

TEST(CameraModelTest, FromOptionsAndErrors) {
  proto::CameraIntrinsicsOptions options;
  options.set_width(160);
  options.set_height(120);
  options.set_fx(147.);
  options.set_fy(146.);
  options.set_cx(80.);
  options.set_cy(60.);
  options.set_distortion_model(proto::CameraIntrinsicsOptions::PLUMB_BOB);
  for (double d : {-0.1, 0.01, 0., 0., 0.})
    options.add_distortion_coefficients(d);
  const auto calibration = CameraCalibrationFromOptions(options, "thermal");
  ASSERT_TRUE(calibration.ok()) << calibration.status();
  EXPECT_EQ(calibration->K(0, 0), 147.);
  EXPECT_EQ(calibration->K(1, 1), 146.);
  EXPECT_EQ(calibration->K(0, 2), 80.);
  EXPECT_EQ(calibration->K(1, 2), 60.);
  EXPECT_EQ(calibration->distortion_model, DistortionModel::kPlumbBob);
  EXPECT_EQ(calibration->distortion_coefficients.size(), 5u);
  EXPECT_TRUE(CameraModel::Create(*calibration).ok());

  auto bad = options;
  bad.set_fx(0.);
  const auto no_focal = CameraCalibrationFromOptions(bad, "thermal");
  ASSERT_FALSE(no_focal.ok());
  EXPECT_NE(no_focal.status().message().find("fx=0"), std::string::npos);
  bad = options;
  bad.set_distortion_model(proto::CameraIntrinsicsOptions::EQUIDISTANT);
  const auto wrong_count = CameraCalibrationFromOptions(bad, "thermal");
  ASSERT_FALSE(wrong_count.ok());
  EXPECT_NE(wrong_count.status().message().find("equidistant takes 4"),
            std::string::npos);
  bad = options;
  bad.set_width(0);
  EXPECT_FALSE(CameraCalibrationFromOptions(bad, "thermal").ok());
  bad = options;
  bad.set_distortion_model(proto::CameraIntrinsicsOptions::NONE);
  EXPECT_FALSE(CameraCalibrationFromOptions(bad, "thermal").ok());
}

}  // namespace
}  // namespace sensor
}  // namespace thermal_slam
