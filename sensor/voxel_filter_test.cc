#include "sensor/voxel_filter.h"

#include "gtest/gtest.h"

namespace thermal_slam {
namespace sensor {
namespace {

TEST(VoxelFilterTest, KeepsOnePointPerVoxelInOrder) {
  const PointCloud cloud = {{0.01f, 0.01f, 0.f},
                            {0.02f, 0.03f, 0.f},
                            {0.2f, 0.f, 0.f},
                            {-0.01f, 0.f, 0.f}};
  const PointCloud filtered = VoxelFilter(cloud, 0.1f);
  ASSERT_EQ(filtered.size(), 3u);
  EXPECT_EQ(filtered[0], cloud[0]);
  EXPECT_EQ(filtered[1], cloud[2]);
  EXPECT_EQ(filtered[2], cloud[3]);  // negative side is its own voxel
  EXPECT_EQ(VoxelFilterIndices(cloud, 0.1f), (std::vector<int>{0, 2, 3}));
}

TEST(AdaptiveVoxelFilterTest, KeepsAtLeastMinNumPoints) {
  PointCloud cloud;
  for (int i = 0; i < 1000; ++i) cloud.emplace_back(0.01f * i, 1.f, 0.f);
  proto::AdaptiveVoxelFilterOptions options;
  options.set_max_length(2.);
  options.set_min_num_points(150);
  options.set_max_range(50.);
  const PointCloud filtered = AdaptiveVoxelFilter(cloud, options);
  EXPECT_GE(filtered.size(), 150u);
  EXPECT_LT(filtered.size(), 400u);  // it did thin the cloud
}

// Cartographer's 200 points of a 361-beam scan as a fraction per beam: a
// 1081-beam scanner keeps 600, a 180-beam one the floor of 200.
TEST(AdaptiveVoxelFilterTest, MinNumPointsGrowsWithTheBeamCount) {
  proto::AdaptiveVoxelFilterOptions options;
  options.set_min_num_points(200);
  options.set_min_num_points_per_beam(0.555);
  EXPECT_EQ(AdaptiveVoxelFilterMinNumPoints(options, 361), 200);
  EXPECT_EQ(AdaptiveVoxelFilterMinNumPoints(options, 1081), 600);
  EXPECT_EQ(AdaptiveVoxelFilterMinNumPoints(options, 180), 200);
  options.set_min_num_points_per_beam(0.);
  EXPECT_EQ(AdaptiveVoxelFilterMinNumPoints(options, 1081), 200);
}

TEST(AdaptiveVoxelFilterTest, DropsFarPoints) {
  const PointCloud cloud = {{1.f, 0.f, 0.f}, {100.f, 0.f, 0.f}};
  proto::AdaptiveVoxelFilterOptions options;
  options.set_max_length(0.5);
  options.set_min_num_points(10);
  options.set_max_range(10.);
  EXPECT_EQ(AdaptiveVoxelFilter(cloud, options).size(), 1u);
}

}  // namespace
}  // namespace sensor
}  // namespace thermal_slam
