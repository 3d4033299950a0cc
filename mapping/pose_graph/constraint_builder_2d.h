#ifndef THERMAL_SLAM_MAPPING_POSE_GRAPH_CONSTRAINT_BUILDER_2D_H_
#define THERMAL_SLAM_MAPPING_POSE_GRAPH_CONSTRAINT_BUILDER_2D_H_

#include <cstdint>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "absl/base/call_once.h"
#include "absl/synchronization/mutex.h"
#include "common/rigid_transform.h"
#include "common/thread_pool.h"
#include "mapping/id.h"
#include "mapping/pose_graph/constraint.h"
#include "mapping/pose_graph/fixed_ratio_sampler.h"
#include "mapping/scan_matching/ceres_scan_matcher_2d.h"
#include "mapping/scan_matching/fast_correlative_scan_matcher_2d.h"
#include "mapping/submap_2d.h"
#include "mapping/trajectory_node.h"
#include "proto/pose_graph_options.pb.h"

namespace thermal_slam {
namespace mapping {

// Finds loop closure constraints between nodes and finished submaps (Hess et
// al. 2016, Sec. V): branch-and-bound correlative search in a window around the
// current relative pose estimate (or over the whole submap, to relocalise
// against another trajectory), then Ceres refinement on the submap's grid.
// Searches run on the thread pool; each submap's matcher (its precomputed
// grid pyramid) is built once and cached. The Maybe*() calls decide
// synchronously which pairs are searched, and results are returned sorted, so
// the constraints found do not depend on thread scheduling.
class ConstraintBuilder2D {
 public:
  struct Statistics {
    int local_searches = 0;
    int local_matches = 0;
    int global_searches = 0;
    int global_matches = 0;
    // Matches rejected by min_translation_curvature (not counted above).
    int degenerate_matches = 0;
  };

  // 'thread_pool' (not owned) must outlive this; with 0 threads searches run
  // on the calling thread.
  ConstraintBuilder2D(const proto::ConstraintBuilderOptions& options,
                      common::ThreadPool* thread_pool);
  // Waits for the scheduled searches.
  ~ConstraintBuilder2D();

  ConstraintBuilder2D(const ConstraintBuilder2D&) = delete;
  ConstraintBuilder2D& operator=(const ConstraintBuilder2D&) = delete;

  // Schedules a local search of 'node' in the finished 'submap' around
  // 'initial_relative_pose' (the node's pose in the submap's frame according
  // to the current global estimates), if the pair is closer than
  // max_constraint_distance and the submap's sampler takes it.
  void MaybeAddConstraint(const SubmapId& submap_id,
                          std::shared_ptr<const Submap2D> submap,
                          const NodeId& node_id,
                          std::shared_ptr<const TrajectoryNode::Data> node,
                          const common::Rigid2d& initial_relative_pose);

  // Schedules a search of 'node' over the whole of 'submap' and every
  // rotation (the caller samples these).
  void AddGlobalConstraintSearch(
      const SubmapId& submap_id, std::shared_ptr<const Submap2D> submap,
      const NodeId& node_id, std::shared_ptr<const TrajectoryNode::Data> node);

  // Blocks until every scheduled search has finished and returns the
  // constraints found since the last call, sorted by (submap_id, node_id).
  std::vector<Constraint> WaitForAllComputations();

  // Frees the cached matcher of a submap (trimming). Searches already
  // scheduled against it still complete.
  void DeleteScanMatcher(const SubmapId& submap_id);

  // Frees every cached matcher (the grid pyramids: several bytes per cell of
  // every finished submap) but keeps the samplers, so that the pairs searched
  // later and their results do not change; a later search rebuilds its
  // submap's matcher. Call when no search is scheduled (after
  // WaitForAllComputations()).
  void FreeCachedMatchers();

  Statistics statistics() const;
  int num_cached_matchers() const;

 private:
  struct MatcherEntry {
    std::shared_ptr<const Submap2D> submap;
    absl::once_flag once;
    std::unique_ptr<scan_matching::FastCorrelativeScanMatcher2D> matcher;
  };

  void Schedule(const SubmapId& submap_id,
                std::shared_ptr<const Submap2D> submap, const NodeId& node_id,
                std::shared_ptr<const TrajectoryNode::Data> node, bool global,
                const common::Rigid2d& initial_relative_pose);
  std::shared_ptr<MatcherEntry> GetOrCreateEntry(
      const SubmapId& submap_id, std::shared_ptr<const Submap2D> submap);
  void ComputeConstraint(int64_t sequence, const SubmapId& submap_id,
                         MatcherEntry* entry, const NodeId& node_id,
                         const TrajectoryNode::Data& node, bool global,
                         const common::Rigid2d& initial_relative_pose);

  const proto::ConstraintBuilderOptions options_;
  common::ThreadPool* const thread_pool_;
  const scan_matching::CeresScanMatcher2D ceres_scan_matcher_;

  mutable absl::Mutex mutex_;
  std::map<SubmapId, std::shared_ptr<MatcherEntry>> matchers_
      ABSL_GUARDED_BY(mutex_);
  std::map<SubmapId, FixedRatioSampler> samplers_ ABSL_GUARDED_BY(mutex_);
  int num_pending_ ABSL_GUARDED_BY(mutex_) = 0;
  // Order of scheduling, to break ties of equal (submap, node) ids.
  int64_t next_sequence_ ABSL_GUARDED_BY(mutex_) = 0;
  std::vector<std::pair<int64_t, Constraint>> results_ ABSL_GUARDED_BY(mutex_);
  Statistics statistics_ ABSL_GUARDED_BY(mutex_);
};

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_POSE_GRAPH_CONSTRAINT_BUILDER_2D_H_
