#include "mapping/pose_graph_state.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/transform_proto.h"

namespace thermal_slam {
namespace mapping {
namespace {

// Quaternions read from a file must be of unit length within this.
constexpr double kUnitQuaternionTolerance = 1e-6;

std::string IdString(const NodeId& id) {
  return absl::StrCat("node (", id.trajectory_id, ", ", id.node_index, ")");
}
std::string IdString(const SubmapId& id) {
  return absl::StrCat("submap (", id.trajectory_id, ", ", id.submap_index, ")");
}

absl::Status CheckId(int trajectory_id, int index, const std::string& what) {
  if (trajectory_id < 0 || index < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat(what, ": negative id (", trajectory_id, ", ", index, ")"));
  }
  return absl::OkStatus();
}

}  // namespace

proto::NodeIdProto ToProto(const NodeId& id) {
  proto::NodeIdProto result;
  result.set_trajectory_id(id.trajectory_id);
  result.set_node_index(id.node_index);
  return result;
}

proto::SubmapIdProto ToProto(const SubmapId& id) {
  proto::SubmapIdProto result;
  result.set_trajectory_id(id.trajectory_id);
  result.set_submap_index(id.submap_index);
  return result;
}

NodeId FromProto(const proto::NodeIdProto& id) {
  return NodeId{id.trajectory_id(), id.node_index()};
}

SubmapId FromProto(const proto::SubmapIdProto& id) {
  return SubmapId{id.trajectory_id(), id.submap_index()};
}

absl::StatusOr<common::Rigid3d> Rigid3dFromStateProto(
    const proto::Rigid3d& proto, const std::string& what) {
  const Eigen::Vector3d translation(proto.translation().x(),
                                    proto.translation().y(),
                                    proto.translation().z());
  // Exactly as stored (common::ToEigen would normalise).
  const Eigen::Quaterniond rotation(proto.rotation().w(), proto.rotation().x(),
                                    proto.rotation().y(), proto.rotation().z());
  if (!translation.allFinite() || !rotation.coeffs().allFinite()) {
    return absl::InvalidArgumentError(absl::StrCat(what, ": non-finite pose"));
  }
  if (std::abs(rotation.norm() - 1.) > kUnitQuaternionTolerance) {
    return absl::InvalidArgumentError(
        absl::StrCat(what, ": rotation quaternion of length ", rotation.norm(),
                     ", expected 1"));
  }
  return common::Rigid3d(translation, rotation);
}

absl::StatusOr<common::Rigid3d> ScanLocalPoseFromStateProto(
    const proto::ScanPosesState& scans, int index, const std::string& what) {
  const double* p = scans.local_pose().data() + 7 * index;
  proto::Rigid3d pose;
  pose.mutable_translation()->set_x(p[0]);
  pose.mutable_translation()->set_y(p[1]);
  pose.mutable_translation()->set_z(p[2]);
  pose.mutable_rotation()->set_x(p[3]);
  pose.mutable_rotation()->set_y(p[4]);
  pose.mutable_rotation()->set_z(p[5]);
  pose.mutable_rotation()->set_w(p[6]);
  return Rigid3dFromStateProto(pose, what);
}

proto::PointCloudState ToProto(const sensor::PointCloud& cloud) {
  proto::PointCloudState result;
  result.mutable_xyz()->Reserve(static_cast<int>(3 * cloud.size()));
  for (const Eigen::Vector3f& point : cloud) {
    result.add_xyz(point.x());
    result.add_xyz(point.y());
    result.add_xyz(point.z());
  }
  return result;
}

absl::StatusOr<sensor::PointCloud> PointCloudFromProto(
    const proto::PointCloudState& proto, const std::string& what) {
  if (proto.xyz_size() % 3 != 0) {
    return absl::InvalidArgumentError(
        absl::StrCat(what, ": ", proto.xyz_size(),
                     " coordinates, expected a multiple of 3 (x, y, z)"));
  }
  sensor::PointCloud cloud;
  cloud.reserve(proto.xyz_size() / 3);
  for (int i = 0; i < proto.xyz_size(); i += 3) {
    const Eigen::Vector3f point(proto.xyz(i), proto.xyz(i + 1),
                                proto.xyz(i + 2));
    if (!point.allFinite()) {
      return absl::InvalidArgumentError(
          absl::StrCat(what, ": point ", i / 3, " is not finite"));
    }
    cloud.push_back(point);
  }
  return cloud;
}

proto::NodeState NodeToProto(const NodeId& id, const TrajectoryNode& node) {
  const TrajectoryNode::Data& data = *node.constant_data;
  proto::NodeState result;
  *result.mutable_id() = ToProto(id);
  result.set_time_ns(common::ToNanoseconds(data.time));
  *result.mutable_gravity_alignment() = common::ToProto(data.gravity_alignment);
  *result.mutable_filtered_gravity_aligned_point_cloud() =
      ToProto(data.filtered_gravity_aligned_point_cloud);
  *result.mutable_gravity_aligned_returns() =
      ToProto(data.gravity_aligned_returns);
  *result.mutable_local_pose() = common::ToProto(data.local_pose);
  *result.mutable_global_pose() = common::ToProto(node.global_pose);
  return result;
}

absl::StatusOr<NodeFromState> NodeFromProto(const proto::NodeState& proto) {
  NodeFromState result;
  result.id = FromProto(proto.id());
  const std::string what = IdString(result.id);
  if (absl::Status status =
          CheckId(result.id.trajectory_id, result.id.node_index, what);
      !status.ok()) {
    return status;
  }
  auto data = std::make_shared<TrajectoryNode::Data>();
  data->time = common::FromNanoseconds(proto.time_ns());
  const Eigen::Quaterniond gravity(
      proto.gravity_alignment().w(), proto.gravity_alignment().x(),
      proto.gravity_alignment().y(), proto.gravity_alignment().z());
  if (!gravity.coeffs().allFinite() ||
      std::abs(gravity.norm() - 1.) > kUnitQuaternionTolerance) {
    return absl::InvalidArgumentError(absl::StrCat(
        what, ": gravity_alignment is not a unit quaternion (length ",
        gravity.norm(), ")"));
  }
  data->gravity_alignment = gravity;
  absl::StatusOr<sensor::PointCloud> cloud =
      PointCloudFromProto(proto.filtered_gravity_aligned_point_cloud(),
                          what + " filtered_gravity_aligned_point_cloud");
  if (!cloud.ok()) return cloud.status();
  data->filtered_gravity_aligned_point_cloud = std::move(*cloud);
  cloud = PointCloudFromProto(proto.gravity_aligned_returns(),
                              what + " gravity_aligned_returns");
  if (!cloud.ok()) return cloud.status();
  data->gravity_aligned_returns = std::move(*cloud);
  absl::StatusOr<common::Rigid3d> pose =
      Rigid3dFromStateProto(proto.local_pose(), what + " local_pose");
  if (!pose.ok()) return pose.status();
  data->local_pose = *pose;
  pose = Rigid3dFromStateProto(proto.global_pose(), what + " global_pose");
  if (!pose.ok()) return pose.status();
  result.node.global_pose = *pose;
  result.node.constant_data = std::move(data);
  return result;
}

proto::SubmapState SubmapToProto(const SubmapId& id,
                                 const PoseGraph2D::SubmapData& submap) {
  proto::SubmapState result;
  *result.mutable_id() = ToProto(id);
  *result.mutable_global_pose() = common::ToProto(submap.pose);
  *result.mutable_submap() = submap.submap->ToProto();
  return result;
}

absl::StatusOr<SubmapFromState> SubmapFromProto(
    const proto::SubmapState& proto) {
  SubmapFromState result;
  result.id = FromProto(proto.id());
  const std::string what = IdString(result.id);
  if (absl::Status status =
          CheckId(result.id.trajectory_id, result.id.submap_index, what);
      !status.ok()) {
    return status;
  }
  absl::StatusOr<common::Rigid3d> pose =
      Rigid3dFromStateProto(proto.global_pose(), what + " global_pose");
  if (!pose.ok()) return pose.status();
  result.data.pose = *pose;
  absl::StatusOr<std::unique_ptr<Submap2D>> submap =
      Submap2D::FromProto(proto.submap());
  if (!submap.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(what, ": ", submap.status().message()));
  }
  result.data.submap = std::move(*submap);
  return result;
}

