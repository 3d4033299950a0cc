-- Defaults of global SLAM (proto thermal_slam.proto.PoseGraphOptions).

include "mapping_2d.lua"

-- A copy of a table, so that overriding a field here leaves local SLAM's
-- matcher defaults alone.
local function copy_table(t)
  local result = {}
  for key, value in pairs(t) do
    if type(value) == "table" then value = copy_table(value) end
    result[key] = value
  end
  return result
end

POSE_GRAPH = {
  optimize_every_n_nodes = 90,
  constraint_builder = {
    sampling_ratio = 0.3,
    max_constraint_distance = 15.,
    -- Only good matches: on a repetitive building a mediocre one is often
    -- the neighbouring bay.
    min_score = 0.7,
    global_localization_min_score = 0.6,
    -- Loop closure residuals count quadratically up to 5 cm and 0.5 degrees
    -- (optimization.huber_scale / translation weight, rotation_huber_scale /
    -- rotation weight), then linearly: one closure then bends one
    -- intra-submap relation by at most ~0.45 m and ~0.34 rad under the
    -- method's intra-submap weights (about as in Cartographer's 2D defaults).
    loop_closure_translation_weight = 15.,
    loop_closure_rotation_weight = 2500.,
    fast_correlative_scan_matcher = copy_table(FAST_CORRELATIVE_SCAN_MATCHER_2D),
    ceres_scan_matcher = copy_table(CERES_SCAN_MATCHER_2D),
    log_matches = false,
    -- Drop matches whose cost has no curvature along some direction (two
    -- parallel walls): they could slide along it.
    min_translation_curvature = 10.,
    curvature_step = 0.025,
  },
  optimization = {
    -- The method's weights (Lee, Cho, Myung): translation 5.0, rotation 400.0.
    translation_weight = 5.,
    rotation_weight = 400.,
    huber_scale = 0.75,
    rotation_huber_scale = 22.,
    -- 1: local SLAM's constraints keep their weight along directions its
    -- scans did not fix (superseded by thermal odometry; docs/design_notes.md,
    -- "Options that are off and why").
    unconstrained_direction_weight_scale = 1.,
    max_num_iterations = 50,
    num_threads = 1,
    -- Keep consecutive nodes where local SLAM put them: loop closures then move
    -- whole stretches instead of bending single nodes.
    local_slam_pose_translation_weight = 100.,
    local_slam_pose_rotation_weight = 4000.,
    function_tolerance = 1e-6,
    log_solver_summary = false,
  },
  max_num_final_iterations = 200,
  global_sampling_ratio = 0.003,
  global_constraint_search_after_n_seconds = 10.,
  num_background_threads = 1,
  -- Local SLAM runs ahead of global SLAM by up to this many nodes (0: global
  -- SLAM works inside AddNode); the result is the same.
  max_queued_nodes = 100,
}

-- Refinement of loop closures: trust the grid more than the branch-and-bound
-- estimate (which is only good to a cell and an angular step).
POSE_GRAPH.constraint_builder.ceres_scan_matcher.occupied_space_weight = 20.
POSE_GRAPH.constraint_builder.ceres_scan_matcher.translation_weight = 10.
POSE_GRAPH.constraint_builder.ceres_scan_matcher.rotation_weight = 1.
POSE_GRAPH.constraint_builder.ceres_scan_matcher.ceres_solver_options.use_nonmonotonic_steps = true
POSE_GRAPH.constraint_builder.ceres_scan_matcher.ceres_solver_options.max_num_iterations = 10
