#ifndef THERMAL_SLAM_MAPPING_POSE_GRAPH_STATE_H_
#define THERMAL_SLAM_MAPPING_POSE_GRAPH_STATE_H_

// Conversions between the pose graph's types and the records of a state file
// (proto/state.proto). Every conversion is exact (doubles stay doubles, floats
// floats, quaternions are not re-normalised), so that saving a loaded state
// gives the same bytes. The *FromProto functions validate what they read and
// say which record and field is wrong.

#include <memory>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/rigid_transform.h"
#include "mapping/id.h"
#include "mapping/pose_graph/constraint.h"
#include "mapping/pose_graph_2d.h"
#include "mapping/submap_2d.h"
#include "mapping/trajectory_node.h"
#include "proto/state.pb.h"

namespace thermal_slam {
namespace mapping {

proto::NodeIdProto ToProto(const NodeId& id);
proto::SubmapIdProto ToProto(const SubmapId& id);
NodeId FromProto(const proto::NodeIdProto& id);
SubmapId FromProto(const proto::SubmapIdProto& id);

// A rigid transform read exactly; InvalidArgument naming 'what' if it is not
// finite or its quaternion is not of unit length (within 1e-6).
absl::StatusOr<common::Rigid3d> Rigid3dFromStateProto(
    const proto::Rigid3d& proto, const std::string& what);

// The local pose of scan 'index' of 'scans' (7 packed doubles per scan:
// translation x, y, z, quaternion x, y, z, w), checked as above. The caller
// has checked the packed arrays' sizes.
absl::StatusOr<common::Rigid3d> ScanLocalPoseFromStateProto(
    const proto::ScanPosesState& scans, int index, const std::string& what);

// Packed x, y, z triples.
proto::PointCloudState ToProto(const sensor::PointCloud& cloud);
absl::StatusOr<sensor::PointCloud> PointCloudFromProto(
    const proto::PointCloudState& proto, const std::string& what);

proto::NodeState NodeToProto(const NodeId& id, const TrajectoryNode& node);
struct NodeFromState {
  NodeId id;
  TrajectoryNode node;
};
absl::StatusOr<NodeFromState> NodeFromProto(const proto::NodeState& proto);

proto::SubmapState SubmapToProto(const SubmapId& id,
                                 const PoseGraph2D::SubmapData& submap);
struct SubmapFromState {
  SubmapId id;
  PoseGraph2D::SubmapData data;
};
absl::StatusOr<SubmapFromState> SubmapFromProto(
    const proto::SubmapState& proto);

proto::ConstraintState ConstraintToProto(const Constraint& constraint);
absl::StatusOr<Constraint> ConstraintFromProto(
    const proto::ConstraintState& proto);

// The pose graph part of a state file (proto/state.proto says in which frame
// each pose is). MapBuilder::SaveState gives the global poses in the map frame;
// ExtractPoseGraphState gives them as the pose graph holds them, in the laser
// plane.
struct PoseGraphState {
  // One per trajectory, ids ascending.
  std::vector<proto::TrajectoryState> trajectories;
  // Ids ascending.
  std::vector<proto::SubmapState> submaps;
  std::vector<proto::NodeState> nodes;
  // In ConstraintOrder, intra-submap before inter-submap for equal ids.
  std::vector<proto::ConstraintState> constraints;
};

// Submaps, nodes and constraints of 'pose_graph' (after its final
// optimisation; global poses in the laser plane), and a TrajectoryState (id and
// frozen flag only) for each of 'trajectory_ids' plus every trajectory that has
// a node or submap.
PoseGraphState ExtractPoseGraphState(const PoseGraph2D& pose_graph,
                                     const std::vector<int>& trajectory_ids);

// Adds the state's submaps, nodes and constraints to 'pose_graph' (which must
// not hold these ids yet) and freezes the trajectories marked frozen, or all of
// them with 'freeze_all'. Errors name the record that is wrong. Global poses
// keep only their x, y and yaw (the pose graph is planar), so they may be given
// in the laser plane or in the map frame.
absl::Status RestorePoseGraphState(const PoseGraphState& state, bool freeze_all,
                                   PoseGraph2D* pose_graph);

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_POSE_GRAPH_STATE_H_
