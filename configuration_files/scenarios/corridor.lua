-- A 64 m straight corridor, 2.4 m wide, with plain walls (no openings): the
-- laser sees two parallel lines, so geometry alone cannot tell where along the
-- corridor the robot is. The walls carry a strong thermal texture (concrete
-- poured in sections at different times, warm and cold patches). The robot
-- drives down the corridor, turns and drives back.

include "scenarios/scenario_defaults.lua"

scenario = SCENARIO
scenario.name = "corridor"
scenario.duration_s = 240.

local length = 64.
local half_width = 1.2
scenario.site.walls = {}
-- Each side is poured in 8 m sections 6 h apart: a step of hydration heat
-- every 8 m along the corridor.
for i = 0, 7 do
  local x0, x1 = i * 8., (i + 1) * 8.
  APPEND(scenario.site.walls, {
    WALL(x0, -half_width, x1, -half_width, {},
         { pour_offset_hours = -6. * (i % 4), name = "south_" .. i }),
    WALL(x1, half_width, x0, half_width, {},
         { pour_offset_hours = -6. * ((i + 2) % 4), name = "north_" .. i }),
  })
end
APPEND(scenario.site.walls, {
  WALL(0., -half_width, 0., half_width, {}, { name = "west_end" }),
  WALL(length, half_width, length, -half_width, {}, { name = "east_end" }),
})

scenario.temperature.texture_amplitude = 3.
scenario.temperature.texture_cell_size = 0.5
scenario.temperature.patches = {}
for i = 0, 11 do
  local x = 3. + i * 5.
  local y = (i % 2 == 0) and -half_width or half_width
  scenario.temperature.patches[#scenario.temperature.patches + 1] = {
    center = { x = x, y = y, z = 0.6 + (i % 3) * 0.6 },
    radius = 0.5,
    amplitude = (i % 3 == 1) and -4. or 5.,
  }
end

-- Down the south lane, a U-turn of two quarter circles, back up the north lane.
scenario.trajectory.corner_radius = 0.6
scenario.trajectory.waypoints = {
  P(2., -0.6), P(62.5, -0.6), P(62.5, 0.6), P(2., 0.6),
}

return scenario
