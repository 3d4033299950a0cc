-- Defaults of global SLAM (proto thermal_slam.proto.PoseGraphOptions).

POSE_GRAPH = {
  optimize_every_n_nodes = 90,
  optimization = {
    -- The method's weights (Lee, Cho, Myung): translation 5.0, rotation 400.0.
    translation_weight = 5.,
    rotation_weight = 400.,
  },
}
