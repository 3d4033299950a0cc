-- Shared defaults of the sensor sources (proto thermal_slam.proto.SensorSourceOptions).

SOURCE = {
  type = "rosbag",
  rosbag = {
    ignore_unknown_topics = true,
  },
  carmen = {
    laser_message = "FLASER",
    order_by_line = true,
  },
}
