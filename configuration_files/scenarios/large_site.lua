-- A 120 m x 70 m floor plate for scale benchmarks: facades with windows, a grid
-- of columns, two cores (stairs and lifts) with doors, a long partition, a slab
-- void with edge protection, stacks of material. The robot drives the
-- perimeter, the south half and the north half and the perimeter again: many
-- loop closures over about 33 minutes.

include "scenarios/scenario_defaults.lua"

scenario = SCENARIO
scenario.name = "large_site"
scenario.duration_s = 2000.
scenario.site.grid_cell_size = 2.

local sx, sy = 120., 70.
local function windows(length, step)
  local list = {}
  for offset = 2., length - 3.5, step do
    list[#list + 1] = WINDOW(offset, 1.5)
  end
  return list
end
local facade = { sun_exposure = 1., thickness = 0.3 }

scenario.site.walls = {
  WALL(0., 0., sx, 0., windows(sx, 6.), facade),
  WALL(sx, 0., sx, sy, windows(sy, 6.), facade),
  WALL(sx, sy, 0., sy, windows(sx, 6.), facade),
  WALL(0., sy, 0., 0., windows(sy, 6.), facade),
  -- A partition along y = 45 from x 20 to 50, with two doors.
  WALL(20., 45., 50., 45., { DOOR(8., 1.2), DOOR(20., 1.2) },
       { pour_offset_hours = -24. }),
}
-- Two 6 m x 6 m cores, each with a door facing the aisle at y = 35.
local function core(x0, y0, door_side_y, pour_offset)
  local x1, y1 = x0 + 6., y0 + 6.
  local extra = { pour_offset_hours = pour_offset, thickness = 0.3 }
  local south_openings = (door_side_y == y0) and { DOOR(2.5, 1.0) } or {}
  local north_openings = (door_side_y == y1) and { DOOR(2.5, 1.0) } or {}
  return {
    WALL(x0, y0, x1, y0, south_openings, extra),
    WALL(x1, y0, x1, y1, {}, extra),
    WALL(x1, y1, x0, y1, north_openings, extra),
    WALL(x0, y1, x0, y0, {}, extra),
  }
end
APPEND(scenario.site.walls, core(60., 40., 40., -8.))
APPEND(scenario.site.walls, core(86., 24., 30., -16.))

scenario.site.columns = {}
for x = 12., 108., 12. do
  for _, y in ipairs({ 12., 24., 46., 58. }) do
    local inside_core = (x >= 59. and x <= 67. and y >= 39. and y <= 47.) or
                        (x >= 85. and x <= 93. and y >= 23. and y <= 31.) or
                        (math.abs(y - 45.) < 1.5 and x >= 20. and x <= 50.)
    if not inside_core then
      scenario.site.columns[#scenario.site.columns + 1] =
          COLUMN(x, y, 0.5, (x % 24. == 0.) and -12. or 0.)
    end
  end
end

scenario.site.obstacles = {
  HANDRAIL(30., 20., 40., 20.), HANDRAIL(30., 20., 30., 27.),
  HANDRAIL(40., 20., 40., 27.), HANDRAIL(30., 27., 40., 27.),
  PALLET(70., 7., 74., 7.), PALLET(100., 50., 100., 54.),
}

scenario.temperature.patches = {
  { center = { x = 50., y = 0.2, z = 1.5 }, radius = 1.0, amplitude = 4. },
  { center = { x = 63., y = 40., z = 1.0 }, radius = 0.7, amplitude = -3. },
  { center = { x = 119.8, y = 20., z = 1.2 }, radius = 1.2, amplitude = 3. },
}

-- Perimeter, then a figure eight through the middle aisle (y = 35), then the
-- perimeter again; every turn is 90 degrees.
scenario.trajectory.waypoints = {
  P(4., 4.), P(116., 4.), P(116., 66.), P(4., 66.), P(4., 4.),
  P(116., 4.), P(116., 35.), P(4., 35.), P(4., 66.), P(116., 66.),
  P(116., 35.), P(4., 35.), P(4., 4.),
  P(116., 4.), P(116., 66.), P(4., 66.), P(4., 4.),
}
scenario.trajectory.corner_radius = 1.5

return scenario
