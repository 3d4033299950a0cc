#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_VIEW_PROJECTION_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_VIEW_PROJECTION_H_

#include <array>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "ceres/rotation.h"
#include "common/rigid_transform.h"
#include "thermal_slam/calibration/fixed_trajectory.h"
#include "thermal_slam/thermal/camera_projector.h"

namespace thermal_slam {
namespace calibration {

// The laser's pose when one image was exposed, as a function of the camera's
// time offset: FixedTrajectory's pose at stamp + 'linearized_at' (a time
// offset, s) and its rate, so that at a time offset tau the planar pose is
// planar + rate * (tau - linearized_at). The calibration re-linearises after
// each solve; within one the offset moves by milliseconds, over which the
// laser's motion is close to uniform.
struct ViewPose {
  int image = -1;  // index into CalibrationData::images
  // The segment of the trajectory the view lies in (SegmentCorrection).
  int segment = 0;
  double linearized_at = 0.;
  FixedTrajectory::Pose pose;
  double laser_height = 0.;  // z of the laser in the map frame
};

// What a 2D SLAM trajectory does not know about the laser's pose over one
// stretch of time (a segment): how high the floor under the robot lies
// above the map's floor, and how wrong the IMU's gravity direction is.
// Parameter block of 3: the laser's height offset (m) and a small rotation
// (rad) about the gravity-aligned frame's x and y axes, applied after the
// gravity alignment: laser_in_map = Rz(yaw) R_xy(tilt) G^-1 ... The
// calibration estimates one per segment, their means held at zero: the
// camera's height is then relative to the mean floor under the robot, its
// roll and pitch relative to the mean IMU tilt.
inline constexpr int kSegmentSize = 3;
using SegmentCorrection = std::array<double, kSegmentSize>;

// The stated extrinsic in the form the projection uses.
struct StatedCamera {
  explicit StatedCamera(const common::Rigid3d& laser_from_camera)
      : camera_from_laser_rotation(
            laser_from_camera.rotation().toRotationMatrix().transpose()),
        translation(laser_from_camera.translation()) {}
  Eigen::Matrix3d camera_from_laser_rotation;  // R_stated^T
  Eigen::Vector3d translation;                 // t_stated (laser frame)
};

// 'point' (map frame) in the optical frame of the camera of 'view' with the
// correction (rotation vector, translation, time offset of CameraCorrection
// plus 'stated_time_offset') and the view's segment correction (height
// offset h, tilt t):
//   aligned = R_xy(t)^-1 Rz(-yaw) (point - (x, y, z + h)),  pose at the
//             time offset,
//   laser = G^-1 aligned,
//   camera = R_stated^T exp(-rotation) (laser - t_stated - translation).
template <typename T>
Eigen::Matrix<T, 3, 1> MapPointInCamera(const ViewPose& view,
                                        const StatedCamera& stated,
                                        double stated_time_offset,
                                        const T* rotation, const T* translation,
                                        const T* time_offset, const T* segment,
                                        const Eigen::Vector3d& point) {
  using std::cos;
  using std::sin;
  const T dt = time_offset[0] + (stated_time_offset - view.linearized_at);
  const T x = view.pose.planar.x() + view.pose.rate.x() * dt;
  const T y = view.pose.planar.y() + view.pose.rate.y() * dt;
  const T yaw = view.pose.planar.z() + view.pose.rate.z() * dt;
  const T dx = point.x() - x;
  const T dy = point.y() - y;
  const T c = cos(yaw);
  const T s = sin(yaw);
  // Into the gravity-aligned laser frame (its tilt corrected), then the
  // laser frame.
  const T level[3] = {c * dx + s * dy, -s * dx + c * dy,
                      point.z() - view.laser_height - segment[0]};
  const T untilt[3] = {-segment[1], -segment[2], T(0.)};
  Eigen::Matrix<T, 3, 1> aligned;
  ceres::AngleAxisRotatePoint(untilt, level, aligned.data());
  const Eigen::Matrix<T, 3, 1> laser =
      view.pose.gravity_alignment.conjugate().toRotationMatrix().cast<T>() *
      aligned;
  Eigen::Matrix<T, 3, 1> offset;
  for (int i = 0; i < 3; ++i) {
    offset[i] = laser[i] - stated.translation[i] - translation[i];
  }
  const T minus_rotation[3] = {-rotation[0], -rotation[1], -rotation[2]};
  Eigen::Matrix<T, 3, 1> turned;
  ceres::AngleAxisRotatePoint(minus_rotation, offset.data(), turned.data());
  return stated.camera_from_laser_rotation.cast<T>() * turned;
}

// The gravity-aligned laser frame of 'view' in the map frame, 'dt' seconds
// after the time it was linearised at (x, y, z = the laser height, heading).
common::Rigid3d MapFromAlignedLaser(const ViewPose& view, double dt);

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_VIEW_PROJECTION_H_
