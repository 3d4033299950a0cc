#include "mapping/pose_graph/optimization_problem_2d.h"

#include <array>

#include "glog/logging.h"
#include "mapping/pose_graph/spa_cost_function_2d.h"

namespace thermal_slam {
namespace mapping {

OptimizationProblem2D::OptimizationProblem2D(
    const proto::OptimizationOptions& options)
    : options_(options) {}

void OptimizationProblem2D::InsertNode(const NodeId& id,
                                       const NodeSpec2D& node) {
  nodes_[id] = node;
}

void OptimizationProblem2D::InsertSubmap(const SubmapId& id,
                                         const common::Rigid2d& global_pose) {
  submaps_[id].global_pose = global_pose;
}

ceres::Solver::Summary OptimizationProblem2D::Solve(
    const std::vector<Constraint>& constraints,
    const std::set<int>& frozen_trajectories,
    const std::vector<PoseGraphResidualProvider*>& residual_providers,
    const int max_num_iterations, const bool final_optimization,
    const std::optional<NodeId>& scheduled_by) {
  ceres::Solver::Summary summary;
  if (nodes_.empty() && submaps_.empty()) return summary;

  ResidualProviderContext::PoseBlocks node_poses;
  ResidualProviderContext::SubmapPoseBlocks submap_poses;
  ceres::Problem problem;
  const auto is_frozen = [&frozen_trajectories](int trajectory_id) {
    return frozen_trajectories.count(trajectory_id) != 0;
  };

  // Parameter blocks. The gauge: frozen trajectories, else the first submap.
  bool has_frozen_block = false;
  for (const auto& [id, submap] : submaps_) {
    double* block = (submap_poses[id] = ToPoseBlock(submap.global_pose)).data();
    problem.AddParameterBlock(block, 3);
    if (is_frozen(id.trajectory_id)) {
      problem.SetParameterBlockConstant(block);
      has_frozen_block = true;
    }
  }
  for (const auto& [id, node] : nodes_) {
    double* block = (node_poses[id] = ToPoseBlock(node.global_pose_2d)).data();
    problem.AddParameterBlock(block, 3);
    if (is_frozen(id.trajectory_id)) {
      problem.SetParameterBlockConstant(block);
      has_frozen_block = true;
    }
  }
  if (!has_frozen_block) {
    problem.SetParameterBlockConstant(
        submaps_.empty() ? node_poses.begin()->second.data()
                         : submap_poses.begin()->second.data());
  }

  // Local SLAM's translation weight along unconstrained directions.
  const double weak_scale =
      options_.unconstrained_direction_weight_scale() > 0.
          ? options_.unconstrained_direction_weight_scale()
          : 1.;
  // Submap-node constraints (eq. (SPA)); a Huber loss bounds the pull of a
  // wrong loop closure.
  for (const Constraint& constraint : constraints) {
    const auto submap_it = submap_poses.find(constraint.submap_id);
    const auto node_it = node_poses.find(constraint.node_id);
    if (submap_it == submap_poses.end() || node_it == node_poses.end()) {
      continue;
    }
    if (is_frozen(constraint.submap_id.trajectory_id) &&
        is_frozen(constraint.node_id.trajectory_id)) {
      continue;  // both ends constant: no information
    }
    if (constraint.tag == Constraint::INTER_SUBMAP) {
      // Separate Huber losses on the translation and the rotation: each
      // turns linear at its own error level (huber_scale / weight).
      problem.AddResidualBlock(
          SpaCostFunction2D::CreateTranslation(constraint.pose),
          options_.huber_scale() > 0.
              ? new ceres::HuberLoss(options_.huber_scale())
              : nullptr,
          submap_it->second.data(), node_it->second.data());
      problem.AddResidualBlock(
          SpaCostFunction2D::CreateRotation(constraint.pose),
          options_.rotation_huber_scale() > 0.
              ? new ceres::HuberLoss(options_.rotation_huber_scale())
              : nullptr,
          submap_it->second.data(), node_it->second.data());
      continue;
    }
    // The node's unconstrained direction in the submap's frame.
    const Eigen::Vector2d weak_direction =
        constraint.pose.zbar_ij.ToRigid2().rotation() *
        nodes_.at(constraint.node_id).unconstrained_direction;
    problem.AddResidualBlock(
        SpaCostFunction2D::Create(constraint.pose, weak_direction, weak_scale),
        nullptr, submap_it->second.data(), node_it->second.data());
  }

  // Relative poses of consecutive nodes from local SLAM.
  if (options_.local_slam_pose_translation_weight() > 0. ||
      options_.local_slam_pose_rotation_weight() > 0.) {
    auto previous = nodes_.end();
    for (auto it = nodes_.begin(); it != nodes_.end(); previous = it++) {
      if (previous == nodes_.end()) continue;
      const NodeId& a = previous->first;
      const NodeId& b = it->first;
      if (a.trajectory_id != b.trajectory_id ||
          a.node_index + 1 != b.node_index || is_frozen(a.trajectory_id)) {
        continue;
      }
      const common::Rigid2d relative =
          previous->second.local_pose_2d.inverse() * it->second.local_pose_2d;
      // Either node's unconstrained direction, in a's frame.
      const Eigen::Vector2d weak_direction =
          previous->second.unconstrained_direction.isZero()
              ? Eigen::Vector2d(relative.rotation() *
                                it->second.unconstrained_direction)
              : previous->second.unconstrained_direction;
      problem.AddResidualBlock(
          SpaCostFunction2D::Create(
              Constraint::Pose{common::Rigid3d::FromRigid2(relative),
                               options_.local_slam_pose_translation_weight(),
                               options_.local_slam_pose_rotation_weight()},
              weak_direction, weak_scale),
          nullptr, node_poses.at(a).data(), node_poses.at(b).data());
    }
  }

  const ResidualProviderContext context(&nodes_, &node_poses, &submaps_,
                                        &submap_poses, &frozen_trajectories,
                                        final_optimization, scheduled_by);
  for (PoseGraphResidualProvider* provider : residual_providers) {
    provider->AddResiduals(context, &problem);
  }

  ceres::Solver::Options solver_options;
  solver_options.minimizer_type = ceres::TRUST_REGION;
  solver_options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver_options.max_num_iterations = max_num_iterations;
  solver_options.num_threads = std::max(1, options_.num_threads());
  solver_options.function_tolerance = options_.function_tolerance();
  solver_options.logging_type = ceres::SILENT;
  ceres::Solve(solver_options, &problem, &summary);
  if (options_.log_solver_summary()) LOG(INFO) << summary.BriefReport();
  if (!summary.IsSolutionUsable()) {
    LOG(WARNING) << "Pose graph optimisation failed, poses kept: "
                 << summary.BriefReport();
    return summary;
  }

  for (auto& [id, submap] : submaps_) {
    if (is_frozen(id.trajectory_id)) continue;
    submap.global_pose = FromPoseBlock(submap_poses.at(id).data());
  }
  for (auto& [id, node] : nodes_) {
    if (is_frozen(id.trajectory_id)) continue;
    node.global_pose_2d = FromPoseBlock(node_poses.at(id).data());
  }
  return summary;
}

}  // namespace mapping
}  // namespace thermal_slam
