#ifndef THERMAL_SLAM_SENSOR_IMU_GRAVITY_H_
#define THERMAL_SLAM_SENSOR_IMU_GRAVITY_H_

#include <cstdint>
#include <deque>
#include <optional>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "absl/status/status.h"
#include "common/time.h"
#include "proto/imu_gravity_options.pb.h"
#include "sensor/imu_data.h"
#include "sensor/range_data.h"

namespace thermal_slam {
namespace sensor {

// OK if max_imu_time_offset_s, orientation_filter_time_constant_s,
// floor_margin, floor_margin_per_meter and ceiling_margin are finite and >= 0
// and buffer_duration_s is finite and > 0; otherwise InvalidArgument naming
// "imu_gravity.<key>", the value and what is allowed.
absl::Status ValidateImuGravityOptions(const proto::ImuGravityOptions& options);

// Follows the direction of gravity in the laser frame from the IMU stream. Only
// the gravity direction is used (a consumer IMU's yaw is not trusted).
class GravityEstimator {
 public:
  GravityEstimator(const proto::ImuGravityOptions& options,
                   const Eigen::Quaterniond& laser_from_imu_rotation);

  // Readings must come in time order; an older one is ignored and counted.
  void AddImuData(const ImuData& imu_data);

  // Unit vector pointing up (against gravity) in the laser frame at 'time',
  // from the reading nearest in time, if it lies within max_imu_time_offset_s.
  std::optional<Eigen::Vector3d> UpDirectionAt(common::Time time) const;

  int num_out_of_order_readings() const { return num_out_of_order_readings_; }
  // Whether any reading has been accepted yet.
  bool has_readings() const { return num_filtered_readings_ > 0; }

 private:
  struct Entry {
    common::Time time;
    Eigen::Vector3d up_in_imu;
  };

  const proto::ImuGravityOptions options_;
  const Eigen::Quaterniond laser_from_imu_rotation_;
  std::deque<Entry> entries_;
  int64_t num_filtered_readings_ = 0;  // accepted readings, for the filter
  int num_out_of_order_readings_ = 0;
};

// The shortest-arc rotation that takes 'up' (a unit vector in the laser frame)
// to +z: the laser frame's gravity alignment, adding no yaw.
Eigen::Quaterniond GravityAlignment(const Eigen::Vector3d& up);

// Projects points onto the plane through the laser orthogonal to gravity
// (x_xy = x - (x.g / g.g) g, Lee, Cho, Myung) and expresses them in the
// gravity-aligned frame (z = 0). A point whose height above the laser (along
// 'up') is outside [min_vertical_offset, max_vertical_offset] is a floor or
// ceiling hit: std::nullopt.
class HorizontalProjector {
 public:
  HorizontalProjector(const Eigen::Vector3d& up, double min_vertical_offset,
                      double max_vertical_offset);
  // Sets '*vertical_offset' (if given) to the point's height above the plane.
  std::optional<Eigen::Vector3f> Project(
      const Eigen::Vector3f& point, float* vertical_offset = nullptr) const;

 private:
  Eigen::Vector3f up_;
  Eigen::Quaternionf alignment_;
  float min_vertical_offset_;
  float max_vertical_offset_;
};

// Projects every point onto the plane through the laser orthogonal to gravity
// (x_xy = x - (x.g / g.g) g) and expresses it in the gravity-aligned frame, so
// all points have z = 0. Points whose distance from that plane exceeds
// outside [min_vertical_offset, max_vertical_offset] are dropped.
PointCloud ProjectOntoHorizontalPlane(const PointCloud& points,
                                      const Eigen::Vector3d& up,
                                      double min_vertical_offset,
                                      double max_vertical_offset);

}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_IMU_GRAVITY_H_
