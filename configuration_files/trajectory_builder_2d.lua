-- Defaults of local SLAM (proto thermal_slam.proto.TrajectoryBuilderOptions).

TRAJECTORY_BUILDER_2D = {
  submaps = {
    num_range_data = 90,
    resolution = 0.05,
  },
}
