#include "thermal_slam/calibration/view_projection.h"

namespace thermal_slam {
namespace calibration {

common::Rigid3d MapFromAlignedLaser(const ViewPose& view, const double dt) {
  const Eigen::Vector3d planar = view.pose.planar + dt * view.pose.rate;
  return common::Rigid3d(
      Eigen::Vector3d(planar.x(), planar.y(), view.laser_height),
      Eigen::Quaterniond(
          Eigen::AngleAxisd(planar.z(), Eigen::Vector3d::UnitZ())));
}

}  // namespace calibration
}  // namespace thermal_slam
