-- Defaults of 2D submaps and scan matchers, shared by local SLAM
-- (trajectory_builder_2d.lua) and global SLAM (pose_graph.lua).

SUBMAPS_2D = {
  num_range_data = 90,
  resolution = 0.05,
}
