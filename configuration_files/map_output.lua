-- Defaults of the occupancy map outputs (proto thermal_slam.proto.MapOutputOptions).

MAP_OUTPUT = {
  -- 400 m a side at 0.05 m; a grid this size takes 128 MB while it renders.
  max_side_in_pixels = 8192,
}
