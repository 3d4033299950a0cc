-- The built-in corridor seen by a camera mounted higher and off-centre,
-- turned 25 degrees towards the left wall and 10 degrees down
-- (corridor_mount_robot.lua states the same mounting).
include "scenarios/corridor.lua"
scenario.name = "corridor_mount"
scenario.thermal_camera.laser_from_camera = {
  translation = { x = 0.12, y = 0.04, z = 0.25 },
  rotation = { x = -0.646075, y = 0.411595, z = -0.345370, w = 0.542122 },
}
return scenario
