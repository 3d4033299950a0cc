-- Shared defaults of the simulated sites (proto thermal_slam.proto.SimulationOptions)
-- and helpers to describe a site. A scenario includes this file, fills
-- SCENARIO.site and SCENARIO.trajectory, and ends with `return scenario`.
-- The sensor models match configuration_files/sim_robot.lua: laser 0.40 m above
-- the floor, ceiling 3.00 m, camera 0.05 m ahead of and 0.10 m above the laser.

-- A point in the floor plane.
function P(x, y)
  return { x = x, y = y }
end

-- Openings, placed by the distance of their near edge from the wall's start.
function DOOR(offset, width)
  return { kind = "DOOR", offset = offset, width = width or 0.9,
           sill_height = 0., head_height = 2.1 }
end
function WINDOW(offset, width, sill_height, head_height)
  return { kind = "WINDOW", offset = offset, width = width or 1.5,
           sill_height = sill_height or 0.9, head_height = head_height or 2.2 }
end

-- A concrete wall from (x0, y0) to (x1, y1); 'extra' may set thickness,
-- height, pour_offset_hours, sun_exposure and name.
function WALL(x0, y0, x1, y1, openings, extra)
  extra = extra or {}
  return {
    name = extra.name or string.format("wall_%g_%g_%g_%g", x0, y0, x1, y1),
    from = P(x0, y0),
    to = P(x1, y1),
    thickness = extra.thickness or 0.25,
    height = extra.height or 3.0,
    openings = openings or {},
    pour_offset_hours = extra.pour_offset_hours or 0.,
    sun_exposure = extra.sun_exposure or 0.,
  }
end

function COLUMN(x, y, size, pour_offset_hours)
  return { center = P(x, y), size_x = size or 0.4, size_y = size or 0.4,
           yaw_degrees = 0., height = 3.0,
           pour_offset_hours = pour_offset_hours or 0. }
end

-- A steel edge-protection rail: its toe board and mid rail form a band that a
-- laser 0.40 m above the floor hits, open above (the camera sees through it).
function HANDRAIL(x0, y0, x1, y1)
  return { name = string.format("handrail_%g_%g", x0, y0),
           from = P(x0, y0), to = P(x1, y1), thickness = 0.05,
           bottom_height = 0.15, top_height = 0.65, temperature = 14. }
end

-- A stack of material on the floor.
function PALLET(x0, y0, x1, y1)
  return { name = string.format("pallet_%g_%g", x0, y0),
           from = P(x0, y0), to = P(x1, y1), thickness = 1.0,
           bottom_height = 0., top_height = 0.8, temperature = 15. }
end

