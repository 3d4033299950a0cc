-- Defaults of 2D submaps and scan matchers, shared by local SLAM
-- (trajectory_builder_2d.lua) and global SLAM (pose_graph.lua).

SUBMAPS_2D = {
  num_range_data = 90,
  resolution = 0.05,
  initial_size_in_cells = 100,
  -- At 0.05 m the largest grid is then 6400 cells (320 m, 82 MB) a side.
  max_grid_side_length = 500.,
  -- 0: submaps are bounded by num_range_data alone (Cartographer).
  max_travel_distance = 0.,
  range_data_inserter = {
    hit_probability = 0.55,
    miss_probability = 0.49,
    insert_free_space = true,
    -- 0: a beam is free space all along (a level laser).
    free_space_max_height_offset = 0.,
    -- Consecutive returns on one surface up to this far apart (m) mark the cells
    -- between them: a young submap's dotted far walls then hold no scan back.
    max_surface_gap = 0.3,
  },
}

-- proto thermal_slam.proto.CeresScanMatcherOptions2D
CERES_SCAN_MATCHER_2D = {
  occupied_space_weight = 1.,
  translation_weight = 10.,
  rotation_weight = 40.,
  ceres_solver_options = {
    use_nonmonotonic_steps = false,
    max_num_iterations = 20,
    num_threads = 1,
  },
}

-- proto thermal_slam.proto.RealTimeCorrelativeScanMatcherOptions2D
REAL_TIME_CORRELATIVE_SCAN_MATCHER_2D = {
  linear_search_window = 0.1,
  angular_search_window = math.rad(20.),
  -- A gyro or odometry predicts the heading between scans to well under a
  -- degree: search only this far around it.
  sensed_heading_angular_search_window = math.rad(2.),
  translation_delta_cost_weight = 1e-1,
  rotation_delta_cost_weight = 1e-1,
}

-- proto thermal_slam.proto.FastCorrelativeScanMatcherOptions2D
-- Loop closures search 1 m and 5 degrees around the estimate: local SLAM drifts
-- by centimetres between revisits, and wider windows find the wrong bay of a
-- building whose bays, columns or windows repeat. Global relocalisation
-- searches whole submaps and does not use the window.
FAST_CORRELATIVE_SCAN_MATCHER_2D = {
  linear_search_window = 1.,
  angular_search_window = math.rad(5.),
  branch_and_bound_depth = 7,
}
