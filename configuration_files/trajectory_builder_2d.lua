-- Defaults of local SLAM (proto thermal_slam.proto.TrajectoryBuilderOptions).

include "mapping_2d.lua"

TRAJECTORY_BUILDER_2D = {
  submaps = SUBMAPS_2D,
}
