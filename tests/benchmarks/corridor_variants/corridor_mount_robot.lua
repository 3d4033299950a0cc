-- sim_robot.lua with corridor_mount.lua's camera mounting.
include "sim_robot.lua"
options.sensors.thermal_camera.laser_from_camera = {
  translation = { x = 0.12, y = 0.04, z = 0.25 },
  rotation = { x = -0.646075, y = 0.411595, z = -0.345370, w = 0.542122 },
}
return options