proto::ConstraintState ConstraintToProto(const Constraint& constraint) {
  proto::ConstraintState result;
  *result.mutable_submap_id() = ToProto(constraint.submap_id);
  *result.mutable_node_id() = ToProto(constraint.node_id);
  *result.mutable_zbar_ij() = common::ToProto(constraint.pose.zbar_ij);
  result.set_translation_weight(constraint.pose.translation_weight);
  result.set_rotation_weight(constraint.pose.rotation_weight);
  result.set_tag(constraint.tag == Constraint::INTRA_SUBMAP
                     ? proto::ConstraintState::INTRA_SUBMAP
                     : proto::ConstraintState::INTER_SUBMAP);
  return result;
}

absl::StatusOr<Constraint> ConstraintFromProto(
    const proto::ConstraintState& proto) {
  Constraint result;
  result.submap_id = FromProto(proto.submap_id());
  result.node_id = FromProto(proto.node_id());
  const std::string what =
      absl::StrCat("constraint between ", IdString(result.submap_id), " and ",
                   IdString(result.node_id));
  if (absl::Status status = CheckId(result.submap_id.trajectory_id,
                                    result.submap_id.submap_index, what);
      !status.ok()) {
    return status;
  }
  if (absl::Status status = CheckId(result.node_id.trajectory_id,
                                    result.node_id.node_index, what);
      !status.ok()) {
    return status;
  }
  absl::StatusOr<common::Rigid3d> pose =
      Rigid3dFromStateProto(proto.zbar_ij(), what + " zbar_ij");
  if (!pose.ok()) return pose.status();
  result.pose.zbar_ij = *pose;
  result.pose.translation_weight = proto.translation_weight();
  result.pose.rotation_weight = proto.rotation_weight();
  if (!std::isfinite(result.pose.translation_weight) ||
      !std::isfinite(result.pose.rotation_weight) ||
      result.pose.translation_weight < 0. || result.pose.rotation_weight < 0.) {
    return absl::InvalidArgumentError(absl::StrCat(
        what, ": weights (", result.pose.translation_weight, ", ",
        result.pose.rotation_weight, ") must be finite and non-negative"));
  }
  switch (proto.tag()) {
    case proto::ConstraintState::INTRA_SUBMAP:
      result.tag = Constraint::INTRA_SUBMAP;
      break;
    case proto::ConstraintState::INTER_SUBMAP:
      result.tag = Constraint::INTER_SUBMAP;
      break;
    default:
      return absl::InvalidArgumentError(
          absl::StrCat(what, ": unknown tag ", static_cast<int>(proto.tag()),
                       " (expected INTRA_SUBMAP 0 or INTER_SUBMAP 1)"));
  }
  return result;
}

