-- Defaults of the curing monitor (proto thermal_slam.proto.MonitorOptions),
-- read by `thermal_slam monitor add|status|report`. A site's own file may
-- include this one, set `monitor = MONITOR`, override keys and `return monitor`.

include "curing.lua"

MONITOR = {
  registration = {
    -- Global search over the whole site at 10 cm, every yaw.
    coarse_resolution = 0.10,
    coarse_voxel_size = 0.20,
    coarse_blur_cells = 2,
    coarse_branch_and_bound_depth = 7,
    coarse_min_score = 0.35,
    -- ICP on 5 cm thinned points, the correspondence distance shrinking from
    -- 0.5 to 0.1 m over its rounds.
    icp_voxel_size = 0.05,
    icp_max_correspondence_distances = { 0.5, 0.25, 0.10 },
    huber_scale = 0.03,
    icp_max_iterations = 30,
    icp_convergence_translation = 1e-4,
    icp_convergence_rotation_degrees = 1e-3,
    max_normal_angle_degrees = 45.,
    inlier_distance = 0.10,
    min_fitness = 0.5,
    max_rms = 0.06,
    -- One straight wall (a corridor, a facade) cannot fix the position.
    min_constraint = 0.05,
  },
  measurement_grid = {
    detection_voxel_size = 0.05,
    angle_bin_degrees = 3.,
    offset_bin = 0.05,
    line_inlier_distance = 0.06,
    max_normal_angle_degrees = 20.,
    max_gap = 0.5,
    min_wall_length = 0.8,
    min_wall_points = 12,
    -- The measurement points: every 10 cm along each wall and up.
    spacing = 0.10,
    coverage_distance = 0.10,
    coverage_margin = 0.20,
    -- Handrails (0.15 to 0.65 m) and pallets are not walls.
    min_wall_height = 1.0,
  },
  sampling = {
    radius = 0.08,
    max_normal_angle_degrees = 45.,
    min_views = 1,
    max_standard_deviation = 3.,
    reference_standard_deviation = 0.5,
    min_points = 1,
  },
  curing = CURING,
}

monitor = MONITOR
return monitor
