-- The built-in corridor with half its texture amplitude in cells of 0.3 m
-- instead of 0.5 m, and no warm or cold patches.
include "scenarios/corridor.lua"
scenario.name = "corridor_weak"
scenario.temperature.texture_amplitude = 1.5
scenario.temperature.texture_cell_size = 0.3
scenario.temperature.patches = {}
return scenario
