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
-- No per-beam timing in CARMEN logs.
options.trajectory_builder.use_per_beam_motion_compensation = false
-- No thermal camera.
options.thermal.enabled = false

-- Local SLAM along featureless corridors (SICK LMS, 0.5-1 degree beams, walls
-- ~1 m away, the end wall 8-10 m ahead): with Cartographer's 0.55/0.49 the
-- few, distant end-wall hits stay near 0.5 and the correlative search picks
-- the cell behind the prediction scan after scan (the score is flat along
-- the corridor and a 1e-1 delta cost barely separates candidates), so the
-- estimate lags and comes to a stop (MIT CSAIL at 115 s and 222 s: 0.45 m of
-- true motion per 0.4 s matched as 0.0). Stronger hits and a delta cost that
-- prefers the prediction by ~1 % per cell keep the motion. MIT CSAIL
-- relations 0.0401 m / 0.354 deg -> 0.0280 m / 0.338 deg, and over eight
-- perturbed configurations (voxel size, motion filter, adaptive filter
-- length, min_score) 0.028-0.038 m instead of 0.038-0.216 m.
options.trajectory_builder.submaps.range_data_inserter.hit_probability = 0.62
options.trajectory_builder.submaps.range_data_inserter.miss_probability = 0.48
options.trajectory_builder.real_time_correlative_scan_matcher.translation_delta_cost_weight = 3.
-- +-40 degrees, not 20: fhw turns in place 30-60 degrees a scan (scans
-- 57-62) among clutter, where the last 3 scans cannot tell the true heading
-- from one 44 degrees off (README); the submap, which holds the turn, can if
-- local SLAM's search reaches that far. fhw ATE 4.41 -> 1.40 m (its first
-- stretch had been turned ~30 degrees against the hall), aces 1.94 -> 1.40,
-- belgioioso 0.39 -> 0.16; 45 degrees doubled aces's hall (5.26 m), 35 gave
-- aces 2.81 m and 30 left fhw at 4.09 m. MIT CSAIL is unchanged.
options.trajectory_builder.real_time_correlative_scan_matcher.angular_search_window = math.rad(40.)
-- The Radish logs were subsampled to about 1 m and up to 80 degrees between
-- scans, seconds apart: the 0.1 m window around a constant-velocity guess
-- cannot follow (intel: 845 of 909 scan-to-scan steps wrong, laser only).
-- Where a match fits the last 3 nodes' scans poorly (< trigger_score 0.8),
-- search +-2 m / +-90 degrees against them (README "Running SLAM on recorded
-- data"): intel 36 of 909 wrong (39 with the turn weight below). MIT CSAIL, 0.2 s apart, is unchanged: 84 of
-- 1988 scans searched, none moved, 6.4 -> 9.9 s wall. A trigger of 0.9 gives
-- intel 27 but searches 40 % of MIT's scans (54 s); 0.7 gives intel 63.
-- A weak turn weight (exp(-0.05 dtheta^2): 0.97 at 45 degrees, 0.89 at 90)
-- keeps a corridor from being matched 90 degrees turned: seattle's ATE
-- against the corrected path 21.6 -> 0.8 m (one step was 99 degrees off).
options.trajectory_builder.scan_to_scans_matcher.num_reference_scans = 3
options.trajectory_builder.scan_to_scans_matcher.rotation_delta_cost_weight = 0.05
-- The search's pose seeds a new match on the submap; where the submap holds
-- an earlier wrong step that match can pull a good pose off (fhw, a straight
-- corridor matched 18 degrees turned). Keep the search's pose when the new
-- match scores more than 0.1 below it on the last scans: fhw 20 -> 12 wrong
-- steps, ATE 10.2 -> 4.4 m; edmonton 4.3 -> 1.7 m; acapulco 4.3 -> 3.0 m;
-- but freiburg-campus 31 -> 103 m (README table). 0.05 was worse on aces,
-- belgioioso and orebro.
options.trajectory_builder.scan_to_scans_matcher.max_rematch_score_loss = 0.1
-- Outdoors (freiburg-campus) a scan can overlap the last scans hardly at all:
-- local SLAM's match scores ~0 there, and the search's best (0.05-0.15) is
-- noise that moved scans by metres and 60 degrees. Below 0.2 the search is
-- not used: freiburg-campus ATE 103 -> 44 m; no indoor log changes (0.3:
-- campus 29 m, but orebro 4.6 -> 6.1 m).
options.trajectory_builder.scan_to_scans_matcher.min_search_score = 0.2
-- Before giving such a scan up, search again against the last 8 scans: while
-- freiburg-campus manoeuvres outdoors the last 3 overlap a scan too little
-- (16 of its 2008 scans) and local SLAM's own match had turned the heading
-- 25 and then 37 degrees off: ATE 44.5 -> 5.9 m. No other log searches
-- again, and no other log changes. 12 scans: 8.1 m. Always matching against
-- 8 (num_reference_scans = 8) gave campus 4.2 m and fhw 1.3 m, but folded
-- belgioioso (0.4 -> 10.3 m), seattle (0.4 -> 19.1) and infinite-corridor.
options.trajectory_builder.scan_to_scans_matcher.num_fallback_reference_scans = 8
-- Points weighted by range (point_weight_max_range = 10, turn weight 0.15;
-- measured with the 20 degree correlative window) cut the wrong steps of most logs (aces 26 -> 2, intel 35 -> 9,
-- infinite-corridor 285 -> 113): by beam count, clutter within 2 m of the
-- robot outvotes the walls (fhw's scan 57, in an in-place turn, on the last
-- 3 scans at the corrected poses: 0.51 at its true heading and 0.51 turned
-- 44 degrees; by range 0.29 and 0.18).
-- But a few other steps turn wrong and fold belgioioso (ATE 0.4 -> 15.4 m),
-- csail (5.0 -> 21.1) and orebro (README "Running SLAM on recorded data").
-- Off.
-- Submaps of at most 30 m of path: at 90 scans each, a log subsampled to ~1 m
-- put 90 m of path into the newer half of a submap before the older one
-- could finish, so loop closure found almost nothing to close against
-- (acapulco, edmonton, orebro, seattle: 0 closures; csail 2). With the bound,
-- seattle gets 26 closures and its ATE against the corrected path goes
-- 0.83 -> 0.42 m, csail 16.4 -> 5.3 m, infinite-corridor 39.9 -> 24.6 m
-- (README table). MIT CSAIL drives ~0.2 m a node: 90 nodes never span 30 m
-- and its trajectory is unchanged; 20 m changed it (relations 0.0275 m) and
-- made belgioioso and acapulco worse.
options.trajectory_builder.submaps.max_travel_distance = 30.

-- Loop closures: a higher min_score prunes the branch-and-bound earlier and
-- rejects ambiguous corridor matches; the Huber knees (huber_scale /
-- loop_closure_translation_weight = 0.67 m, rotation_huber_scale /
-- loop_closure_rotation_weight = 6.9 degrees) let the closures pull the
-- accumulated drift back. MIT CSAIL, with the node-to-node constraints below:
-- relations mean 0.070 m (min_score 0.65, sampling 0.1, knees 0.2 m / 2 deg)
-- -> 0.0435 m, 0.350 deg (median 0.0255 m), 282 closures.
options.pose_graph.constraint_builder.min_score = 0.6
options.pose_graph.constraint_builder.sampling_ratio = 0.2
options.pose_graph.optimization.huber_scale = 10.
options.pose_graph.optimization.rotation_huber_scale = 300.
-- Loop closure search window: local SLAM drifts ~1.5 m and well under 10
-- degrees between revisits on these logs, so 5 m / 20 degrees still covers
-- it with margin at about half the search cost. MIT CSAIL: 38-41 s -> 21 s
-- wall, relations mean 0.0435 -> 0.0401 m (fewer far, wrong candidates).
options.pose_graph.constraint_builder.fast_correlative_scan_matcher.linear_search_window = 5.
options.pose_graph.constraint_builder.fast_correlative_scan_matcher.angular_search_window = math.rad(20.)

return options
