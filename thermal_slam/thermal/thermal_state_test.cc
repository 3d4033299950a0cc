#include "thermal_slam/thermal/thermal_state.h"

#include <cmath>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace thermal {
namespace {

ThermalCloud TestCloud() {
  ThermalCloud cloud;
  cloud.node_time = common::FromNanoseconds(1700000000123456789);
  cloud.image_time = common::FromNanoseconds(1700000000100000001);
  cloud.camera_position = Eigen::Vector3f(0.1f, -0.2f, 0.35f);
  for (int i = 0; i < 5; ++i) {
    cloud.points.push_back(ThermalPoint{
        Eigen::Vector3f(1.f + i, 2.5f, 0.1f * i), Eigen::Vector2f(0.6f, 0.8f),
        20.f + 0.37f * i, 3.f + i, 0.2f * i, 0.004f * (i + 1), 10 + i});
  }
  return cloud;
}

TEST(ThermalStateTest, CloudRoundTripIsExact) {
  const ThermalCloud cloud = TestCloud();
  const proto::ThermalCloudState proto =
      ThermalCloudToProto(mapping::NodeId{1, 42}, cloud);
  EXPECT_EQ(proto.num_points(), 5u);
  // Every point has its own x: five runs of one point.
  EXPECT_EQ(proto.run_length_size(), 5);
  const absl::StatusOr<ThermalCloudFromState> back =
      ThermalCloudFromProto(proto);
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->node_id, (mapping::NodeId{1, 42}));
  EXPECT_EQ(back->cloud.node_time, cloud.node_time);
  EXPECT_EQ(back->cloud.image_time, cloud.image_time);
  EXPECT_EQ(back->cloud.camera_position, cloud.camera_position);
  ASSERT_EQ(back->cloud.points.size(), cloud.points.size());
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    const ThermalPoint& a = cloud.points[i];
    const ThermalPoint& b = back->cloud.points[i];
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.normal, b.normal);
    EXPECT_EQ(a.temperature, b.temperature);
    EXPECT_EQ(a.range, b.range);
    EXPECT_EQ(a.incidence, b.incidence);
    EXPECT_EQ(a.footprint, b.footprint);
    EXPECT_EQ(a.column, b.column);
  }
  EXPECT_EQ(ThermalCloudToProto(back->node_id, back->cloud).SerializeAsString(),
            proto.SerializeAsString());
}

// Points of one extruded column share x, y, normal and column index: stored
// once per run; the heights are stored once per cloud.
TEST(ThermalStateTest, ColumnsBecomeRuns) {
  ThermalCloud cloud;
  for (int c = 0; c < 3; ++c) {
    for (int h = 0; h < 4; ++h) {
      cloud.points.push_back(
          ThermalPoint{Eigen::Vector3f(1.f + c, -2.f, -0.3f + 0.2f * h),
                       Eigen::Vector2f(0.f, 1.f), 20.f + h, 2.f + 0.1f * h,
                       0.1f * h, 0.002f + 0.0001f * h, 7 + 2 * c});
    }
  }
  cloud.points.push_back(cloud.points.front());  // column 7 again, at the end
  const proto::ThermalCloudState proto =
      ThermalCloudToProto(mapping::NodeId{0, 3}, cloud);
  ASSERT_EQ(proto.run_length_size(), 4);
  EXPECT_EQ(proto.run_length(0), 4u);
  EXPECT_EQ(proto.run_length(3), 1u);
  EXPECT_EQ(proto.run_column_delta(0), 7);
  EXPECT_EQ(proto.run_column_delta(1), 2);
  EXPECT_EQ(proto.run_column_delta(3), -4);
  EXPECT_EQ(proto.z_values().size(), 4u * 4);
  EXPECT_EQ(proto.run_x().size(), 4u * 4);
  const auto back = ThermalCloudFromProto(proto);
  ASSERT_TRUE(back.ok()) << back.status();
  ASSERT_EQ(back->cloud.points.size(), cloud.points.size());
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    EXPECT_EQ(back->cloud.points[i].position, cloud.points[i].position) << i;
    EXPECT_EQ(back->cloud.points[i].column, cloud.points[i].column) << i;
    EXPECT_EQ(back->cloud.points[i].range, cloud.points[i].range) << i;
    EXPECT_EQ(back->cloud.points[i].incidence, cloud.points[i].incidence) << i;
    EXPECT_EQ(back->cloud.points[i].footprint, cloud.points[i].footprint) << i;
  }
}

TEST(ThermalStateTest, CloudWithAShortColumnIsRejected) {
  proto::ThermalCloudState proto =
      ThermalCloudToProto(mapping::NodeId{0, 7}, TestCloud());
  proto.mutable_incidence()->resize(16);
  const auto back = ThermalCloudFromProto(proto);
  ASSERT_FALSE(back.ok());
  EXPECT_EQ(back.status().message(),
            "thermal cloud of node (0, 7): column incidence has 16 bytes, "
            "expected 20 (4 per point)");
  // A NaN temperature (byte planes of point 2: offsets 2, 7, 12, 17).
  proto = ThermalCloudToProto(mapping::NodeId{0, 7}, TestCloud());
  (*proto.mutable_temperature())[12] = '\xc0';
  (*proto.mutable_temperature())[17] = '\x7f';
  const auto nan = ThermalCloudFromProto(proto);
  ASSERT_FALSE(nan.ok());
  EXPECT_EQ(nan.status().message(),
            "thermal cloud of node (0, 7): point 2 has a non-finite value");
}

TEST(ThermalStateTest, MapRoundTripIsExactAndChecked) {
  std::vector<ThermalMapPoint> points;
  for (int i = 0; i < 4; ++i) {
    points.push_back(ThermalMapPoint{
        Eigen::Vector3f(0.5f * i, -1.f, 1.25f), Eigen::Vector2f(1.f, 0.f),
        30.f - i, 0.1f * i, i + 1, common::FromNanoseconds(1000 + i),
        common::FromNanoseconds(5000 + i), 0.7f});
  }
  const proto::ThermalMapState proto = ThermalMapToProto(points);
  const auto back = ThermalMapFromProto(proto);
  ASSERT_TRUE(back.ok()) << back.status();
  ASSERT_EQ(back->size(), points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ((*back)[i].position, points[i].position);
    EXPECT_EQ((*back)[i].temperature, points[i].temperature);
    EXPECT_EQ((*back)[i].standard_deviation, points[i].standard_deviation);
    EXPECT_EQ((*back)[i].num_views, points[i].num_views);
    EXPECT_EQ((*back)[i].first_time, points[i].first_time);
    EXPECT_EQ((*back)[i].last_time, points[i].last_time);
    EXPECT_EQ((*back)[i].viewpoint_baseline, points[i].viewpoint_baseline);
  }
  proto::ThermalMapState bad = proto;
  bad.add_xyz(1.f);
  const auto rejected = ThermalMapFromProto(bad);
  ASSERT_FALSE(rejected.ok());
  EXPECT_EQ(rejected.status().message(),
            "thermal map: column xyz has 13 values, expected 12");
}

}  // namespace
}  // namespace thermal
}  // namespace thermal_slam