-- Appends the elements of list 'b' to list 'a'.
function APPEND(a, b)
  for _, v in ipairs(b) do a[#a + 1] = v end
  return a
end

-- The errors of a real thermal camera (proto SimCameraRealismOptions), here
-- all neutral. Not part of SCENARIO: the camera is ideal unless a scenario sets
--   scenario.thermal_camera.realism = CAMERA_REALISM
-- and changes the values it wants (see site_floor_real_camera.lua).
CAMERA_REALISM = {
  offset_celsius = 0.,            -- degC added to every reading
  gain = 1.,                      -- reading = gain * apparent degC + ...
  drift_celsius_per_10_min = 0.,  -- degC per 600 s of run time
  flat_field_interval_s = 0.,     -- s between flat-field steps (0: none)
  flat_field_max_step_celsius = 0.,  -- each step uniform in +- this (degC)
  vignetting_corner_celsius = 0.,    -- degC at the corners, ~ r^2
  -- 1: black bodies (no reflection).
  emissivity = { concrete = 1., glass = 1., obstacle = 1., floor = 1.,
                 ceiling = 1. },
  reflected_temperature_celsius = 20.,  -- degC of the reflected surroundings
  time_offset_s = 0.,                   -- stamp minus exposure (s)
  -- The true mounting minus the stated laser_from_camera (m; roll, pitch,
  -- yaw in degrees).
  mounting_error_translation = { x = 0., y = 0., z = 0. },
  mounting_error_degrees = { x = 0., y = 0., z = 0. },
}

SCENARIO = {
  name = "unnamed",
  -- 2026-06-01T08:00:00Z, the moment the site's concrete was poured.
  start_time_unix_s = 1780300800.,
  hours_since_pour = 24.,
  duration_s = 300.,
  site = {
    walls = {},
    columns = {},
    obstacles = {},
    floor = {
      height = 0.,
      -- Slopes of about 2 degrees: the laser plane tilts with the robot.
      undulations = {
        { amplitude = 0.10, wavelength = 22., direction_degrees = 20.,
          phase_degrees = 0. },
        { amplitude = 0.06, wavelength = 13., direction_degrees = 110.,
          phase_degrees = 40. },
      },
    },
    ceiling = { present = true, height = 3.0 },
    grid_cell_size = 1.0,
  },
  trajectory = {
    waypoints = {},
    corner_radius = 1.0,
    min_speed = 0.3,
    max_speed = 0.6,
    max_lateral_acceleration = 0.15,
    max_acceleration = 0.3,
    initial_standstill_s = 2.0,
    -- Start at this waypoint (0-based) and drive the rest of the path.
    start_waypoint = 0,
  },
  -- A Hokuyo UTM-30LX class scanner at 20 Hz.
  laser = {
    frame_id = "laser",
    num_beams = 1081,
    angle_min_degrees = -135.,
    angle_max_degrees = 135.,
    rate_hz = 20.,
    min_range = 0.1,
    max_range = 30.,
    range_noise_stddev = 0.01,
    dropout_probability = 0.002,
    glass_return_probability = 0.1,
    height_above_floor = 0.40,
  },
  -- A consumer MEMS IMU in the laser frame, without an orientation estimate.
  imu = {
    frame_id = "laser",
    rate_hz = 200.,
    accelerometer_noise_stddev = 0.04,
    gyroscope_noise_stddev = 0.003,
    accelerometer_bias_stddev = 0.05,
    gyroscope_bias_stddev = 0.002,
    laser_from_imu = {
      translation = { x = 0., y = 0., z = 0. },
      rotation = { x = 0., y = 0., z = 0., w = 1. },
    },
  },
  -- A FLIR Lepton 3.5: 160 x 120, 57 degrees horizontal, 8.7 Hz, NETD 50 mK,
  -- radiometric TLinear output (16UC1 centikelvin).
  thermal_camera = {
    frame_id = "thermal_camera_optical",
    width = 160,
    height = 120,
    horizontal_fov_degrees = 57.,
    distortion_coefficients = { -0.08, 0.012, 0.0005, -0.0003, 0. },
    rate_hz = 8.7,
    netd_kelvin = 0.05,
    -- Optical z = laser x, optical x = -laser y, optical y = -laser z.
    laser_from_camera = {
      translation = { x = 0.05, y = 0., z = 0.10 },
      rotation = { x = -0.5, y = 0.5, z = -0.5, w = 0.5 },
    },
    sky_temperature = -20.,
    min_pixels_for_seen_face = 20,
  },
  temperature = {
    ambient = 15.,
    sun_azimuth_degrees = -60.,
    sun_gain = 4.,
    hydration_peak_rise = 18.,
    hydration_peak_hours = 20.,
    glass = 12.,
    floor = 17.,
    ceiling = 16.,
    window_frame_width = 0.08,
    window_frame_excess = 5.,
    texture_amplitude = 1.0,
    texture_cell_size = 0.6,
    patches = {},
  },
  topics = {
    laser = "/scan",
    imu = "/imu",
    thermal_image = "/thermal/image_raw",
    thermal_camera_info = "/thermal/camera_info",
  },
  ground_truth_rate_hz = 200.,
  wall_truth_spacing = 0.05,
}
