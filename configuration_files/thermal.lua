-- Defaults of the thermal plugin (proto thermal_slam.proto.ThermalOptions).
-- A robot file includes this, sets `thermal = THERMAL` and may override keys;
-- robots without a thermal camera set THERMAL.enabled = false.

THERMAL = {
  enabled = true,
  -- Clouds are made on a thread of their own (0: on the feeding thread).
  num_cloud_threads = 1,
  extrusion = {
    -- Wall columns every 5 cm from the floor to the ceiling.
    vertical_spacing = 0.05,
    floor_ceiling_margin = 0.05,
    min_range = 0.3,
    max_range = 14.,
  },
  projection = {
    -- Half the period of an 8.7 Hz camera, plus slack.
    max_image_time_offset_s = 0.1,
    -- ~10 % of the walls site_floor's camera sees are seen only from 10-14 m.
    -- Out there the laser plane meets the undulating floor, and those hits
    -- become walls in free air unless map.drop_points_in_free_space removes
    -- them. Seed 1, with that test: 10 m 82.67 % of what the camera saw
    -- covered, 0.66 % of points off surface; 12 m 90.01 / 0.66 %; 14 m
    -- 92.26 / 0.66 % (seed 2: 91.13 / 0.69 %). Without it, 12 m: 90.02 /
    -- 5.26 %.
    max_viewing_range = 14.,
    max_incidence_angle = math.rad(75.),
    border_pixels = 1.,
    occlusion_splat_size = 0.08,
    occlusion_depth_tolerance = 0.15,
    occlusion_relative_depth_tolerance = 0.03,
    normal_estimation_half_window = 3,
    normal_estimation_radius = 0.15,
    -- Simulated concrete varies by < 0.3 degC per 5 cm (texture, patches);
    -- rail 14, pallet 15, ceiling 16, floor 17, glass 12 degC differ by more.
    column_continuity = {
      enabled = true,
      max_step = 0.6,
      max_gradient = 5.,
      min_resume_points = 3,
    },
  },
  non_wall_filter = {
    enabled = true,
    max_temperature_stddev = 1.0,
    min_viewpoint_baseline = 0.5,
    max_inconsistent_fraction = 0.3,
    min_segment_length = 0.3,
    segment_connection_distance = 0.15,
  },
  map = {
    voxel_size = 0.05,
    reference_range = 4.,
    -- A voxel seen by one or two nodes only is mostly an extruded floor hit
    -- (the laser plane meets an undulating floor 8-12 m ahead, a different
    -- spot from every node); walls are seen by tens of nodes. site_floor
    -- seed 1: points off every real surface 7.45 % -> 0.69 %, coverage of
    -- what the camera saw 83.96 % -> 82.65 %.
    min_views = 3,
    -- The laser saw through the spot: not a wall (an extruded floor hit).
    drop_points_in_free_space = true,
  },
  residuals = {
    -- Final optimisation only: in every periodic one too they cost ~12 s of
    -- CPU on site_floor (solving 2.1 -> 13.9 s) for no gain (ATE RMSE, only
    -- final / both, seeds 1-4: 0.0082/0.0081, 0.0119/0.0119, 0.0103/0.0103,
    -- 0.0068/0.0072 m).
    use_in_periodic_optimization = false,
    use_in_final_optimization = true,
    max_node_distance = 4.,
    min_node_index_separation = 3,
    max_pairs_per_node = 4,
    -- The solver's time grows with the correspondences; 20 per pair give the
    -- same ATE as 60 on site_floor (seed 1: 0.0167 vs 0.0173 m) for ~20 s
    -- less CPU and ~120 MB less memory.
    max_correspondences_per_pair = 20,
    min_correspondences = 10,
    -- 1 degC counts like 0.1 m when pairing points.
    temperature_scale = 0.1,
    max_correspondence_distance = 0.5,
    normal_weight = 10.,
    tangential_weight = 2.,
    -- With loop closures at min_score 0.7 (sim_robot.lua) a weight of 1 made
    -- site_floor worse: ATE RMSE with the residuals / without them, seeds 1-4,
    -- 0.0084/0.0085, 0.0151/0.0115, 0.0105/0.0106, 0.0079/0.0068 m (+12 % on
    -- average); at 0.1: 0.0081, 0.0119, 0.0103, 0.0072 m (+0.3 %). The
    -- temperature term moved seed 2 (0 gives 0.0117), the geometric ones
    -- seed 4 (0.0072 without the temperature term too).
    temperature_weight = 0.1,
    huber_scale = 1.,
    gradient_neighbours = 8,
    -- Periodic optimisations keep a pair's correspondences while it moves
    -- less than 2 cm / 0.2 degrees (2 cm at 6 m); the final one searches anew.
    correspondence_reuse_max_translation = 0.02,
    correspondence_reuse_max_rotation = math.rad(0.2),
    -- The final optimisation's search runs while nothing else does.
    num_search_threads = 2,
    -- The 10-14 m views are there for the map's coverage: in the pairs they
    -- made site_floor seed 4 worse (ATE RMSE 0.0068 -> 0.0076 m).
    max_point_range = 10.,
    -- Nodes whose scans fixed nothing along a corridor are paired with the
    -- next node, searched for along it: off here, on in sim_robot.lua (proto
    -- ThermalResidualOptions.unconstrained_search_window, README
    -- "Corridors").
    unconstrained_search_window = 0.,
    unconstrained_search_step = 0.1,
    unconstrained_search_points = 1000,
    unconstrained_search_radius = 0.15,
  },
  output = {
    colour_scale_min = 10.,
    colour_scale_max = 40.,
    elevation_resolution = 0.05,
    top_view_resolution = 0.05,
    min_wall_length = 1.5,
    wall_line_tolerance = 0.15,
  },
}
