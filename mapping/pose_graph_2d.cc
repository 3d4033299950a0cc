#include "mapping/pose_graph_2d.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>

#include "absl/strings/str_cat.h"
#include "glog/logging.h"

namespace thermal_slam {
namespace mapping {
namespace {

double SecondsSince(const std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
      .count();
}

std::pair<int, int> TrajectoryPair(int a, int b) {
  return {std::min(a, b), std::max(a, b)};
}

bool IsFinitePose(const common::Rigid3d& pose) {
  return pose.translation().allFinite() && pose.rotation().coeffs().allFinite();
}

template <typename Id>
std::string ToString(const Id& id) {
  std::ostringstream stream;
  stream << id;
  return stream.str();
}

}  // namespace

PoseGraph2D::PoseGraph2D(const proto::PoseGraphOptions& options,
                         common::ThreadPool* thread_pool)
    : options_(options),
      optimization_problem_(options.optimization()),
      constraint_builder_(options.constraint_builder(), thread_pool) {
  if (options_.max_queued_nodes() > 0) {
    queue_thread_ = std::thread([this] { ProcessQueue(); });
  }
}

PoseGraph2D::~PoseGraph2D() {
  if (!queue_thread_.joinable()) return;
  {
    // Nodes still queued are dropped: nobody can read the graph any more.
    absl::MutexLock lock(&queue_mutex_);
    stop_ = true;
  }
  queue_thread_.join();
}

void PoseGraph2D::ProcessQueue() {
  for (;;) {
    QueuedNode node;
    {
      absl::MutexLock lock(&queue_mutex_);
      queue_mutex_.Await(
          absl::Condition(this, &PoseGraph2D::QueueHasWorkOrStop));
      if (stop_) return;
      node = std::move(queue_.front());
      queue_.pop_front();
      processing_ = true;
    }
    {
      absl::MutexLock lock(&mutex_);
      InsertQueuedNode(node);
    }
    absl::MutexLock lock(&queue_mutex_);
    processing_ = false;
  }
}

void PoseGraph2D::WaitForQueuedNodes() const {
  if (!queue_thread_.joinable()) return;
  absl::MutexLock lock(&queue_mutex_);
  queue_mutex_.Await(absl::Condition(this, &PoseGraph2D::QueueIsDone));
}

NodeId PoseGraph2D::NextNodeId(const int trajectory_id) {
  return NodeId{trajectory_id, next_node_index_[trajectory_id]++};
}

PoseGraph2D::TrajectoryState& PoseGraph2D::GetTrajectory(
    const int trajectory_id) {
  auto it = trajectories_.find(trajectory_id);
  if (it == trajectories_.end()) {
    it = trajectories_
             .emplace(trajectory_id,
                      TrajectoryState(options_.global_sampling_ratio()))
             .first;
  }
  return it->second;
}

common::Rigid2d PoseGraph2D::LocalToGlobal2D(const int trajectory_id) const {
  // The newest submap of the trajectory: its global and local poses.
  const auto end = submaps_.lower_bound(SubmapId{trajectory_id + 1, 0});
  if (end != submaps_.begin()) {
    const auto last = std::prev(end);
    if (last->first.trajectory_id == trajectory_id) {
      return optimization_problem_.submaps().at(last->first).global_pose *
             last->second.submap->local_pose().ToRigid2().inverse();
    }
  }
  const auto it = trajectories_.find(trajectory_id);
  return it == trajectories_.end() ? common::Rigid2d::Identity()
                                   : it->second.initial_global_from_local;
}

SubmapId PoseGraph2D::AddOrFindSubmap(
    const int trajectory_id, const std::shared_ptr<const Submap2D>& submap) {
  TrajectoryState& trajectory = GetTrajectory(trajectory_id);
  const auto it = trajectory.submap_ids.find(submap.get());
  if (it != trajectory.submap_ids.end()) return it->second;
  const SubmapId id{trajectory_id, trajectory.next_submap_index++};
  // A new submap starts where the trajectory's local frame currently lies.
  const common::Rigid2d global_pose =
      LocalToGlobal2D(trajectory_id) * submap->local_pose().ToRigid2();
  trajectory.submap_ids.emplace(submap.get(), id);
  submaps_[id].submap = submap;
  optimization_problem_.InsertSubmap(id, global_pose);
  return id;
}

NodeId PoseGraph2D::AddNode(
    std::shared_ptr<const TrajectoryNode::Data> constant_data,
    const int trajectory_id,
    const std::vector<std::shared_ptr<const Submap2D>>& insertion_submaps) {
  CHECK(constant_data != nullptr);
  CHECK(!insertion_submaps.empty());
  QueuedNode node;
  node.constant_data = std::move(constant_data);
  node.insertion_submaps = insertion_submaps;
  for (const std::shared_ptr<const Submap2D>& submap : insertion_submaps) {
    CHECK(submap != nullptr);
    node.insertion_finished.push_back(submap->insertion_finished());
  }
  if (!queue_thread_.joinable()) {
    {
      absl::MutexLock lock(&queue_mutex_);
      node.node_id = NextNodeId(trajectory_id);
    }
    absl::MutexLock lock(&mutex_);
    InsertQueuedNode(node);
    return node.node_id;
  }
  // Not mutex_: an optimisation may hold it for seconds.
  absl::MutexLock lock(&queue_mutex_);
  if (!QueueHasRoom()) {
    const auto start = std::chrono::steady_clock::now();
    queue_mutex_.Await(absl::Condition(this, &PoseGraph2D::QueueHasRoom));
    queue_wait_seconds_ += SecondsSince(start);
  }
  const NodeId node_id = node.node_id = NextNodeId(trajectory_id);
  queue_.push_back(std::move(node));
  max_queue_length_ =
      std::max(max_queue_length_, static_cast<int>(queue_.size()));
  return node_id;
}

void PoseGraph2D::InsertQueuedNode(const QueuedNode& node) {
  const NodeId& node_id = node.node_id;
  const int trajectory_id = node_id.trajectory_id;
  const std::shared_ptr<const TrajectoryNode::Data>& constant_data =
      node.constant_data;
  const std::vector<std::shared_ptr<const Submap2D>>& insertion_submaps =
      node.insertion_submaps;
  std::vector<SubmapId> insertion_ids;
  for (const std::shared_ptr<const Submap2D>& submap : insertion_submaps) {
    insertion_ids.push_back(AddOrFindSubmap(trajectory_id, submap));
  }

  const common::Rigid2d local_pose = constant_data->local_pose.ToRigid2();
  NodeSpec2D spec;
  spec.time = constant_data->time;
  spec.local_pose_2d = local_pose;
  spec.global_pose_2d = LocalToGlobal2D(trajectory_id) * local_pose;
  spec.gravity_alignment = constant_data->gravity_alignment;
  spec.unconstrained_direction = constant_data->unconstrained_direction;
  optimization_problem_.InsertNode(node_id, spec);
  nodes_[node_id] = constant_data;

  // Intra-submap constraints: where local SLAM put the node in each submap.
  for (size_t i = 0; i < insertion_ids.size(); ++i) {
    const common::Rigid2d submap_from_node =
        insertion_submaps[i]->local_pose().ToRigid2().inverse() * local_pose;
    AddConstraintLocked(
        Constraint{insertion_ids[i],
                   node_id,
                   {common::Rigid3d::FromRigid2(submap_from_node),
                    options_.optimization().translation_weight(),
                    options_.optimization().rotation_weight()},
                   Constraint::INTRA_SUBMAP});
  }

  // This node against every finished submap ...
  for (const auto& [submap_id, submap] : submaps_) {
    if (submap.finished && submap.node_ids.count(node_id) == 0) {
      ComputeConstraint(node_id, submap_id);
    }
  }
  // ... and every node against a submap this insertion finished.
  for (size_t i = 0; i < insertion_ids.size(); ++i) {
    SubmapState& submap = submaps_.at(insertion_ids[i]);
    if (!submap.finished && node.insertion_finished[i]) {
      submap.finished = true;
      SearchAllNodesIn(insertion_ids[i]);
    }
  }

  ++num_nodes_since_last_optimization_;
  if (options_.optimize_every_n_nodes() > 0 &&
      num_nodes_since_last_optimization_ >= options_.optimize_every_n_nodes()) {
    RunOptimization(/*final_optimization=*/false, node_id);
  }
  const common::Rigid2d local_to_global =
      LocalToGlobal2D(node_id.trajectory_id);
  absl::MutexLock lock(&published_mutex_);
  published_local_to_global_[node_id.trajectory_id] = local_to_global;
}

void PoseGraph2D::SearchAllNodesIn(const SubmapId& submap_id) {
  const SubmapState& submap = submaps_.at(submap_id);
  for (const auto& [node_id, node] : nodes_) {
    if (submap.node_ids.count(node_id) == 0) {
      ComputeConstraint(node_id, submap_id);
    }
  }
}

void PoseGraph2D::ComputeConstraint(const NodeId& node_id,
                                    const SubmapId& submap_id) {
  const int node_trajectory = node_id.trajectory_id;
  const int submap_trajectory = submap_id.trajectory_id;
  // Two constant ends: a constraint would change nothing.
  if (IsFrozen(node_trajectory) && IsFrozen(submap_trajectory)) return;
  const std::shared_ptr<const TrajectoryNode::Data>& node = nodes_.at(node_id);
  const SubmapState& submap = submaps_.at(submap_id);

  bool local_search = node_trajectory == submap_trajectory;
  if (!local_search) {
    // Other trajectories: search near the current estimate while the two
    // are connected by a recent constraint, else over the whole submap.
    const auto it = last_connection_.find(
        TrajectoryPair(node_trajectory, submap_trajectory));
    local_search =
        it != last_connection_.end() &&
        node->time <
            it->second +
                common::FromSeconds(
                    options_.global_constraint_search_after_n_seconds());
  }
  if (local_search) {
    const common::Rigid2d initial_relative_pose =
        optimization_problem_.submaps().at(submap_id).global_pose.inverse() *
        optimization_problem_.nodes().at(node_id).global_pose_2d;
    constraint_builder_.MaybeAddConstraint(submap_id, submap.submap, node_id,
                                           node, initial_relative_pose);
  } else if (GetTrajectory(node_trajectory).global_sampler.Pulse()) {
    constraint_builder_.AddGlobalConstraintSearch(submap_id, submap.submap,
                                                  node_id, node);
  }
}

void PoseGraph2D::AddConstraintLocked(const Constraint& constraint) {
  constraints_.push_back(constraint);
  if (constraint.tag == Constraint::INTRA_SUBMAP) {
    ++statistics_.num_intra_submap_constraints;
    const auto it = submaps_.find(constraint.submap_id);
    if (it != submaps_.end()) it->second.node_ids.insert(constraint.node_id);
    return;
  }
  ++statistics_.num_inter_submap_constraints;
  if (constraint.node_id.trajectory_id != constraint.submap_id.trajectory_id) {
    const auto node = nodes_.find(constraint.node_id);
    if (node == nodes_.end()) return;
    common::Time& last = last_connection_[TrajectoryPair(
        constraint.node_id.trajectory_id, constraint.submap_id.trajectory_id)];
    last = std::max(last, node->second->time);
  }
}

void PoseGraph2D::RunOptimization(const bool final_optimization,
                                  const std::optional<NodeId>& scheduled_by) {
  num_nodes_since_last_optimization_ = 0;
  const auto wait_start = std::chrono::steady_clock::now();
  for (const Constraint& constraint :
       constraint_builder_.WaitForAllComputations()) {
    AddConstraintLocked(constraint);
  }
  statistics_.total_wait_seconds += SecondsSince(wait_start);
  // Every search is done: the final optimisation's problem (the largest of
  // the run) need not share the memory with the matchers; a later search
  // rebuilds them.
  if (final_optimization) constraint_builder_.FreeCachedMatchers();

  const auto start = std::chrono::steady_clock::now();
  optimization_problem_.Solve(
      constraints_, frozen_trajectories_, residual_providers_,
      final_optimization ? options_.max_num_final_iterations()
                         : options_.optimization().max_num_iterations(),
      final_optimization, scheduled_by);
  const double seconds = SecondsSince(start);
  ++statistics_.num_optimizations;
  statistics_.last_optimization_seconds = seconds;
  statistics_.max_optimization_seconds =
      std::max(statistics_.max_optimization_seconds, seconds);
  statistics_.total_optimization_seconds += seconds;
}

void PoseGraph2D::FinishTrajectory(const int trajectory_id) {
  WaitForQueuedNodes();
  absl::MutexLock lock(&mutex_);
  for (auto it = submaps_.lower_bound(SubmapId{trajectory_id, 0});
       it != submaps_.end() && it->first.trajectory_id == trajectory_id; ++it) {
    if (!it->second.finished) {
      it->second.finished = true;
      SearchAllNodesIn(it->first);
    }
  }
}

void PoseGraph2D::RunFinalOptimization() {
  const auto start = std::chrono::steady_clock::now();
  WaitForQueuedNodes();
  {
    absl::MutexLock queue_lock(&queue_mutex_);
    queue_wait_seconds_ += SecondsSince(start);
  }
  absl::MutexLock lock(&mutex_);
  RunOptimization(/*final_optimization=*/true, std::nullopt);
}

std::map<NodeId, TrajectoryNode> PoseGraph2D::GetTrajectoryNodes() const {
  WaitForQueuedNodes();
  absl::MutexLock lock(&mutex_);
  std::map<NodeId, TrajectoryNode> result;
  for (const auto& [id, data] : nodes_) {
    result.emplace_hint(
        result.end(), id,
        TrajectoryNode{
            data, common::Rigid3d::FromRigid2(
                      optimization_problem_.nodes().at(id).global_pose_2d)});
  }
  return result;
}

std::map<SubmapId, PoseGraph2D::SubmapData> PoseGraph2D::GetAllSubmapData()
    const {
  WaitForQueuedNodes();
  absl::MutexLock lock(&mutex_);
  std::map<SubmapId, SubmapData> result;
  for (const auto& [id, submap] : submaps_) {
    result.emplace_hint(
        result.end(), id,
        SubmapData{submap.submap,
                   common::Rigid3d::FromRigid2(
                       optimization_problem_.submaps().at(id).global_pose)});
  }
  return result;
}

std::vector<Constraint> PoseGraph2D::constraints() const {
  WaitForQueuedNodes();
  absl::MutexLock lock(&mutex_);
  return constraints_;
}

common::Rigid3d PoseGraph2D::GetLocalToGlobalTransform(
    const int trajectory_id) const {
  // An optimisation holds mutex_ for up to seconds: then the transform
  // published after the last inserted node (live poses must not wait).
  if (mutex_.TryLock()) {
    const common::Rigid2d local_to_global = LocalToGlobal2D(trajectory_id);
    mutex_.Unlock();
    return common::Rigid3d::FromRigid2(local_to_global);
  }
  {
    absl::MutexLock lock(&published_mutex_);
    const auto it = published_local_to_global_.find(trajectory_id);
    if (it != published_local_to_global_.end()) {
      return common::Rigid3d::FromRigid2(it->second);
    }
  }
  absl::MutexLock lock(&mutex_);
  return common::Rigid3d::FromRigid2(LocalToGlobal2D(trajectory_id));
}

void PoseGraph2D::FreezeTrajectory(const int trajectory_id) {
  WaitForQueuedNodes();
  absl::MutexLock lock(&mutex_);
  frozen_trajectories_.insert(trajectory_id);
}

bool PoseGraph2D::IsTrajectoryFrozen(const int trajectory_id) const {
  WaitForQueuedNodes();
  absl::MutexLock lock(&mutex_);
  return IsFrozen(trajectory_id);
}

void PoseGraph2D::SetInitialTrajectoryPose(
    const int trajectory_id, const common::Rigid3d& global_from_local) {
  WaitForQueuedNodes();
  absl::MutexLock lock(&mutex_);
  GetTrajectory(trajectory_id).initial_global_from_local =
      global_from_local.ToRigid2();
}

void PoseGraph2D::AddResidualProvider(PoseGraphResidualProvider* provider) {
  CHECK(provider != nullptr);
  WaitForQueuedNodes();
  absl::MutexLock lock(&mutex_);
  residual_providers_.push_back(provider);
}

absl::Status PoseGraph2D::AddSubmapFromSavedState(
    const SubmapId& submap_id, std::shared_ptr<const Submap2D> submap,
    const common::Rigid3d& global_pose) {
  WaitForQueuedNodes();
  if (submap == nullptr) {
    return absl::InvalidArgumentError(
        absl::StrCat("saved submap ", ToString(submap_id), " has no grid"));
  }
  if (!IsFinitePose(global_pose)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "saved submap ", ToString(submap_id), ": non-finite global pose ",
        common::ToString(global_pose)));
  }
  absl::MutexLock lock(&mutex_);
  if (submaps_.count(submap_id) != 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("duplicate saved submap ", ToString(submap_id)));
  }
  TrajectoryState& trajectory = GetTrajectory(submap_id.trajectory_id);
  trajectory.next_submap_index =
      std::max(trajectory.next_submap_index, submap_id.submap_index + 1);
  trajectory.submap_ids.emplace(submap.get(), submap_id);
  SubmapState& state = submaps_[submap_id];
  state.submap = std::move(submap);
  state.finished = true;
  optimization_problem_.InsertSubmap(submap_id, global_pose.ToRigid2());
  return absl::OkStatus();
}

