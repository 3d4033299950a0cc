#ifndef THERMAL_SLAM_MAPPING_POSE_GRAPH_OPTIMIZATION_PROBLEM_2D_H_
#define THERMAL_SLAM_MAPPING_POSE_GRAPH_OPTIMIZATION_PROBLEM_2D_H_

#include <map>
#include <optional>
#include <set>
#include <vector>

#include "ceres/ceres.h"
#include "common/rigid_transform.h"
#include "mapping/id.h"
#include "mapping/pose_graph/constraint.h"
#include "mapping/pose_graph/node_spec_2d.h"
#include "mapping/pose_graph/residual_provider.h"
#include "proto/pose_graph_options.pb.h"

namespace thermal_slam {
namespace mapping {

// Sparse pose adjustment over the planar poses of nodes and submaps (Hess et
// al. 2016, Sec. V; Konolige et al. 2010): minimises the weighted squared
// differences between measured (constraints) and estimated relative poses with
// Levenberg-Marquardt and a sparse Cholesky solver. Loop closures get a Huber
// loss. Not thread-safe.
class OptimizationProblem2D {
 public:
  explicit OptimizationProblem2D(const proto::OptimizationOptions& options);

  OptimizationProblem2D(const OptimizationProblem2D&) = delete;
  OptimizationProblem2D& operator=(const OptimizationProblem2D&) = delete;

  // Adds or replaces a node / submap.
  void InsertNode(const NodeId& id, const NodeSpec2D& node);
  void InsertSubmap(const SubmapId& id, const common::Rigid2d& global_pose);
  void RemoveNode(const NodeId& id) { nodes_.erase(id); }
  void RemoveSubmap(const SubmapId& id) { submaps_.erase(id); }

  // Optimises the global poses of all nodes and submaps of trajectories not in
  // 'frozen_trajectories' (those stay constant). Without a frozen trajectory,
  // the first submap is held fixed (the gauge). Constraints naming a node or
  // submap that is not in the problem are skipped. Each provider then adds its
  // residuals ('scheduled_by': see ResidualProviderContext). Returns Ceres'
  // summary.
  ceres::Solver::Summary Solve(
      const std::vector<Constraint>& constraints,
      const std::set<int>& frozen_trajectories,
      const std::vector<PoseGraphResidualProvider*>& residual_providers,
      int max_num_iterations, bool final_optimization,
      const std::optional<NodeId>& scheduled_by = std::nullopt);

  const std::map<NodeId, NodeSpec2D>& nodes() const { return nodes_; }
  const std::map<SubmapId, SubmapSpec2D>& submaps() const { return submaps_; }

 private:
  const proto::OptimizationOptions options_;
  std::map<NodeId, NodeSpec2D> nodes_;
  std::map<SubmapId, SubmapSpec2D> submaps_;
};

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_POSE_GRAPH_OPTIMIZATION_PROBLEM_2D_H_
