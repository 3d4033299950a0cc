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
-- The simulator's surfaces are black bodies unless a scenario sets their
-- emissivity (scenario thermal_camera.realism).
options.sensors.thermal_camera.encoding.emissivity = 1.
options.sensors.laser_height_above_floor = 0.40
options.sensors.floor_to_ceiling_height = 3.00

-- SLAM settings this robot still needs beyond the defaults (issue 25 is to
-- make the defaults serve it). Each says why; the measurements are in the
-- closing notes of the sessions that set them.

-- 1081 beams over 270 degrees: a denser matching cloud than the default.
options.trajectory_builder.adaptive_voxel_filter.min_num_points = 600

-- A consumer MEMS IMU on a robot that accelerates: the raw accelerometer
-- tilts "up" by up to ~2 degrees while speeding up or turning; fusing the
-- gyro keeps the gravity direction to a fraction of a degree.
options.trajectory_builder.imu_gravity.orientation_filter_time_constant_s = 2.

-- The gyro predicts the heading between scans to far better than a degree:
-- the real-time correlative matcher need not search 20 degrees around it.
options.trajectory_builder.real_time_correlative_scan_matcher.angular_search_window = math.rad(2.)

-- On the undulating floor the tilted laser plane meets the floor ahead and
-- leaves the handrail's band, returns that move with the robot: match only
-- returns also seen from 0.5 m away (insert all of them), keep the
-- constant-velocity prediction along directions the scan does not constrain,
-- and join consecutive returns on one surface so that a young submap's dotted
-- far walls do not hold the robot at the start.
options.trajectory_builder.static_return_filter.enabled = true
options.trajectory_builder.static_return_filter.use_for_insertion = false
options.trajectory_builder.prediction_fusion.enabled = true
options.trajectory_builder.prediction_fusion.degenerate_curvature = 8.
options.trajectory_builder.submaps.range_data_inserter.max_surface_gap = 0.3

-- Loop closures on a site whose bays repeat every few metres and whose
-- corridors are two parallel lines: search only 1 m and 5 degrees around the
-- estimate (local SLAM drifts by centimetres here), drop matches whose cost
-- has no curvature along some direction, and accept only good matches.
-- Global relocalisation searches whole submaps and does not use the window.
options.pose_graph.constraint_builder.fast_correlative_scan_matcher.linear_search_window = 1.
options.pose_graph.constraint_builder.fast_correlative_scan_matcher.angular_search_window = math.rad(5.)
options.pose_graph.constraint_builder.min_translation_curvature = 10.
options.pose_graph.constraint_builder.min_score = 0.7

return options
