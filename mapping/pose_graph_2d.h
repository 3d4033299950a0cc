#ifndef THERMAL_SLAM_MAPPING_POSE_GRAPH_2D_H_
#define THERMAL_SLAM_MAPPING_POSE_GRAPH_2D_H_

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <thread>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/synchronization/mutex.h"
#include "common/rigid_transform.h"
#include "common/thread_pool.h"
#include "common/time.h"
#include "mapping/id.h"
#include "mapping/pose_graph/constraint.h"
#include "mapping/pose_graph/constraint_builder_2d.h"
#include "mapping/pose_graph/fixed_ratio_sampler.h"
#include "mapping/pose_graph/optimization_problem_2d.h"
#include "mapping/pose_graph/residual_provider.h"
#include "mapping/submap_2d.h"
#include "mapping/trajectory_node.h"
#include "proto/pose_graph_options.pb.h"

namespace thermal_slam {
namespace mapping {

// Global SLAM in 2D (Hess et al. 2016, Sec. V): nodes (accepted scans) and
// submaps of one or more trajectories, tied by intra-submap constraints from
// local SLAM and by loop closures found by scan matching in the background;
// sparse pose adjustment every 'optimize_every_n_nodes' nodes and at the end.
//
// Local SLAM does not wait for global SLAM: AddNode queues the node (up to
// 'max_queued_nodes') for the pose graph's own thread, which works the queue
// off in order: it puts each node into the graph, schedules its searches and
// runs the optimisations (like Cartographer's work queue).
//
// Determinism: nodes go into the graph in AddNode's order; which (node,
// submap) pairs are searched is decided then, and the constraints found are
// added, sorted, just before each optimisation (which waits for the searches
// scheduled so far), so the result does not depend on the number of threads,
// their timing, or the queue's length.
//
// Thread safety: every method may be called from any thread; AddNode is meant
// for the local SLAM thread. Readers (except GetLocalToGlobalTransform and
// statistics) first wait for the queued nodes, and block while an
// optimisation runs.
class PoseGraph2D {
 public:
  struct SubmapData {
    std::shared_ptr<const Submap2D> submap;
    // Global pose of the submap's frame.
    common::Rigid3d pose;
  };

  struct Statistics {
    int num_optimizations = 0;
    double last_optimization_seconds = 0.;
    double max_optimization_seconds = 0.;
    double total_optimization_seconds = 0.;
    // Waiting for background searches before optimisations (on the pose
    // graph's thread).
    double total_wait_seconds = 0.;
    // Local SLAM's waits for global SLAM: AddNode on a full queue and
    // RunFinalOptimization until the queue is empty.
    double total_queue_wait_seconds = 0.;
    int max_queue_length = 0;
    int num_intra_submap_constraints = 0;
    int num_inter_submap_constraints = 0;
    ConstraintBuilder2D::Statistics searches;
  };

  // 'thread_pool' (not owned, outlives this) runs the constraint searches.
  PoseGraph2D(const proto::PoseGraphOptions& options,
              common::ThreadPool* thread_pool);
  ~PoseGraph2D();

  PoseGraph2D(const PoseGraph2D&) = delete;
  PoseGraph2D& operator=(const PoseGraph2D&) = delete;

  // Adds the next node of 'trajectory_id', inserted by local SLAM into
  // 'insertion_submaps' (oldest first, as ActiveSubmaps2D returns them; a
  // submap not seen before is the trajectory's next submap), and returns its
  // id at once. In queue order, the pose graph's thread computes its global
  // pose from the trajectory's local-to-global transform at that point, adds
  // intra-submap constraints, schedules loop closure searches of this node
  // against finished submaps (and of every node against a submap that
  // finished with this insertion) and optimises every
  // 'optimize_every_n_nodes' nodes. Local SLAM may go on inserting into the
  // unfinished submaps meanwhile; whether one was finished is read here.
  NodeId AddNode(
      std::shared_ptr<const TrajectoryNode::Data> constant_data,
      int trajectory_id,
      const std::vector<std::shared_ptr<const Submap2D>>& insertion_submaps);

  // After the last AddNode of a trajectory: treats its unfinished submaps as
  // finished (their grids must not change any more) and searches them for
  // loop closures.
  void FinishTrajectory(int trajectory_id);

