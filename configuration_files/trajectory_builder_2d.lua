-- Defaults of local SLAM (proto thermal_slam.proto.TrajectoryBuilderOptions).
-- Tuned to the sensor, not to the place: robot files override sensor-related keys.

include "mapping_2d.lua"

TRAJECTORY_BUILDER_2D = {
  submaps = SUBMAPS_2D,
  imu_gravity = {
    use_imu = true,
    max_imu_time_offset_s = 0.05,
    -- A consumer MEMS accelerometer tilts "up" by up to ~2 degrees while the
    -- robot accelerates or turns; fusing the gyro over this time (s) keeps the
    -- gravity direction to a fraction of a degree.
    orientation_filter_time_constant_s = 2.,
    -- Returns this low above the floor under the robot may be the floor: the
    -- relief (m), plus the tilt error of a consumer IMU while driving (m per m
    -- of range, 0.01 ~ 0.6 degrees). Matched only on a structure seen higher.
    floor_margin = 0.10,
    floor_margin_per_meter = 0.01,
    ceiling_margin = 0.10,
    buffer_duration_s = 1.,
  },
  use_per_beam_motion_compensation = true,
  voxel_filter_size = 0.025,
  adaptive_voxel_filter = {
    max_length = 0.5,
    -- At least 200 points, and 0.555 per beam of the scanner (Cartographer's
    -- 200 of a 361-beam SICK): a denser scanner keeps a denser matching cloud.
    min_num_points = 200,
    min_num_points_per_beam = 0.555,
    max_range = 50.,
  },
  min_num_points = 20,
  -- Without wheel odometry the prediction is a constant-velocity guess: search
  -- around it (laser-only robots fail without it on MIT CSAIL).
  use_online_correlative_scan_matching = true,
  real_time_correlative_scan_matcher = REAL_TIME_CORRELATIVE_SCAN_MATCHER_2D,
  -- Light regularisation: the constant-velocity prediction and the cell-quantised
  -- correlative result are weak guesses, let the grid decide.
  ceres_scan_matcher = {
    occupied_space_weight = CERES_SCAN_MATCHER_2D.occupied_space_weight,
    translation_weight = 0.1,
    rotation_weight = 0.1,
    ceres_solver_options = CERES_SCAN_MATCHER_2D.ceres_solver_options,
  },
  -- Keep the constant-velocity prediction along directions the scan does not
  -- constrain: a corridor or a lone facade says nothing along itself
  -- (docs/method.md, "Uneven floors").
  prediction_fusion = {
    enabled = true,
    prediction_information = 1.,
    hessian_step = 0.025,
    degenerate_curvature = 8.,
    -- Off: nodes are never marked unconstrained (superseded by thermal
    -- odometry; docs/design_notes.md, "Options that are off and why").
    unconstrained_run_s = 0.,
    unconstrained_run_gap_s = 0.,
  },
  -- Wide search against the last scans when the match fits them poorly (off:
  -- for logs whose scans are far apart, see carmen_flaser.lua).
  scan_to_scans_matcher = {
    num_reference_scans = 0,
    resolution = 0.05,
    likelihood_sigma = 0.1,
    linear_search_window = 2.,
    angular_search_window = math.rad(90.),
    linear_search_step = 0.1,
    angular_search_step = math.rad(1.),
    num_refined_candidates = 30,
    min_refinement_step = 0.005,
    trigger_score = 0.8,
    min_score_gain = 0.05,
    min_search_score = 0.,
    num_fallback_reference_scans = 0,
    max_range = 50.,
    translation_delta_cost_weight = 0.,
    rotation_delta_cost_weight = 0.,
    max_rematch_score_loss = 1.,
    -- 0: every point counts the same; > 0: each weighs min(range, this).
    point_weight_max_range = 0.,
  },
  motion_filter = {
    max_time_seconds = 5.,
    max_distance_meters = 0.2,
    max_angle_radians = math.rad(1.),
  },
  -- Ignore returns that move with the robot (a tilted laser plane meeting the
  -- floor ahead, or a low rail up to where the plane leaves it): a point
  -- counts where a node at least min_baseline away hit the same cell. Only
  -- with a known sensors.laser_height_above_floor; matched, all inserted.
  static_return_filter = {
    enabled = true,
    use_for_matching = true,
    use_for_insertion = false,
    match_radius = 0.10,
    min_baseline = 0.5,
    min_confirming_nodes = 1,
    max_history_travel = 5.,
    max_history_nodes = 200,
  },
  pose_extrapolator = {
    pose_queue_duration_s = 0.5,
    use_imu_yaw_rate = true,
    use_odometry = false,
    max_odometry_gap_s = 0.5,
    -- Longer gaps between scans (pauses, clock jumps) are not bridged by the
    -- velocity: the scan is predicted at the last pose.
    max_extrapolation_s = 10.,
  },
}
