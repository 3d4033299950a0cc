#include "thermal_slam/thermal/thermal_map_pictures.h"

#include <random>

#include "common/colour_map.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace thermal {
namespace {

proto::ThermalOutputOptions Options() {
  proto::ThermalOutputOptions options;
  options.set_colour_scale_min(10.);
  options.set_colour_scale_max(40.);
  options.set_elevation_resolution(0.05);
  options.set_top_view_resolution(0.05);
  options.set_min_wall_length(1.5);
  options.set_wall_line_tolerance(0.15);
  return options;
}

// A 20 m wall along y = 0 seen from +y, 0.05 to 2.6 m high, points every
// 5 cm whose heights wander like fused voxel means (+-1.5 cm: two rows may
// round to one pixel row and leave the next empty), 25 degC, with an opening
// from 10 to 10.5 m.
std::vector<ThermalMapPoint> WallPoints() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> jitter(-0.015f, 0.015f);
  std::vector<ThermalMapPoint> points;
  for (double u = 0.; u <= 20.0001; u += 0.05) {
    if (u > 10.02 && u < 10.48) continue;
    for (double z = 0.05; z <= 2.6001; z += 0.05) {
      ThermalMapPoint p{};
      p.position = Eigen::Vector3f(u, 0.f, z + jitter(rng));
      p.normal = Eigen::Vector2f(0.f, 1.f);
      p.temperature = 25.f;
      p.num_views = 2;
      points.push_back(p);
    }
  }
  return points;
}

WallFace Face(const std::vector<ThermalMapPoint>& points) {
  WallFace face;
  face.start = Eigen::Vector2d(0., 0.);
  face.end = Eigen::Vector2d(20., 0.);
  face.normal = Eigen::Vector2d(0., 1.);
  for (size_t i = 0; i < points.size(); ++i) face.points.push_back(i);
  return face;
}

cv::Vec3b Colour(double celsius) {
  const auto rgb = common::ColourOf(celsius, 10., 40.);
  return cv::Vec3b(rgb[2], rgb[1], rgb[0]);
}

TEST(ThermalMapPicturesTest, WallElevationIsWideAndHasNoMissingRows) {
  const std::vector<ThermalMapPoint> points = WallPoints();
  const cv::Mat image = RenderWallElevation(Face(points), 3, points, Options());
  // 40 px per metre: 800 px for 20 m, plus the axis and the colour bar.
  ASSERT_GE(image.cols, 800 + 58 + 60);
  // The rows showing the wall's colour form one block, as tall as the wall
  // at 40 px/m or more: no stripe of missing rows.
  const cv::Vec3b wall = Colour(25.);
  int first = -1, last = -1, rows_with_wall = 0;
  for (int y = 0; y < image.rows; ++y) {
    int n = 0;
    for (int x = 0; x < image.cols; ++x) n += image.at<cv::Vec3b>(y, x) == wall;
    if (n < 700) continue;
    if (first < 0) first = y;
    last = y;
    ++rows_with_wall;
  }
  ASSERT_GE(first, 0);
  EXPECT_EQ(rows_with_wall, last - first + 1);
  EXPECT_GE(rows_with_wall, static_cast<int>(2.5 * 40));
  // The opening (9 of the 401 columns of 5 cm) stays grey (no value).
  const int middle = (first + last) / 2;
  int grey = 0, coloured = 0;
  for (int x = 0; x < image.cols; ++x) {
    grey += image.at<cv::Vec3b>(middle, x) == cv::Vec3b(200, 200, 200);
    coloured += image.at<cv::Vec3b>(middle, x) == wall;
  }
  EXPECT_NEAR(static_cast<double>(grey) / (grey + coloured), 9. / 401., 0.002);
}

TEST(ThermalMapPicturesTest, ShortWallsAreTallEnoughToRead) {
  std::vector<ThermalMapPoint> points = WallPoints();
  // Only the first 2 m, 0.5 m high.
  std::vector<ThermalMapPoint> low;
  for (const ThermalMapPoint& p : points) {
    if (p.position.x() <= 2.f && p.position.z() <= 0.5f) low.push_back(p);
  }
  WallFace face = Face(low);
  face.end = Eigen::Vector2d(2., 0.);
  const cv::Mat image = RenderWallElevation(face, 1, low, Options());
  int rows_with_wall = 0;
  for (int y = 0; y < image.rows; ++y) {
    int n = 0;
    for (int x = 0; x < image.cols; ++x) {
      n += image.at<cv::Vec3b>(y, x) == Colour(25.);
    }
    rows_with_wall += n > 50;
  }
  EXPECT_GE(rows_with_wall, 160);
  // The two title lines fit: the canvas is wider than the plot needs.
  EXPECT_GE(image.cols, 400);
}

TEST(ThermalMapPicturesTest, TopViewDrawsWallsThickOnTheMap) {
  const std::vector<ThermalMapPoint> points = WallPoints();
  OccupancyImage map;
  map.resolution = 0.05;
  map.origin = Eigen::Vector2d(-2., -3.);
  map.pixels = cv::Mat(120, 480, CV_8UC1, cv::Scalar(254));  // all free
  const cv::Mat image = RenderTopView(points, {Face(points)}, Options(), &map);
  // Down a column through the wall's middle (x = 5 m): at least 5 px of the
  // wall's colour, and the free map in white around it.
  int wall_pixels = 0, white = 0;
  const int column = static_cast<int>((5. + 1.) / 0.05);  // 1 m margin
  for (int y = 0; y < image.rows; ++y) {
    const cv::Vec3b v = image.at<cv::Vec3b>(y, column);
    wall_pixels += v == Colour(25.);
    white += v == cv::Vec3b(255, 255, 255);
  }
  EXPECT_GE(wall_pixels, 5);
  EXPECT_GE(white, 20);
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
