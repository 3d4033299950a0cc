#ifndef THERMAL_SLAM_MAPPING_POSE_GRAPH_CONSTRAINT_H_
#define THERMAL_SLAM_MAPPING_POSE_GRAPH_CONSTRAINT_H_

#include <tuple>

#include "common/rigid_transform.h"
#include "mapping/id.h"

namespace thermal_slam {
namespace mapping {

// A relative pose measurement between a submap and a node of the pose graph
// (Hess et al. 2016, Sec. V): 'zbar_ij' is the pose of node j in the frame of
// submap i, i.e. submap_pose_i^-1 * node_pose_j.
struct Constraint {
  struct Pose {
    common::Rigid3d zbar_ij;
    // Scale of the translational and rotational residuals (per metre and per
    // radian): the residuals are weight * error, their squares are summed.
    double translation_weight = 0.;
    double rotation_weight = 0.;
  };

  // INTRA_SUBMAP: the node was inserted into the submap (from local SLAM).
  // INTER_SUBMAP: a loop closure found by scan matching (robust loss applies).
  enum Tag { INTRA_SUBMAP, INTER_SUBMAP };

  SubmapId submap_id;
  NodeId node_id;
  Pose pose;
  Tag tag = INTRA_SUBMAP;
};

// The fixed order in which constraints found in the background are added to the
// graph (keeps results independent of thread scheduling).
inline bool ConstraintOrder(const Constraint& a, const Constraint& b) {
  return std::tie(a.submap_id, a.node_id) < std::tie(b.submap_id, b.node_id);
}

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_POSE_GRAPH_CONSTRAINT_H_
