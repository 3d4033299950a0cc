#include "thermal_slam/thermal/thermal_cloud.h"

#include <cmath>

#include "gtest/gtest.h"
#include "proto/thermal_options.pb.h"
#include "thermal_slam/thermal/thermal_projection_for_testing.h"

namespace thermal_slam {
namespace thermal {
namespace {

using testing::Camera;
using testing::CameraFromNode;
using testing::ExtrusionOptions;
using testing::ProjectionOptions;

constexpr double kColumnX = 2.;
constexpr double kColumnHalfWidth = 0.2;
constexpr double kWallX = 5.;
constexpr float kColumnTemperature = 40.f;
constexpr float kWallTemperature = 20.f;

// What the camera sees: the column's front face (x = 2, |y| <= 0.2) in front
// of a wall at x = 5.
cv::Mat RenderImage() {
  cv::Mat image(120, 160, CV_32FC1);
  for (int v = 0; v < 120; ++v) {
    for (int u = 0; u < 160; ++u) {
      const double y_at_column = -kColumnX * (u - 80.) / 100.;
      image.at<float>(v, u) = std::abs(y_at_column) <= kColumnHalfWidth
                                  ? kColumnTemperature
                                  : kWallTemperature;
    }
  }
  return image;
}

sensor::PointCloud Scan() {
  sensor::PointCloud scan;
  for (double y = -3.; y <= 3.; y += 0.025) {
    scan.emplace_back(kWallX, y, 0.f);
  }
  for (double y = -kColumnHalfWidth; y <= kColumnHalfWidth + 1e-9; y += 0.025) {
    scan.emplace_back(kColumnX, y, 0.f);
  }
  return scan;
}

TEST(ThermalCloudTest, ExtrusionHeightsSpanFloorToCeiling) {
  const std::vector<float> heights =
      ExtrusionHeights(0.4, 3.0, ExtrusionOptions());
  ASSERT_FALSE(heights.empty());
  EXPECT_NEAR(heights.front(), -0.35, 1e-6);
  EXPECT_NEAR(heights.back(), 2.55, 1e-5);
  EXPECT_EQ(heights.size(), 59u);
}

TEST(ThermalCloudTest, ProjectsToTheHandComputedPixel) {
  // One short wall segment straight ahead at x = 4, z = 0.5 above the laser:
  // pixel u = 80 - 100 * y / 4, v = 60 - 100 * 0.5 / 4 = 47.5. A temperature
  // ramp along u checks the bilinear sample.
  sensor::PointCloud scan;
  for (int i = -4; i <= 4; ++i) scan.emplace_back(4.f, 0.025f * i, 0.f);
  const std::vector<WallColumn> columns =
      ComputeWallColumns(scan, ExtrusionOptions(), ProjectionOptions());
  ASSERT_EQ(columns.size(), scan.size());
  EXPECT_NEAR(columns[4].normal.x(), -1.f, 1e-5);  // facing the laser
  cv::Mat image(120, 160, CV_32FC1);
  for (int v = 0; v < 120; ++v) {
    for (int u = 0; u < 160; ++u) image.at<float>(v, u) = 10.f + 0.1f * u;
  }
  const ThermalCloud cloud = ComputeThermalCloud(
      columns, {0.5f}, CameraFromNode(), Camera(), image, ProjectionOptions());
  ASSERT_EQ(cloud.points.size(), columns.size());
  for (const ThermalPoint& point : cloud.points) {
    const double u = 80. - 100. * point.position.y() / 4.;
    EXPECT_NEAR(point.temperature, 10. + 0.1 * u, 1e-4);
    EXPECT_NEAR(point.range, std::hypot(4., point.position.y(), 0.5), 1e-5);
    EXPECT_NEAR(point.footprint, 4. / 100., 1e-6);
  }
}

TEST(ThermalCloudTest, WallBehindAColumnDoesNotTakeItsTemperature) {
  const std::vector<WallColumn> columns =
      ComputeWallColumns(Scan(), ExtrusionOptions(), ProjectionOptions());
  const std::vector<float> heights =
      ExtrusionHeights(0.4, 3.0, ExtrusionOptions());
  const ThermalCloud cloud =
      ComputeThermalCloud(columns, heights, CameraFromNode(), Camera(),
                          RenderImage(), ProjectionOptions());
  int num_column = 0;
  int num_wall_visible = 0;
  for (const ThermalPoint& point : cloud.points) {
    const double y = point.position.y();
    if (std::abs(point.position.x() - kColumnX) < 0.01) {
      ++num_column;
      if (std::abs(y) < kColumnHalfWidth - 0.05) {
        EXPECT_NEAR(point.temperature, kColumnTemperature, 1e-3);
      }
      continue;
    }
    // The column's shadow on the wall spans |y| < 0.2 * 5 / 2 = 0.5.
    EXPECT_GT(std::abs(y), 0.45) << "wall point behind the column kept at y "
                                 << y << " with " << point.temperature;
    if (std::abs(y) > 0.6) {
      EXPECT_NEAR(point.temperature, kWallTemperature, 1e-3);
      ++num_wall_visible;
    }
  }
  EXPECT_GT(num_column, 100);
  EXPECT_GT(num_wall_visible, 1000);
}

TEST(ThermalCloudTest, WithoutTheColumnTheWallIsSeen) {
  sensor::PointCloud scan;
  for (double y = -3.; y <= 3.; y += 0.025) scan.emplace_back(kWallX, y, 0.f);
  const std::vector<WallColumn> columns =
      ComputeWallColumns(scan, ExtrusionOptions(), ProjectionOptions());
  cv::Mat image(120, 160, CV_32FC1, cv::Scalar(kWallTemperature));
  const ThermalCloud cloud = ComputeThermalCloud(
      columns, ExtrusionHeights(0.4, 3.0, ExtrusionOptions()), CameraFromNode(),
      Camera(), image, ProjectionOptions());
  int behind = 0;
  for (const ThermalPoint& point : cloud.points) {
    if (std::abs(point.position.y()) < 0.45) ++behind;
  }
  EXPECT_GT(behind, 500);
}

TEST(ThermalCloudTest, BilinearSampleAndNaN) {
  cv::Mat image(2, 2, CV_32FC1);
  image.at<float>(0, 0) = 0.f;
  image.at<float>(0, 1) = 1.f;
  image.at<float>(1, 0) = 2.f;
  image.at<float>(1, 1) = 3.f;
  EXPECT_NEAR(SampleBilinear(image, Eigen::Vector2d(0.5, 0.5)), 1.5f, 1e-6);
  EXPECT_NEAR(SampleBilinear(image, Eigen::Vector2d(0.25, 0.)), 0.25f, 1e-6);
  image.at<float>(1, 1) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(std::isnan(SampleBilinear(image, Eigen::Vector2d(0.5, 0.5))));
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
