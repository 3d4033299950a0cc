-- The robot of the built-in simulated construction site (thermal_slam simulate):
-- a 2D laser 0.40 m above the floor, a consumer IMU and a FLIR Lepton 3.5 class
-- thermal camera looking forward, in ROS bags.

include "sensors.lua"
include "sources.lua"
include "trajectory_builder_2d.lua"
include "pose_graph.lua"
include "thermal.lua"
include "map_output.lua"

options = {
  robot_name = "sim_robot",
  sensors = SENSORS,
  source = SOURCE,
  trajectory_builder = TRAJECTORY_BUILDER_2D,
  pose_graph = POSE_GRAPH,
  thermal = THERMAL,
  map_output = MAP_OUTPUT,
}

options.sensors.laser.topic = "/scan"
options.sensors.laser.min_range = 0.1
options.sensors.laser.max_range = 30.
options.sensors.imu.topic = "/imu"
options.sensors.thermal_camera.image_topic = "/thermal/image_raw"
options.sensors.thermal_camera.camera_info_topic = "/thermal/camera_info"
-- Camera 0.10 m above the laser, looking along the laser's x axis: optical z = laser x,
-- optical x = -laser y, optical y = -laser z.
options.sensors.thermal_camera.laser_from_camera = {
  translation = { x = 0.05, y = 0., z = 0.10 },
  rotation = { x = -0.5, y = 0.5, z = -0.5, w = 0.5 },
}
-- The simulator's surfaces are black bodies unless a scenario sets their
-- emissivity (scenario thermal_camera.realism).
options.sensors.thermal_camera.encoding.emissivity = 1.
options.sensors.laser_height_above_floor = 0.40
options.sensors.floor_to_ceiling_height = 3.00

return options