  // Waits for the queued nodes and every search, adds the constraints found
  // and optimises with max_num_final_iterations; residual providers see
  // is_final_optimization().
  void RunFinalOptimization();

  // Returns once every node given to AddNode so far is in the graph, with the
  // optimisations it triggered done.
  void WaitForQueuedNodes() const;

  std::map<NodeId, TrajectoryNode> GetTrajectoryNodes() const;
  std::map<SubmapId, SubmapData> GetAllSubmapData() const;
  std::vector<Constraint> constraints() const;
  // Maps the trajectory's local frame into the global frame (from its newest
  // submap's poses); identity, or the initial pose, before its first submap.
  // Does not wait: as of the nodes the pose graph's thread has taken so far;
  // while that thread inserts a node or optimises, as of the node before
  // (once the trajectory has one), without blocking.
  common::Rigid3d GetLocalToGlobalTransform(int trajectory_id) const;

  // A frozen trajectory keeps its poses in every optimisation (e.g. an old
  // map that a new trajectory localises against).
  void FreezeTrajectory(int trajectory_id);
  bool IsTrajectoryFrozen(int trajectory_id) const;

  // Where a new trajectory starts in the global frame (before its first
  // node), if known; then its nodes search their neighbourhood, not the
  // whole map. Not owned; must outlive this.
  void SetInitialTrajectoryPose(int trajectory_id,
                                const common::Rigid3d& global_from_local);

  // Adds terms to every later optimisation. Not owned; must outlive this.
  void AddResidualProvider(PoseGraphResidualProvider* provider);

  // Restoring saved state: submaps (treated as finished), nodes and their
  // constraints, as they were. New trajectories must use other ids. Errors
  // (InvalidArgument, naming the id) on a null pointer, a duplicate id, a
  // non-finite pose or weight, or a constraint naming an unknown node or
  // submap (add nodes and submaps first).
  absl::Status AddSubmapFromSavedState(const SubmapId& submap_id,
                                       std::shared_ptr<const Submap2D> submap,
                                       const common::Rigid3d& global_pose);
  absl::Status AddNodeFromSavedState(
      const NodeId& node_id,
      std::shared_ptr<const TrajectoryNode::Data> constant_data,
      const common::Rigid3d& global_pose);
  absl::Status AddConstraint(const Constraint& constraint);

  Statistics statistics() const;

 private:
  struct SubmapState {
    std::shared_ptr<const Submap2D> submap;
    bool finished = false;
    // Nodes inserted into this submap (with an intra-submap constraint).
    std::set<NodeId> node_ids;
  };

  struct TrajectoryState {
    explicit TrajectoryState(double global_sampling_ratio)
        : global_sampler(global_sampling_ratio) {}
    int next_submap_index = 0;
    std::map<const Submap2D*, SubmapId> submap_ids;
    FixedRatioSampler global_sampler;
    common::Rigid2d initial_global_from_local;
  };

  // A node from AddNode, waiting for the pose graph's thread.
  struct QueuedNode {
    NodeId node_id;
    std::shared_ptr<const TrajectoryNode::Data> constant_data;
    std::vector<std::shared_ptr<const Submap2D>> insertion_submaps;
    // Submap2D::insertion_finished() of each, as AddNode saw it.
    std::vector<bool> insertion_finished;
  };

  // What AddNode used to do on the caller's thread: the node into the graph,
  // its constraints and searches, and maybe an optimisation.
  void InsertQueuedNode(const QueuedNode& node)
      ABSL_EXCLUSIVE_LOCKS_REQUIRED(mutex_);
  // The pose graph's thread: works the queue off until stop_.
  void ProcessQueue();
  bool QueueHasWorkOrStop() const ABSL_SHARED_LOCKS_REQUIRED(queue_mutex_) {
    return stop_ || !queue_.empty();
  }
  bool QueueIsDone() const ABSL_SHARED_LOCKS_REQUIRED(queue_mutex_) {
    return queue_.empty() && !processing_;
  }
  bool QueueHasRoom() const ABSL_SHARED_LOCKS_REQUIRED(queue_mutex_) {
    return static_cast<int>(queue_.size()) < options_.max_queued_nodes();
  }
  // Reserves the trajectory's next node index.
  NodeId NextNodeId(int trajectory_id)
      ABSL_EXCLUSIVE_LOCKS_REQUIRED(queue_mutex_);

