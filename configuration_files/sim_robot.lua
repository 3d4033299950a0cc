-- The robot of the built-in simulated construction site (thermal_slam simulate):
-- a 2D laser 0.40 m above the floor, a consumer IMU and a FLIR Lepton 3.5 class
-- thermal camera looking forward, in ROS bags.

include "sensors.lua"
include "sources.lua"
include "trajectory_builder_2d.lua"
include "pose_graph.lua"
include "thermal.lua"
include "map_output.lua"

options = {
  robot_name = "sim_robot",
  sensors = SENSORS,
  source = SOURCE,
  trajectory_builder = TRAJECTORY_BUILDER_2D,
  pose_graph = POSE_GRAPH,
  thermal = THERMAL,
  map_output = MAP_OUTPUT,
}

options.sensors.laser.topic = "/scan"
options.sensors.laser.min_range = 0.1
options.sensors.laser.max_range = 30.
options.sensors.imu.topic = "/imu"
options.sensors.thermal_camera.image_topic = "/thermal/image_raw"
options.sensors.thermal_camera.camera_info_topic = "/thermal/camera_info"
-- Camera 0.10 m above the laser, looking along the laser's x axis: optical z = laser x,
-- optical x = -laser y, optical y = -laser z.
options.sensors.thermal_camera.laser_from_camera = {
  translation = { x = 0.05, y = 0., z = 0.10 },
  rotation = { x = -0.5, y = 0.5, z = -0.5, w = 0.5 },
}
options.sensors.laser_height_above_floor = 0.40
options.sensors.floor_to_ceiling_height = 3.00

-- 1081 beams over 270 degrees: keep a denser matching cloud (with the laser-only
-- defaults of trajectory_builder_2d.lua and pose_graph.lua, site_floor seed 1
-- ATE RMSE 6.80 m -> 1.74 m; still far from the 0.03 m target, see issue 4).
options.trajectory_builder.adaptive_voxel_filter.min_num_points = 600

-- A consumer MEMS IMU on a robot that accelerates at up to 0.3 m/s^2: the raw
-- accelerometer tilts "up" by up to 1.8 degrees while speeding up or turning,
-- which moves wall points 10 m away by 0.3 m in height and lets the floor
-- filter keep floor hits / drop walls. Gyro-propagated complementary filter
-- (site_floor seed 1, 60 s: tilt error p95 1.51 -> 0.84 deg, max 2.53 -> 1.29
-- deg; the start-up stall of local SLAM, 1.2 m lost in the first 5 s, is gone).
options.trajectory_builder.imu_gravity.orientation_filter_time_constant_s = 2.

-- The gyro predicts the heading between scans to far better than a degree, so
-- the real-time correlative matcher need not search 20 degrees around it (at
-- 30 m range its angular step is ~0.1 degrees: 420 rotations per scan, half
-- of all CPU). 2 degrees give byte-identical trajectories on site_floor (seeds
-- 1 and 2, full run seed 1) and large_site (150 s); site_floor seed 1, 360 s,
-- thermal off: CPU 66.5 -> 41.7 s.
options.trajectory_builder.real_time_correlative_scan_matcher.angular_search_window = math.rad(2.)

-- The undulating floor tilts the laser plane by up to ~3 degrees: it meets the
-- floor 10-15 m ahead and leaves the handrail's band 7 m ahead, returns that
-- move with the robot; past the handrail (x 14-17 m) two parallel lines are
-- all that is left, so nothing fixes the pose along them for ~5 s. Three
-- options together (README "Local SLAM on uneven floors"; site_floor local
-- SLAM only, RMSE seed 1 90 s 3.25 -> 0.022 m, seed 2 90 s 2.68 -> 0.019 m,
-- seed 3 25 s 0.97 -> 0.021 m):
-- match only returns also seen from 0.5 m away (insert all of them),
options.trajectory_builder.static_return_filter.enabled = true
options.trajectory_builder.static_return_filter.use_for_insertion = false
-- keep the constant-velocity prediction along directions the scan does not
-- constrain,
options.trajectory_builder.prediction_fusion.enabled = true
options.trajectory_builder.prediction_fusion.degenerate_curvature = 8.
-- and join consecutive returns on one surface in the grid, so that a young
-- submap's dotted far walls do not hold the robot at the start.
options.trajectory_builder.submaps.range_data_inserter.max_surface_gap = 0.3

