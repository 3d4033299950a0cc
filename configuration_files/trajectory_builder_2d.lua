-- Defaults of local SLAM (proto thermal_slam.proto.TrajectoryBuilderOptions).
-- Tuned to the sensor, not to the place: robot files override sensor-related keys.

include "mapping_2d.lua"

TRAJECTORY_BUILDER_2D = {
  submaps = SUBMAPS_2D,
  imu_gravity = {
    use_imu = true,
    max_imu_time_offset_s = 0.05,
    orientation_filter_time_constant_s = 0.,
    floor_margin = 0.10,
    ceiling_margin = 0.10,
    buffer_duration_s = 1.,
  },
  use_per_beam_motion_compensation = true,
  voxel_filter_size = 0.025,
  adaptive_voxel_filter = {
    max_length = 0.5,
    min_num_points = 200,
    max_range = 50.,
  },
  min_num_points = 20,
  use_online_correlative_scan_matching = false,
  real_time_correlative_scan_matcher = REAL_TIME_CORRELATIVE_SCAN_MATCHER_2D,
  ceres_scan_matcher = CERES_SCAN_MATCHER_2D,
  motion_filter = {
    max_time_seconds = 5.,
    max_distance_meters = 0.2,
    max_angle_radians = math.rad(1.),
  },
  pose_extrapolator = {
    pose_queue_duration_s = 0.5,
    use_imu_yaw_rate = true,
    use_odometry = false,
    max_odometry_gap_s = 0.5,
  },
}
