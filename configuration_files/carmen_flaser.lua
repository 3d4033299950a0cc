-- A robot logged in CARMEN format with a front laser (FLASER lines): the public
-- 2D datasets (MIT CSAIL, the Radish logs). SICK LMS class: 180 degrees, ranges
-- up to 80 m (the logs mark "no return" with their maximum range). Laser only:
-- odometry ignored, no IMU (scans are level).

include "sensors.lua"
include "sources.lua"
include "trajectory_builder_2d.lua"
include "pose_graph.lua"
include "thermal.lua"
include "map_output.lua"

options = {
  robot_name = "carmen_flaser",
  sensors = SENSORS,
  source = SOURCE,
  trajectory_builder = TRAJECTORY_BUILDER_2D,
  pose_graph = POSE_GRAPH,
  thermal = THERMAL,
  map_output = MAP_OUTPUT,
}

options.source.type = "carmen"
options.source.carmen.laser_message = "FLASER"
options.sensors.laser.topic = "FLASER"
options.sensors.laser.min_range = 0.05
-- Beams at or beyond this are "no return" and dropped.
options.sensors.laser.max_range = 50.
-- A SICK LMS 2xx in its 32 m millimetre mode (orebro) writes its error codes
-- 0x7FF7-0x7FFF as ranges: 32.759 (beyond its range), 32.762, 32.763 (weak
-- signal), 32.765 (overflow), 32.766 (dazzled), 32.767 (no echo). Kept, they
-- were 2 % of orebro's beams, walls on a 32.76 m circle around the robot. In
-- the 80 m centimetre mode of the other logs the codes lie beyond max_range,
-- and no real reading is within the tolerance of these.
options.sensors.laser.no_return_codes = {
  32.759, 32.762, 32.763, 32.765, 32.766, 32.767 }
options.sensors.imu.topic = ""
options.sensors.odometry.topic = ""
options.trajectory_builder.imu_gravity.use_imu = false
options.trajectory_builder.pose_extrapolator.use_imu_yaw_rate = false
-- No thermal camera.
options.thermal.enabled = false

-- SLAM settings for these logs beyond the defaults (issue 25 is to make the
-- defaults serve them, or derive them from the data). Each says why; the
-- measurements are in the closing notes of the sessions that set them.

-- Featureless corridors with a SICK LMS (0.5-1 degree beams, the end wall
-- 8-10 m ahead): the few far end-wall hits stay near 0.5 with Cartographer's
-- hit and miss probabilities and the correlative search picks the cell behind
-- the prediction scan after scan; stronger hits and a delta cost that prefers
-- the prediction by ~1 % per cell keep the motion.
options.trajectory_builder.submaps.range_data_inserter.hit_probability = 0.62
options.trajectory_builder.submaps.range_data_inserter.miss_probability = 0.48
options.trajectory_builder.real_time_correlative_scan_matcher.translation_delta_cost_weight = 3.
-- Robots that turn in place 30-60 degrees a scan among clutter: the submap,
-- which holds the turn, can tell the true heading if local SLAM's search
-- reaches that far.
options.trajectory_builder.real_time_correlative_scan_matcher.angular_search_window = math.rad(40.)
-- The Radish logs were subsampled to about 1 m and up to 80 degrees between
-- scans, seconds apart: a 0.1 m window around a constant-velocity guess
-- cannot follow. Where a match fits the last 3 nodes' scans poorly, search
-- +-2 m / +-90 degrees against them, with a weak turn weight so that a
-- corridor is not matched 90 degrees turned (docs/method.md, "Scans far
-- apart: the scan-to-scans matcher").
options.trajectory_builder.scan_to_scans_matcher.num_reference_scans = 3
options.trajectory_builder.scan_to_scans_matcher.rotation_delta_cost_weight = 0.05
-- The search's pose seeds a new match on the submap; where the submap holds an
-- earlier wrong step that match can pull a good pose off: keep the search's
-- pose when the new match scores more than 0.1 below it on the last scans.
options.trajectory_builder.scan_to_scans_matcher.max_rematch_score_loss = 0.1
-- Outdoors a scan can overlap the last scans hardly at all, and the search's
-- best is noise: below 0.2 it is not used, and before such a scan is given up
-- the search runs again against the last 8 scans.
options.trajectory_builder.scan_to_scans_matcher.min_search_score = 0.2
options.trajectory_builder.scan_to_scans_matcher.num_fallback_reference_scans = 8
-- Without an IMU or odometry, over scans up to 1 m and 80 degrees apart, the
-- constant-velocity guess is no measurement to keep where a scan is degenerate.
options.trajectory_builder.prediction_fusion.enabled = false
-- 1-degree beams: at 10 m consecutive returns are 0.17 m apart, so a 0.3 m gap
-- is as often between two objects as along one surface; no joining.
options.trajectory_builder.submaps.range_data_inserter.max_surface_gap = 0.
-- Submaps of at most 30 m of path: with scans ~1 m apart, 90 scans put 90 m
-- of path into the newer half of a submap before the older one finished, and
-- loop closure found almost nothing to close against.
options.trajectory_builder.submaps.max_travel_distance = 30.

-- Loop closures: a higher min_score prunes the branch-and-bound earlier and
-- rejects ambiguous corridor matches; wider Huber knees (0.67 m, 6.9 degrees
-- with the loop closure weights) let the closures pull the accumulated drift
-- back; the search window covers local SLAM's drift between revisits (~1.5 m,
-- well under 10 degrees) with margin at about half the default's cost.
options.pose_graph.constraint_builder.min_score = 0.6
options.pose_graph.constraint_builder.sampling_ratio = 0.2
options.pose_graph.optimization.huber_scale = 10.
options.pose_graph.optimization.rotation_huber_scale = 300.
options.pose_graph.constraint_builder.fast_correlative_scan_matcher.linear_search_window = 5.
options.pose_graph.constraint_builder.fast_correlative_scan_matcher.angular_search_window = math.rad(20.)

return options
