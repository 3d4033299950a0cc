-- The built-in corridor driven twice as fast (up to 1.2 m/s): 14 cm between
-- thermal frames.
include "scenarios/corridor.lua"
scenario.name = "corridor_fast"
scenario.trajectory.min_speed = 0.6
scenario.trajectory.max_speed = 1.2
scenario.trajectory.max_acceleration = 0.5
return scenario
