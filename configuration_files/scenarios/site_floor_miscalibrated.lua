-- site_floor with a camera whose robot file states the wrong mounting and
-- whose stamps lag the exposures (issue 27, item 4): the true mounting is the
-- stated laser_from_camera (sim_robot.lua's) turned by 2 degrees about each
-- of the laser's axes and moved by 5 cm along each, and every image is stamped
-- 40 ms after its exposure. The camera is otherwise ideal. The site, the
-- robot's path and the truth are site_floor's.

include "scenarios/site_floor.lua"

scenario.name = "site_floor_miscalibrated"
scenario.thermal_camera.realism = CAMERA_REALISM
local realism = scenario.thermal_camera.realism
realism.mounting_error_degrees = { x = 2., y = -2., z = 2. }
realism.mounting_error_translation = { x = 0.05, y = -0.05, z = 0.05 }
realism.time_offset_s = 0.04

return scenario
