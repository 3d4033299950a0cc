-- site_floor seen by a real camera (issue 27): a FLIR Lepton 3.5 class camera
-- whose readings are 3 degC high with a gain of 1.02, drift 0.5 degC per 10 min,
-- step by up to 0.3 degC at every flat-field correction (every 3 min), read
-- 0.5 degC high at the image corners, see concrete of emissivity 0.93 that
-- reflects surroundings at 15 degC, and stamp the images 40 ms after the
-- exposure. The site, the robot's path and the truth are site_floor's.

include "scenarios/site_floor.lua"

scenario.name = "site_floor_real_camera"
scenario.thermal_camera.realism = CAMERA_REALISM
local realism = scenario.thermal_camera.realism
realism.offset_celsius = 3.
realism.gain = 1.02
realism.drift_celsius_per_10_min = 0.5
realism.flat_field_interval_s = 180.
realism.flat_field_max_step_celsius = 0.3
realism.vignetting_corner_celsius = 0.5
realism.emissivity.concrete = 0.93
realism.reflected_temperature_celsius = 15.
realism.time_offset_s = 0.04

return scenario
