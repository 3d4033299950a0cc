#ifndef THERMAL_SLAM_MAPPING_POSE_GRAPH_NODE_SPEC_2D_H_
#define THERMAL_SLAM_MAPPING_POSE_GRAPH_NODE_SPEC_2D_H_

#include "Eigen/Geometry"
#include "common/rigid_transform.h"
#include "common/time.h"

namespace thermal_slam {
namespace mapping {

// What the optimisation knows about a trajectory node.
struct NodeSpec2D {
  common::Time time;
  // Pose of the gravity-aligned laser frame in the trajectory's local frame.
  common::Rigid2d local_pose_2d;
  // Current estimate in the global (map) frame.
  common::Rigid2d global_pose_2d;
  // Laser frame to gravity-aligned frame (see TrajectoryNode::Data).
  Eigen::Quaterniond gravity_alignment = Eigen::Quaterniond::Identity();
  // See TrajectoryNode::Data (node frame; zero if none).
  Eigen::Vector2d unconstrained_direction = Eigen::Vector2d::Zero();
};

// What the optimisation knows about a submap.
struct SubmapSpec2D {
  // Current estimate in the global (map) frame.
  common::Rigid2d global_pose;
};

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_POSE_GRAPH_NODE_SPEC_2D_H_
