#include "mapping/map_frame.h"

#include <cmath>

#include "common/transform_proto.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace mapping {
namespace {

proto::SensorSetupOptions LaserAt(const double height) {
  proto::SensorSetupOptions sensors;
  sensors.set_laser_height_above_floor(height);
  return sensors;
}

// Bit for bit, so that a -0 stays -0.
bool SameBits(const double a, const double b) {
  return std::signbit(a) == std::signbit(b) && (a == b || (a != a && b != b));
}

TEST(MapFrameTest, RaisesTheLaserPlaneByTheLaserHeight) {
  const common::Rigid3d laser_plane(
      Eigen::Vector3d(1.5, -2.25, 0.),
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())));
  const common::Rigid3d map = LaserPlaneToMapFrame(laser_plane, LaserAt(0.45));
  EXPECT_EQ(map.translation().z(), 0.45);
  EXPECT_EQ(map.translation().x(), 1.5);
  EXPECT_EQ(map.translation().y(), -2.25);
  EXPECT_EQ(map.rotation().coeffs(), laser_plane.rotation().coeffs());
  // A pose already off the plane moves by the same height.
  const common::Rigid3d raised = LaserPlaneToMapFrame(
      common::Rigid3d::Translation(Eigen::Vector3d(0., 0., 0.1)),
      LaserAt(0.45));
  EXPECT_DOUBLE_EQ(raised.translation().z(), 0.55);
}

// A point on the floor below the laser (node frame z = -h) is at z = 0 in the
// map frame; one at the laser's height at z = h.
TEST(MapFrameTest, TheFloorBelowTheLaserIsAtZeroInTheMapFrame) {
  const common::Rigid3d map_from_node = LaserPlaneToMapFrame(
      common::Rigid3d(Eigen::Vector3d(3., 4., 0.),
                      Eigen::Quaterniond(
                          Eigen::AngleAxisd(-1.2, Eigen::Vector3d::UnitZ()))),
      LaserAt(0.4));
  EXPECT_NEAR((map_from_node * Eigen::Vector3d(2., 1., -0.4)).z(), 0., 1e-15);
  EXPECT_NEAR((map_from_node * Eigen::Vector3d(2., 1., 0.)).z(), 0.4, 1e-15);
}

// Height 0 (unknown): the laser plane is taken as the floor, the pose is
// returned as it is, -0 components included.
TEST(MapFrameTest, UnknownHeightKeepsThePoseBitForBit) {
  const common::Rigid3d laser_plane(Eigen::Vector3d(-0., 2., -0.),
                                    Eigen::Quaterniond(1., -0., 0., -0.));
  const common::Rigid3d map = LaserPlaneToMapFrame(laser_plane, LaserAt(0.));
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(SameBits(map.translation()[i], laser_plane.translation()[i]))
        << i;
  }
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(SameBits(map.rotation().coeffs()[i],
                         laser_plane.rotation().coeffs()[i]))
        << i;
  }
}

// The state-file form changes z only: x, y and the quaternion are copied, not
// recomputed (no re-normalisation, -0 kept), so the records stay exact.
TEST(MapFrameTest, ProtoPoseChangesOnlyZ) {
  proto::Rigid3d pose;
  pose.mutable_translation()->set_x(-0.);
  pose.mutable_translation()->set_y(7.125);
  pose.mutable_rotation()->set_x(-0.);
  pose.mutable_rotation()->set_z(0.6);
  pose.mutable_rotation()->set_w(0.8000001);  // not exactly of unit length
  const proto::Rigid3d map = LaserPlaneToMapFrame(pose, LaserAt(0.4));
  EXPECT_EQ(map.translation().z(), 0.4);
  proto::Rigid3d expected = pose;
  expected.mutable_translation()->set_z(0.4);
  EXPECT_EQ(map.SerializeAsString(), expected.SerializeAsString());
  EXPECT_EQ(LaserPlaneToMapFrame(pose, LaserAt(0.)).SerializeAsString(),
            pose.SerializeAsString());
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
