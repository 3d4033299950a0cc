-- A robot with a Hokuyo URG laser in a ROS bag (sensor_msgs/LaserScan on /scan,
-- about 240 degrees, up to ~5.6 m), no IMU, no odometry: the public
-- laser_scan_matcher demo bag.

include "sensors.lua"
include "sources.lua"
include "trajectory_builder_2d.lua"
include "pose_graph.lua"
include "thermal.lua"
include "map_output.lua"

options = {
  robot_name = "hokuyo_bag",
  sensors = SENSORS,
  source = SOURCE,
  trajectory_builder = TRAJECTORY_BUILDER_2D,
  pose_graph = POSE_GRAPH,
  thermal = THERMAL,
  map_output = MAP_OUTPUT,
}

options.source.type = "rosbag"
options.sensors.laser.topic = "/scan"
options.sensors.laser.min_range = 0.02
options.sensors.laser.max_range = 5.6
options.sensors.imu.topic = ""
options.sensors.odometry.topic = ""
options.trajectory_builder.imu_gravity.use_imu = false
options.trajectory_builder.pose_extrapolator.use_imu_yaw_rate = false
-- No thermal camera.
options.thermal.enabled = false

return options
