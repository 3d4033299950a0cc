#include "mapping/map_frame.h"

#include "common/transform_proto.h"

namespace thermal_slam {
namespace mapping {

common::Rigid3d LaserPlaneToMapFrame(const common::Rigid3d& laser_plane_pose,
                                     const proto::SensorSetupOptions& sensors) {
  const double height = sensors.laser_height_above_floor();
  // Unknown height: the pose as it is (adding 0 would turn a z of -0 into +0,
  // a different byte in a state file).
  if (height == 0.) return laser_plane_pose;
  const Eigen::Vector3d& t = laser_plane_pose.translation();
  return common::Rigid3d(Eigen::Vector3d(t.x(), t.y(), t.z() + height),
                         laser_plane_pose.rotation());
}

proto::Rigid3d LaserPlaneToMapFrame(const proto::Rigid3d& laser_plane_pose,
                                    const proto::SensorSetupOptions& sensors) {
  const proto::Quaterniond& q = laser_plane_pose.rotation();
  return common::ToProto(LaserPlaneToMapFrame(
      common::Rigid3d(common::ToEigen(laser_plane_pose.translation()),
                      Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z())),
      sensors));
}

}  // namespace mapping
}  // namespace thermal_slam
