#include "thermal_slam/map_rendering.h"

#include <cmath>
#include <vector>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace {

proto::SubmapsOptions Submaps() {
  proto::SubmapsOptions options;
  options.set_resolution(0.05);
  options.mutable_range_data_inserter()->set_hit_probability(0.55);
  options.mutable_range_data_inserter()->set_miss_probability(
      0.3);  // free after a few scans
  options.mutable_range_data_inserter()->set_insert_free_space(true);
  return options;
}

proto::MapOutputOptions MaxSide(const int pixels) {
  proto::MapOutputOptions options;
  options.set_max_side_in_pixels(pixels);
  return options;
}

// Returns on a circle of radius 2 m around 'centre', scanned 'times' times
// (enough hits to pass map_server's occupied threshold).
std::vector<PlacedScan> RingAt(const Eigen::Vector2d& centre, int times) {
  PlacedScan scan;
  scan.local_pose = common::Rigid3d::Translation({centre.x(), centre.y(), 0.});
  scan.global_pose = scan.local_pose;
  scan.range_data_in_local.origin = centre.cast<float>().homogeneous();
  scan.range_data_in_local.origin.z() = 0.f;
  for (int i = 0; i < 360; ++i) {
    const double angle = i * M_PI / 180.;
    const Eigen::Vector2d p =
        centre + 2. * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    scan.range_data_in_local.returns.emplace_back(p.x(), p.y(), 0.f);
  }
  return std::vector<PlacedScan>(times, scan);
}

uchar PixelAt(const OccupancyImage& map, const Eigen::Vector2d& point) {
  const cv::Point pixel = map.ToPixel(point);
  return map.pixels.at<uchar>(pixel.y, pixel.x);
}

TEST(MapRenderingTest, WallsOccupiedInsideFreeAtTheSubmapResolution) {
  const OccupancyImage map =
      RenderOccupancy(RingAt({1., -1.}, 10), Submaps(), MaxSide(8192));
  EXPECT_EQ(map.resolution, 0.05);
  // 4 m plus a cell of margin on each side.
  EXPECT_NEAR(map.pixels.cols, 4. / 0.05 + 3., 1.);
  EXPECT_EQ(PixelAt(map, {3., -1.}), 0);     // on the ring: occupied
  EXPECT_EQ(PixelAt(map, {1.5, -1.}), 254);  // inside: free
}

TEST(MapRenderingTest, IsFreeOnlyWhereTheLaserSawThrough) {
  const OccupancyImage map =
      RenderOccupancy(RingAt({1., -1.}, 10), Submaps(), MaxSide(8192));
  EXPECT_TRUE(map.IsFree({1.5, -1.}));   // inside the ring
  EXPECT_FALSE(map.IsFree({3., -1.}));   // on it: occupied
  EXPECT_FALSE(map.IsFree({2.9, 0.9}));  // behind it (a corner): unknown
  EXPECT_FALSE(map.IsFree({50., -1.}));  // outside the image
  EXPECT_FALSE(map.IsFree({1e30, -1.}));
  EXPECT_FALSE(map.IsFree({std::nan(""), -1.}));
}

TEST(MapRenderingTest, CoarsenedByPowersOfTwoToFitTheMaxSide) {
  // 4 m at 0.05 m is 83 pixels: 40 pixels needs 0.2 m cells.
  const OccupancyImage map =
      RenderOccupancy(RingAt({0., 0.}, 10), Submaps(), MaxSide(40));
  EXPECT_EQ(map.resolution, 0.2);
  EXPECT_LE(map.pixels.cols, 40);
  EXPECT_LE(map.pixels.rows, 40);
  EXPECT_EQ(PixelAt(map, {2., 0.}), 0);
  EXPECT_EQ(PixelAt(map, {0., 0.}), 254);
  // 0: no limit.
  EXPECT_EQ(
      RenderOccupancy(RingAt({0., 0.}, 1), Submaps(), MaxSide(0)).resolution,
      0.05);
}

TEST(MapRenderingTest, ScansFarApartGiveABoundedImage) {
  // A trajectory that jumped 100 km (a bad odometry prior): at 0.05 m the
  // image would need 2e6 x 2e6 pixels.
  std::vector<PlacedScan> scans = RingAt({0., 0.}, 1);
  const std::vector<PlacedScan> far = RingAt({1e5, 1e5}, 1);
  scans.insert(scans.end(), far.begin(), far.end());
  const OccupancyImage map = RenderOccupancy(scans, Submaps(), MaxSide(1024));
  EXPECT_LE(map.pixels.cols, 1024);
  EXPECT_LE(map.pixels.rows, 1024);
  EXPECT_GE(map.resolution, 1e5 / 1024);
  EXPECT_NE(PixelAt(map, {1e5 + 2., 1e5}), 205);  // the far scan is drawn
}

TEST(MapRenderingTest, ValidatesOptions) {
  EXPECT_TRUE(ValidateMapOutputOptions(MaxSide(0)).ok());
  EXPECT_EQ(ValidateMapOutputOptions(MaxSide(-1)).message(),
            "map_output.max_side_in_pixels: expected >= 0 (0: no limit), got "
            "-1");
}

}  // namespace
}  // namespace thermal_slam
