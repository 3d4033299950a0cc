-- A 40 m x 25 m concrete floor under construction: an open hall with columns,
-- a handrail around a slab void and a pallet of material in the south, four
-- rooms in the north behind a wall with doors, windows in the facades. The
-- robot drives around the hall, back to its start (loop closure 1), through the
-- rooms and back around the hall to its start (loop closure 2). About 6 min.

include "scenarios/scenario_defaults.lua"

scenario = SCENARIO
scenario.name = "site_floor"
scenario.duration_s = 360.

local function windows(first, last, step)
  local list = {}
  for offset = first, last, step do list[#list + 1] = WINDOW(offset, 1.5) end
  return list
end

local facade = { sun_exposure = 1., thickness = 0.3 }
local partition = { pour_offset_hours = -12., thickness = 0.2 }
local north_windows = windows(2., 37., 5.)
-- A low window (sill 0.25 m) in the north facade: the laser meets its glass.
north_windows[4] = WINDOW(17., 1.5, 0.25, 2.2)

scenario.site.walls = {
  -- Facades.
  WALL(0., 0., 40., 0., windows(2., 37., 5.), facade),
  WALL(40., 0., 40., 25., { DOOR(6., 1.2) }, facade),
  WALL(40., 25., 0., 25., north_windows, facade),
  WALL(0., 25., 0., 0., { WINDOW(3., 1.5), WINDOW(17., 1.5) }, facade),
  -- The wall between the hall and the rooms, with a door into room 1 (x 4.5 to
  -- 5.5) and one out of room 4 (x 34.5 to 35.5).
  WALL(0., 15., 40., 15., { DOOR(4.5, 1.0), DOOR(34.5, 1.0) }, partition),
  -- Walls between the rooms, with doors at y 19.5 to 20.5.
  WALL(10., 15., 10., 25., { DOOR(4.5, 1.0) }, partition),
  WALL(20., 15., 20., 25., { DOOR(4.5, 1.0) }, partition),
  WALL(30., 15., 30., 25., { DOOR(4.5, 1.0) }, partition),
}

scenario.site.columns = {
  COLUMN(8., 7.5), COLUMN(16., 7.5, 0.4, -6.), COLUMN(24., 7.5),
  COLUMN(32., 7.5, 0.4, -6.),
}

scenario.site.obstacles = {
  -- Edge protection on three sides of a slab void (x 12 to 20, y 4.5 to 6).
  HANDRAIL(12., 4.5, 20., 4.5), HANDRAIL(12., 4.5, 12., 6.),
  HANDRAIL(20., 4.5, 20., 6.),
  PALLET(26., 10.3, 28., 10.3),
}

scenario.temperature.patches = {
  -- A warm patch (heating mat) on the south facade, a cold wet patch on the
  -- partition wall near room 2's door.
  { center = { x = 20., y = 0.2, z = 1.4 }, radius = 0.8, amplitude = 4. },
  { center = { x = 12., y = 15., z = 1.0 }, radius = 0.6, amplitude = -3. },
}

scenario.trajectory.waypoints = {
  -- Around the hall: east along the south facade, back west along the wall
  -- of the rooms.
  P(4., 2.5), P(36., 2.5), P(36., 12.5), P(4., 12.5), P(4., 2.5),
  -- Loop closure 1 at the start; then up into room 1 and east through rooms.
  P(2.5, 2.5), P(2.5, 12.5), P(5., 12.5), P(5., 20.), P(35., 20.),
  P(35., 12.5), P(36., 12.5), P(36., 2.5), P(4., 2.5),
  -- Loop closure 2 at the start.
}

return scenario
