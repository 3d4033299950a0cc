-- The built-in corridor with thermally flat walls: no texture, no warm or
-- cold patches, every section poured at the same time. Thermal odometry finds
-- nothing to register along it, and the run summary says so.

include "scenarios/corridor.lua"

scenario.name = "corridor_flat"
for _, wall in ipairs(scenario.site.walls) do
  wall.pour_offset_hours = 0.
end
scenario.temperature.texture_amplitude = 0.
scenario.temperature.patches = {}

return scenario
