-- Shared defaults of the sensor sources (proto thermal_slam.proto.SensorSourceOptions).

SOURCE = {
  type = "rosbag",
  rosbag = {
    ignore_unknown_topics = true,
    -- |norm - 1| of an IMU/odometry quaternion above this: orientation invalid.
    orientation_norm_tolerance = 0.01,
  },
  carmen = {
    laser_message = "FLASER",
    order_by_line = true,
    stamp_step_seconds = 0.001,
    max_stamp_jump_seconds = 60.,
  },
}