absl::Status PoseGraph2D::AddNodeFromSavedState(
    const NodeId& node_id,
    std::shared_ptr<const TrajectoryNode::Data> constant_data,
    const common::Rigid3d& global_pose) {
  WaitForQueuedNodes();
  if (constant_data == nullptr) {
    return absl::InvalidArgumentError(
        absl::StrCat("saved node ", ToString(node_id), " has no data"));
  }
  if (!IsFinitePose(global_pose) || !IsFinitePose(constant_data->local_pose)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "saved node ", ToString(node_id), ": non-finite pose (global ",
        common::ToString(global_pose), ", local ",
        common::ToString(constant_data->local_pose), ")"));
  }
  absl::MutexLock lock(&mutex_);
  if (nodes_.count(node_id) != 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("duplicate saved node ", ToString(node_id)));
  }
  {
    absl::MutexLock queue_lock(&queue_mutex_);
    int& next_index = next_node_index_[node_id.trajectory_id];
    next_index = std::max(next_index, node_id.node_index + 1);
  }
  NodeSpec2D spec;
  spec.time = constant_data->time;
  spec.local_pose_2d = constant_data->local_pose.ToRigid2();
  spec.global_pose_2d = global_pose.ToRigid2();
  spec.gravity_alignment = constant_data->gravity_alignment;
  optimization_problem_.InsertNode(node_id, spec);
  nodes_[node_id] = std::move(constant_data);
  return absl::OkStatus();
}

