#include "mapping/pose_graph/constraint_builder_2d.h"

#include <algorithm>
#include <utility>

#include "Eigen/Eigenvalues"
#include "common/math.h"
#include "glog/logging.h"

namespace thermal_slam {
namespace mapping {

ConstraintBuilder2D::ConstraintBuilder2D(
    const proto::ConstraintBuilderOptions& options,
    common::ThreadPool* thread_pool)
    : options_(options),
      thread_pool_(thread_pool),
      ceres_scan_matcher_(options.ceres_scan_matcher()) {
  CHECK(thread_pool_ != nullptr);
}

ConstraintBuilder2D::~ConstraintBuilder2D() {
  absl::MutexLock lock(&mutex_);
  mutex_.Await(absl::Condition(
      +[](int* pending) { return *pending == 0; }, &num_pending_));
}

void ConstraintBuilder2D::MaybeAddConstraint(
    const SubmapId& submap_id, std::shared_ptr<const Submap2D> submap,
    const NodeId& node_id, std::shared_ptr<const TrajectoryNode::Data> node,
    const common::Rigid2d& initial_relative_pose) {
  if (initial_relative_pose.translation().norm() >
      options_.max_constraint_distance()) {
    return;
  }
  {
    absl::MutexLock lock(&mutex_);
    auto it = samplers_.find(submap_id);
    if (it == samplers_.end()) {
      it = samplers_
               .emplace(submap_id, FixedRatioSampler(options_.sampling_ratio()))
               .first;
    }
    if (!it->second.Pulse()) return;
  }
  Schedule(submap_id, std::move(submap), node_id, std::move(node),
           /*global=*/false, initial_relative_pose);
}

void ConstraintBuilder2D::AddGlobalConstraintSearch(
    const SubmapId& submap_id, std::shared_ptr<const Submap2D> submap,
    const NodeId& node_id, std::shared_ptr<const TrajectoryNode::Data> node) {
  Schedule(submap_id, std::move(submap), node_id, std::move(node),
           /*global=*/true, common::Rigid2d::Identity());
}

void ConstraintBuilder2D::Schedule(
    const SubmapId& submap_id, std::shared_ptr<const Submap2D> submap,
    const NodeId& node_id, std::shared_ptr<const TrajectoryNode::Data> node,
    const bool global, const common::Rigid2d& initial_relative_pose) {
  CHECK(submap != nullptr);
  CHECK(node != nullptr);
  std::shared_ptr<MatcherEntry> entry =
      GetOrCreateEntry(submap_id, std::move(submap));
  int64_t sequence = 0;
  {
    absl::MutexLock lock(&mutex_);
    sequence = next_sequence_++;
    ++num_pending_;
    if (global) {
      ++statistics_.global_searches;
    } else {
      ++statistics_.local_searches;
    }
  }
  // The lock is not held here: a pool without threads runs the work at once.
  thread_pool_->Schedule([this, sequence, submap_id, entry, node_id, node,
                          global, initial_relative_pose]() {
    ComputeConstraint(sequence, submap_id, entry.get(), node_id, *node, global,
                      initial_relative_pose);
    absl::MutexLock lock(&mutex_);
    --num_pending_;
  });
}

std::shared_ptr<ConstraintBuilder2D::MatcherEntry>
ConstraintBuilder2D::GetOrCreateEntry(const SubmapId& submap_id,
                                      std::shared_ptr<const Submap2D> submap) {
  absl::MutexLock lock(&mutex_);
  std::shared_ptr<MatcherEntry>& entry = matchers_[submap_id];
  if (entry == nullptr) {
    entry = std::make_shared<MatcherEntry>();
    entry->submap = std::move(submap);
  }
  return entry;
}

void ConstraintBuilder2D::ComputeConstraint(
    const int64_t sequence, const SubmapId& submap_id, MatcherEntry* entry,
    const NodeId& node_id, const TrajectoryNode::Data& node, const bool global,
    const common::Rigid2d& initial_relative_pose) {
  // The pyramid of a submap is built by the first search that needs it.
  absl::call_once(entry->once, [entry, this]() {
    entry->matcher =
        std::make_unique<scan_matching::FastCorrelativeScanMatcher2D>(
            entry->submap->grid(), options_.fast_correlative_scan_matcher());
  });
  const Submap2D& submap = *entry->submap;
  // Matchers work in the grid's frame, the submap's trajectory's local frame.
  const common::Rigid2d local_from_submap = submap.local_pose().ToRigid2();
  const sensor::PointCloud& points = node.filtered_gravity_aligned_point_cloud;
  float score = 0.f;
  common::Rigid2d pose_in_grid;
  const bool found =
      global ? entry->matcher->MatchFullSubmap(
                   points, options_.global_localization_min_score(), &score,
                   &pose_in_grid)
             : entry->matcher->Match(local_from_submap * initial_relative_pose,
                                     points, options_.min_score(), &score,
                                     &pose_in_grid);
  if (!found) return;
  common::Rigid2d refined;
  ceres_scan_matcher_.Match(pose_in_grid.translation(), pose_in_grid, points,
                            submap.grid(), &refined, nullptr);
  const common::Rigid2d submap_from_node =
      local_from_submap.inverse() * refined;
  double curvature = 0.;
  if (options_.min_translation_curvature() > 0.) {
    const double weight = options_.ceres_scan_matcher().occupied_space_weight();
    curvature =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(
            ceres_scan_matcher_.TranslationCostHessian(
                refined, points, submap.grid(), options_.curvature_step()))
            .eigenvalues()
            .minCoeff() /
        (weight * weight);
  }
  const bool degenerate = curvature < options_.min_translation_curvature();
  if (options_.log_matches()) {
    const common::Rigid2d difference =
        initial_relative_pose.inverse() * submap_from_node;
    LOG(INFO) << (global ? "Global" : "Local") << " match node " << node_id
              << " in submap " << submap_id << ": score " << score
              << ", correction " << difference.translation().norm() << " m, "
              << common::RadToDeg(difference.normalized_angle()) << " deg"
              << ", smallest curvature " << curvature
              << (degenerate ? " (rejected)" : "");
  }
  if (degenerate) {
    absl::MutexLock lock(&mutex_);
    ++statistics_.degenerate_matches;
    return;
  }
  Constraint constraint{submap_id,
                        node_id,
                        {common::Rigid3d::FromRigid2(submap_from_node),
                         options_.loop_closure_translation_weight(),
                         options_.loop_closure_rotation_weight()},
                        Constraint::INTER_SUBMAP};
  absl::MutexLock lock(&mutex_);
  results_.emplace_back(sequence, std::move(constraint));
  if (global) {
    ++statistics_.global_matches;
  } else {
    ++statistics_.local_matches;
  }
}

std::vector<Constraint> ConstraintBuilder2D::WaitForAllComputations() {
  absl::MutexLock lock(&mutex_);
  mutex_.Await(absl::Condition(
      +[](int* pending) { return *pending == 0; }, &num_pending_));
  std::sort(results_.begin(), results_.end(),
            [](const std::pair<int64_t, Constraint>& a,
               const std::pair<int64_t, Constraint>& b) {
              if (ConstraintOrder(a.second, b.second)) return true;
              if (ConstraintOrder(b.second, a.second)) return false;
              return a.first < b.first;
            });
  std::vector<Constraint> result;
  result.reserve(results_.size());
  for (auto& [sequence, constraint] : results_) {
    result.push_back(std::move(constraint));
  }
  results_.clear();
  return result;
}

void ConstraintBuilder2D::DeleteScanMatcher(const SubmapId& submap_id) {
  absl::MutexLock lock(&mutex_);
  matchers_.erase(submap_id);
  samplers_.erase(submap_id);
}

void ConstraintBuilder2D::FreeCachedMatchers() {
  absl::MutexLock lock(&mutex_);
  CHECK_EQ(num_pending_, 0) << "FreeCachedMatchers with searches scheduled";
  matchers_.clear();
}

ConstraintBuilder2D::Statistics ConstraintBuilder2D::statistics() const {
  absl::MutexLock lock(&mutex_);
  return statistics_;
}

int ConstraintBuilder2D::num_cached_matchers() const {
  absl::MutexLock lock(&mutex_);
  return static_cast<int>(matchers_.size());
}

}  // namespace mapping
}  // namespace thermal_slam
