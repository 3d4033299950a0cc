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
    -- Part of the walls a site's camera sees are seen only from 10-14 m; the
    -- floor hits out there are removed by map.drop_points_in_free_space.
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
    -- (the laser plane meets an undulating floor ahead, a different spot from
    -- every node); walls are seen by tens of nodes.
    min_views = 3,
    -- The laser saw through the spot: not a wall (an extruded floor hit).
    drop_points_in_free_space = true,
    -- Per-frame offsets from the overlaps (drift, flat-field steps).
    equalize_frame_offsets = true,
  },
  residuals = {
    -- Final optimisation only: in every periodic one too they cost several
    -- times the solving time for no gain in accuracy.
    use_in_periodic_optimization = false,
    use_in_final_optimization = true,
    max_node_distance = 4.,
    min_node_index_separation = 3,
    max_pairs_per_node = 4,
    -- The solver's time and memory grow with the correspondences; more than
    -- 20 per pair gave no more accuracy.
    max_correspondences_per_pair = 20,
    min_correspondences = 10,
    -- 1 degC counts like 0.1 m when pairing points.
    temperature_scale = 0.1,
    max_correspondence_distance = 0.5,
    normal_weight = 10.,
    tangential_weight = 2.,
    -- With good loop closures the temperature term adds little to the
    -- geometry; at a weight of 1 it pulled poses away from it.
    temperature_weight = 0.1,
    huber_scale = 1.,
    gradient_neighbours = 8,
    -- Periodic optimisations keep a pair's correspondences while it moves
    -- less than 2 cm / 0.2 degrees (2 cm at 6 m); the final one searches anew.
    correspondence_reuse_max_translation = 0.02,
    correspondence_reuse_max_rotation = math.rad(0.2),
    -- The final optimisation's search runs while nothing else does.
    num_search_threads = 2,
    -- The 10-14 m views are there for the map's coverage, not for the pairs:
    -- far points carry the floor-hit and tilt errors.
    max_point_range = 10.,
    -- Nodes whose scans fixed nothing along a corridor are paired with the
    -- next node, searched for along it (proto
    -- ThermalResidualOptions.unconstrained_search_window): off, superseded by
    -- thermal odometry, and no robot file sets it (docs/design_notes.md,
    -- "Options that are off and why").
    unconstrained_search_window = 0.,
    unconstrained_search_step = 0.1,
    unconstrained_search_points = 1000,
    unconstrained_search_radius = 0.15,
  },
  -- Along the direction a corridor's laser match leaves open, each new frame
  -- is registered against the walls' texture seen so far (issue #26).
  odometry = {
    enabled = true,
    -- A Lepton-class pixel (~150 px focal length) spans 2 cm at 3 m and 4 cm
    -- at 6 m; a forward camera sees a corridor's side walls from 2-5 m.
    voxel_size = 0.02,
    max_range = 6.,
    -- About 4 million voxels: ~160 MB at most.
    max_voxels = 4000000,
    -- One frame period of motion-prediction error is a few millimetres; the
    -- search widens itself where it is more (accelerating out of a turn).
    search_half_width = 0.15,
    max_points = 3000,
    min_points = 200,
    max_shift_stddev = 0.01,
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