absl::Status PoseGraph2D::AddConstraint(const Constraint& constraint) {
  WaitForQueuedNodes();
  const std::string name =
      absl::StrCat("constraint between submap ", ToString(constraint.submap_id),
                   " and node ", ToString(constraint.node_id));
  if (!IsFinitePose(constraint.pose.zbar_ij) ||
      !std::isfinite(constraint.pose.translation_weight) ||
      !std::isfinite(constraint.pose.rotation_weight) ||
      constraint.pose.translation_weight < 0. ||
      constraint.pose.rotation_weight < 0.) {
    return absl::InvalidArgumentError(absl::StrCat(
        name, ": non-finite pose or negative / non-finite weight (pose ",
        common::ToString(constraint.pose.zbar_ij), ", weights ",
        constraint.pose.translation_weight, ", ",
        constraint.pose.rotation_weight, ")"));
  }
  absl::MutexLock lock(&mutex_);
  if (submaps_.count(constraint.submap_id) == 0 ||
      nodes_.count(constraint.node_id) == 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        name, ": unknown ",
        submaps_.count(constraint.submap_id) == 0 ? "submap" : "node"));
  }
  AddConstraintLocked(constraint);
  return absl::OkStatus();
}

PoseGraph2D::Statistics PoseGraph2D::statistics() const {
  absl::MutexLock lock(&mutex_);
  Statistics result = statistics_;
  result.searches = constraint_builder_.statistics();
  absl::MutexLock queue_lock(&queue_mutex_);
  result.total_queue_wait_seconds = queue_wait_seconds_;
  result.max_queue_length = max_queue_length_;
  return result;
}

}  // namespace mapping
}  // namespace thermal_slam