PoseGraphState ExtractPoseGraphState(const PoseGraph2D& pose_graph,
                                     const std::vector<int>& trajectory_ids) {
  PoseGraphState state;
  std::set<int> ids(trajectory_ids.begin(), trajectory_ids.end());
  for (const auto& [id, submap] : pose_graph.GetAllSubmapData()) {
    ids.insert(id.trajectory_id);
    state.submaps.push_back(SubmapToProto(id, submap));
  }
  for (const auto& [id, node] : pose_graph.GetTrajectoryNodes()) {
    ids.insert(id.trajectory_id);
    state.nodes.push_back(NodeToProto(id, node));
  }
  std::vector<Constraint> constraints = pose_graph.constraints();
  // Stable: for equal ids the order they were added in (deterministic).
  std::stable_sort(constraints.begin(), constraints.end(),
                   [](const Constraint& a, const Constraint& b) {
                     return std::tie(a.submap_id, a.node_id, a.tag) <
                            std::tie(b.submap_id, b.node_id, b.tag);
                   });
  for (const Constraint& constraint : constraints) {
    state.constraints.push_back(ConstraintToProto(constraint));
  }
  for (const int id : ids) {
    proto::TrajectoryState& trajectory = state.trajectories.emplace_back();
    trajectory.set_trajectory_id(id);
    trajectory.set_frozen(pose_graph.IsTrajectoryFrozen(id));
  }
  return state;
}

absl::Status RestorePoseGraphState(const PoseGraphState& state,
                                   const bool freeze_all,
                                   PoseGraph2D* pose_graph) {
  for (const proto::SubmapState& proto : state.submaps) {
    absl::StatusOr<SubmapFromState> submap = SubmapFromProto(proto);
    if (!submap.ok()) return submap.status();
    absl::Status status = pose_graph->AddSubmapFromSavedState(
        submap->id, submap->data.submap, submap->data.pose);
    if (!status.ok()) return status;
  }
  for (const proto::NodeState& proto : state.nodes) {
    absl::StatusOr<NodeFromState> node = NodeFromProto(proto);
    if (!node.ok()) return node.status();
    absl::Status status = pose_graph->AddNodeFromSavedState(
        node->id, node->node.constant_data, node->node.global_pose);
    if (!status.ok()) return status;
  }
  for (const proto::ConstraintState& proto : state.constraints) {
    absl::StatusOr<Constraint> constraint = ConstraintFromProto(proto);
    if (!constraint.ok()) return constraint.status();
    absl::Status status = pose_graph->AddConstraint(*constraint);
    if (!status.ok()) return status;
  }
  for (const proto::TrajectoryState& trajectory : state.trajectories) {
    if (freeze_all || trajectory.frozen()) {
      pose_graph->FreezeTrajectory(trajectory.trajectory_id());
    }
  }
  return absl::OkStatus();
}

}  // namespace mapping
}  // namespace thermal_slam