-- Loop closures: the site's bays repeat every ~3.9 m and its corridors are two
-- parallel lines, so a 7 m search window found ~10 % of all closures in the
-- wrong bay or slid along a corridor (site_floor seed 1: 212 of 2154 off by
-- more than 2 m). Local SLAM drifts by centimetres here, so search 1 m around
-- the estimate, and drop matches whose cost has no curvature along some
-- direction. Full 360 s, thermal off, ATE RMSE (max): seed 1 0.0325 (0.082)
-- -> 0.0177 (0.086) m, seed 2 0.0396 (0.085) -> 0.0241 (0.101) m.
options.pose_graph.constraint_builder.fast_correlative_scan_matcher.linear_search_window = 1.
-- Likewise the heading drifts by well under a degree: 5 degrees instead of 30
-- give byte-identical trajectories (site_floor seeds 1 and 2, 360 s) for ~20 %
-- less CPU (seed 2, thermal off: 34.9 -> 28.8 s). Global relocalisation
-- searches whole submaps and does not use this window.
options.pose_graph.constraint_builder.fast_correlative_scan_matcher.angular_search_window = math.rad(5.)
options.pose_graph.constraint_builder.min_translation_curvature = 10.
-- And accept only good matches: at pose_graph.lua's 0.55 the closures that
-- pass include ambiguous ones (more closures made it worse: sampling 0.6 gave
-- seed 1 0.032 m), and they bend the rooms' one-way traverse (seed 2: 0.10 m
-- off at x 25 m). Full 360 s, thermal off, ATE RMSE (max), 0.55 -> 0.7:
-- seed 1 0.0177 (0.086) -> 0.0085 (0.031) m, seed 2 0.0241 (0.101) -> 0.0115
-- (0.041), seed 3 0.0196 (0.091) -> 0.0106 (0.076), seed 4 0.0133 (0.057) ->
-- 0.0068 (0.035); over six perturbed settings (voxel filter, motion filter,
-- adaptive voxel filter) seeds 1 and 2 0.011-0.028 m -> 0.006-0.019 m.
-- 0.6-0.75 all do about as well.
options.pose_graph.constraint_builder.min_score = 0.7

-- Corridors (the built-in `corridor`: 64 m of two parallel walls, the far end
-- beyond the laser's 30 m): local SLAM keeps the prediction along the walls
-- for up to 100 s and the robot seems to stand still (ATE RMSE 15 m). After
-- 10 s of such scans (interrupted for less than 2 s) the nodes are marked as
-- unconstrained along the walls; when the run ends the submaps start afresh,
-- so the scans that see the end wall are not tied rigidly to the corridor's
-- nodes; local SLAM's constraints along the walls weigh 1e-4 of their weight;
-- and the thermal plugin places each marked node against the next one by a
-- 1-D search of its wall temperatures within 4 m (README "Corridors").
-- Corridor ATE RMSE with the thermal residuals / without them, seed 1: 3.33 /
-- 14.90 m, seed 2: 4.04 / 16.78 m. site_floor's runs last at most 4.7 s
-- (seeds 1-4): its outputs are byte-identical.
options.trajectory_builder.prediction_fusion.unconstrained_run_s = 10.
options.trajectory_builder.prediction_fusion.unconstrained_run_gap_s = 2.
options.pose_graph.optimization.unconstrained_direction_weight_scale = 1e-4
options.thermal.residuals.unconstrained_search_window = 4.

return options