  TrajectoryState& GetTrajectory(int trajectory_id)
      ABSL_EXCLUSIVE_LOCKS_REQUIRED(mutex_);
  common::Rigid2d LocalToGlobal2D(int trajectory_id) const
      ABSL_SHARED_LOCKS_REQUIRED(mutex_);
  SubmapId AddOrFindSubmap(int trajectory_id,
                           const std::shared_ptr<const Submap2D>& submap)
      ABSL_EXCLUSIVE_LOCKS_REQUIRED(mutex_);
  // Decides whether and how to search 'node_id' in 'submap_id'.
  void ComputeConstraint(const NodeId& node_id, const SubmapId& submap_id)
      ABSL_EXCLUSIVE_LOCKS_REQUIRED(mutex_);
  void SearchAllNodesIn(const SubmapId& submap_id)
      ABSL_EXCLUSIVE_LOCKS_REQUIRED(mutex_);
  void AddConstraintLocked(const Constraint& constraint)
      ABSL_EXCLUSIVE_LOCKS_REQUIRED(mutex_);
  // 'scheduled_by': the node that triggered a periodic optimisation.
  void RunOptimization(bool final_optimization,
                       const std::optional<NodeId>& scheduled_by)
      ABSL_EXCLUSIVE_LOCKS_REQUIRED(mutex_);
  bool IsFrozen(int trajectory_id) const ABSL_SHARED_LOCKS_REQUIRED(mutex_) {
    return frozen_trajectories_.count(trajectory_id) != 0;
  }

  const proto::PoseGraphOptions options_;

  mutable absl::Mutex mutex_;
  OptimizationProblem2D optimization_problem_ ABSL_GUARDED_BY(mutex_);
  std::map<NodeId, std::shared_ptr<const TrajectoryNode::Data>> nodes_
      ABSL_GUARDED_BY(mutex_);
  std::map<SubmapId, SubmapState> submaps_ ABSL_GUARDED_BY(mutex_);
  std::map<int, TrajectoryState> trajectories_ ABSL_GUARDED_BY(mutex_);
  std::set<int> frozen_trajectories_ ABSL_GUARDED_BY(mutex_);
  std::vector<Constraint> constraints_ ABSL_GUARDED_BY(mutex_);
  // Latest node time of a constraint between two trajectories (smaller id
  // first).
  std::map<std::pair<int, int>, common::Time> last_connection_
      ABSL_GUARDED_BY(mutex_);
  std::vector<PoseGraphResidualProvider*> residual_providers_
      ABSL_GUARDED_BY(mutex_);
  int num_nodes_since_last_optimization_ ABSL_GUARDED_BY(mutex_) = 0;
  Statistics statistics_ ABSL_GUARDED_BY(mutex_);
  // Declared after the graph, destroyed before it: waits for the searches
  // still running.
  ConstraintBuilder2D constraint_builder_;

  // GetLocalToGlobalTransform's answer while mutex_ is held elsewhere: per
  // trajectory, as of its last inserted node. Taken after mutex_.
  mutable absl::Mutex published_mutex_;
  std::map<int, common::Rigid2d> published_local_to_global_
      ABSL_GUARDED_BY(published_mutex_);

  // Taken after mutex_ where both are held (AddNodeFromSavedState); the pose
  // graph's thread never holds both.
  mutable absl::Mutex queue_mutex_;
  std::deque<QueuedNode> queue_ ABSL_GUARDED_BY(queue_mutex_);
  bool processing_ ABSL_GUARDED_BY(queue_mutex_) = false;  // one popped node
  bool stop_ ABSL_GUARDED_BY(queue_mutex_) = false;
  std::map<int, int> next_node_index_ ABSL_GUARDED_BY(queue_mutex_);
  // Statistics::total_queue_wait_seconds and max_queue_length.
  double queue_wait_seconds_ ABSL_GUARDED_BY(queue_mutex_) = 0.;
  int max_queue_length_ ABSL_GUARDED_BY(queue_mutex_) = 0;
  // Runs ProcessQueue if max_queued_nodes > 0; joined by the destructor
  // before any member goes.
  std::thread queue_thread_;
};

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_POSE_GRAPH_2D_H_
