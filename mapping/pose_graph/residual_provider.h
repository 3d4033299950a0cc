#ifndef THERMAL_SLAM_MAPPING_POSE_GRAPH_RESIDUAL_PROVIDER_H_
#define THERMAL_SLAM_MAPPING_POSE_GRAPH_RESIDUAL_PROVIDER_H_

#include <array>
#include <map>
#include <optional>
#include <set>

#include "ceres/problem.h"
#include "mapping/id.h"
#include "mapping/pose_graph/node_spec_2d.h"

namespace thermal_slam {
namespace mapping {

// What a residual provider sees of one optimisation: the pose parameter blocks
// of every node and submap (double[3] = {x, y, theta} in the global frame,
// already added to the problem) and the node data.
class ResidualProviderContext {
 public:
  using PoseBlocks = std::map<NodeId, std::array<double, 3>>;
  using SubmapPoseBlocks = std::map<SubmapId, std::array<double, 3>>;

  ResidualProviderContext(const std::map<NodeId, NodeSpec2D>* nodes,
                          PoseBlocks* node_poses,
                          const std::map<SubmapId, SubmapSpec2D>* submaps,
                          SubmapPoseBlocks* submap_poses,
                          const std::set<int>* frozen_trajectories,
                          bool final_optimization,
                          std::optional<NodeId> scheduled_by = std::nullopt)
      : nodes_(nodes),
        node_poses_(node_poses),
        submaps_(submaps),
        submap_poses_(submap_poses),
        frozen_trajectories_(frozen_trajectories),
        final_optimization_(final_optimization),
        scheduled_by_(scheduled_by) {}

  // The parameter block of a node / submap; nullptr if it is not in the
  // problem. Blocks of frozen trajectories are constant.
  double* node_pose(const NodeId& id) const {
    const auto it = node_poses_->find(id);
    return it == node_poses_->end() ? nullptr : it->second.data();
  }
  double* submap_pose(const SubmapId& id) const {
    const auto it = submap_poses_->find(id);
    return it == submap_poses_->end() ? nullptr : it->second.data();
  }

  // Every node (time, local pose, global pose before this optimisation,
  // gravity alignment) and submap, ordered by id.
  const std::map<NodeId, NodeSpec2D>& nodes() const { return *nodes_; }
  const std::map<SubmapId, SubmapSpec2D>& submaps() const { return *submaps_; }

  bool IsTrajectoryFrozen(int trajectory_id) const {
    return frozen_trajectories_->count(trajectory_id) != 0;
  }
  // True for the final optimisation (RunFinalOptimization), when a provider
  // may add its expensive terms.
  bool is_final_optimization() const { return final_optimization_; }
  // The node whose arrival triggered this periodic optimisation (empty for the
  // final one). The pose graph runs it on its own thread, possibly after the
  // feeding thread has gone on to later nodes: a provider that collects data
  // from MapBuilderObserver should use only what it had before OnNode of this
  // node, as if the optimisation had run inside AddNode, to be deterministic.
  const std::optional<NodeId>& scheduled_by() const { return scheduled_by_; }

 private:
  const std::map<NodeId, NodeSpec2D>* nodes_;
  PoseBlocks* node_poses_;
  const std::map<SubmapId, SubmapSpec2D>* submaps_;
  SubmapPoseBlocks* submap_poses_;
  const std::set<int>* frozen_trajectories_;
  const bool final_optimization_;
  const std::optional<NodeId> scheduled_by_;
};

// An extension point of global SLAM: adds residual blocks over node and submap
// poses to each pose graph optimisation (e.g. the thermal plugin's temperature
// and geometry terms). Called on the thread that runs the optimisation; the
// problem takes ownership of the cost and loss functions added.
class PoseGraphResidualProvider {
 public:
  virtual ~PoseGraphResidualProvider() = default;

  virtual void AddResiduals(const ResidualProviderContext& context,
                            ceres::Problem* problem) = 0;
};

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_POSE_GRAPH_RESIDUAL_PROVIDER_H_
