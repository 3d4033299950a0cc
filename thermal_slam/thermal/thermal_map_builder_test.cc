#include "thermal_slam/thermal/thermal_map_builder.h"

#include <algorithm>
#include <map>
#include <memory>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace thermal {
namespace {

// A 2 x 1 m occupancy map at 0.5 m from (0, 0): free on the left half
// (x < 1), occupied on the right.
OccupancyImage HalfFreeMap() {
  OccupancyImage map;
  map.resolution = 0.5;
  map.origin = Eigen::Vector2d::Zero();
  map.pixels = cv::Mat(2, 4, CV_8UC1, cv::Scalar(0));
  map.pixels.colRange(0, 2).setTo(cv::Scalar(254));
  return map;
}

// One view of a 1 m column of points at each (x, y) (node frame = map
// frame), 10 degC.
std::shared_ptr<const ThermalCloud> CloudAt(
    const std::vector<Eigen::Vector2f>& footprints) {
  auto cloud = std::make_shared<ThermalCloud>();
  int column = 0;
  for (const Eigen::Vector2f& xy : footprints) {
    for (int h = 0; h < 10; ++h) {
      ThermalPoint point;
      point.position = Eigen::Vector3f(xy.x(), xy.y(), 0.05f + 0.1f * h);
      point.normal = Eigen::Vector2f::UnitX();
      point.temperature = 10.f;
      point.range = 2.f;
      point.incidence = 0.f;
      point.footprint = 0.01f;
      point.column = column;
      cloud->points.push_back(point);
    }
    ++column;
  }
  return cloud;
}

proto::ThermalOptions Options() {
  proto::ThermalOptions options;
  options.mutable_map()->set_voxel_size(0.1);
  options.mutable_map()->set_reference_range(4.);
  options.mutable_map()->set_min_views(1);
  options.mutable_map()->set_drop_points_in_free_space(true);
  return options;
}

TEST(ThermalMapBuilderTest, PointsInFreeSpaceAreDroppedOthersKept) {
  const std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>> clouds =
      {{mapping::NodeId{0, 0},
        CloudAt({{0.55f, 0.55f}, {1.55f, 0.55f}, {5.55f, 0.55f}})}};
  const std::map<mapping::NodeId, common::Rigid3d> poses = {
      {mapping::NodeId{0, 0}, common::Rigid3d::Identity()}};
  const OccupancyImage map = HalfFreeMap();

  const ThermalMapBuildResult without =
      BuildThermalMap(clouds, poses, Options());
  EXPECT_EQ(without.num_fused, 30);
  EXPECT_EQ(without.num_dropped_in_free_space, 0);
  EXPECT_EQ(without.points.size(), 30u);

  const ThermalMapBuildResult with =
      BuildThermalMap(clouds, poses, Options(), &map);
  EXPECT_EQ(with.num_fused, 30);
  // The column at x 0.55 stands in a free pixel; the one on the occupied
  // pixel and the one outside the map (unknown) stay.
  EXPECT_EQ(with.num_dropped_in_free_space, 10);
  ASSERT_EQ(with.points.size(), 20u);
  for (const ThermalMapPoint& point : with.points) {
    EXPECT_GT(point.position.x(), 1.f);
  }
}

TEST(ThermalMapBuilderTest, TheTestUsesTheMapFramePose) {
  // In its node frame the column is on the occupied half; the node's pose
  // moves it 1 m to the left, into free space.
  const std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>> clouds =
      {{mapping::NodeId{0, 0}, CloudAt({{1.55f, 0.55f}})}};
  const std::map<mapping::NodeId, common::Rigid3d> poses = {
      {mapping::NodeId{0, 0},
       common::Rigid3d::Translation(Eigen::Vector3d(-1., 0., 0.4))}};
  const OccupancyImage map = HalfFreeMap();
  const ThermalMapBuildResult result =
      BuildThermalMap(clouds, poses, Options(), &map);
  EXPECT_EQ(result.num_dropped_in_free_space, 10);
  EXPECT_TRUE(result.points.empty());
}

// Heights come from the node poses alone (map frame: a laser 0.4 m above the
// floor has z = 0.4), with no offset added on top.
TEST(ThermalMapBuilderTest, HeightsAreTheNodeFramesPlacedAtTheirPoses) {
  // Node-frame columns from 0.05 to 0.95 m.
  const std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>> clouds =
      {{mapping::NodeId{0, 0}, CloudAt({{1.55f, 0.55f}})},
       {mapping::NodeId{1, 0}, CloudAt({{5.55f, 0.55f}})}};
  // Two trajectories whose lasers are 0.4 and 0.6 m above the floor.
  const std::map<mapping::NodeId, common::Rigid3d> poses = {
      {mapping::NodeId{0, 0},
       common::Rigid3d::Translation(Eigen::Vector3d(0., 0., 0.4))},
      {mapping::NodeId{1, 0},
       common::Rigid3d::Translation(Eigen::Vector3d(0., 0., 0.6))}};
  const ThermalMapBuildResult result =
      BuildThermalMap(clouds, poses, Options());
  ASSERT_EQ(result.points.size(), 20u);
  float min_z[2] = {100.f, 100.f};
  for (const ThermalMapPoint& point : result.points) {
    float& z = min_z[point.position.x() > 3.f ? 1 : 0];
    z = std::min(z, point.position.z());
  }
  EXPECT_NEAR(min_z[0], 0.45f, 1e-4f);
  EXPECT_NEAR(min_z[1], 0.65f, 1e-4f);
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
