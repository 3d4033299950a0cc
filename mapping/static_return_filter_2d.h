#ifndef THERMAL_SLAM_MAPPING_STATIC_RETURN_FILTER_2D_H_
#define THERMAL_SLAM_MAPPING_STATIC_RETURN_FILTER_2D_H_

#include <cstdint>
#include <deque>
#include <vector>

#include "Eigen/Core"
#include "absl/container/flat_hash_map.h"
#include "common/rigid_transform.h"
#include "proto/filters_options.pb.h"
#include "sensor/range_data.h"

namespace thermal_slam {
namespace mapping {

// Remembers the returns of the last nodes and tells which points of a new scan
// a node seen from at least options.min_baseline() away also hit.
//
// Why: on an uneven floor the laser plane tilts with the robot. It meets the
// floor ahead along a line at a fixed distance from the robot, and it reaches
// a low rail only up to the distance where the plane leaves the rail's height:
// those returns (and the far end of the rail) move with the robot. Matched
// against the submap they pull the pose back onto where the map saw them last;
// inserted they draw a wall the robot drags along, and local SLAM stalls along
// walls that give no other constraint. A static surface is hit at the same
// place from different positions; a moving return is not.
//
// Until some remembered node is min_baseline away (the start, turning on the
// spot) nothing can be judged and every point counts as confirmed.
//
// A return low enough to be the floor (ImuGravityOptions.floor_margin) is
// also judged by OnStructureIndices: it stands on a structure if a node saw a
// higher return in the same place, e.g. a column whose foot it hit.
class StaticReturnFilter2D {
 public:
  // CHECKs the options (programmer error: they come validated from Lua).
  explicit StaticReturnFilter2D(
      const proto::StaticReturnFilterOptions& options);

  // The indices (ascending) of the 'points' (in the frame that
  // 'local_from_points' maps to the local frame, from whose origin they were
  // seen) that a remembered node at least min_baseline away hit too, within
  // one cell of match_radius. All finite points if no remembered node is that
  // far. Non-finite points are never confirmed.
  std::vector<int> ConfirmedIndices(const common::Rigid2d& local_from_points,
                                    const sensor::PointCloud& points) const;

  // The indices (ascending) of the 'points' (as for ConfirmedIndices) that a
  // remembered node at least min_baseline away hit with a return that was not
  // low (see Remember), within one cell of match_radius. None while no
  // remembered node is that far.
  std::vector<int> OnStructureIndices(const common::Rigid2d& local_from_points,
                                      const sensor::PointCloud& points) const;

  // Remembers a node's 'returns' (local frame) seen from 'origin' and forgets
  // nodes beyond the history. 'low' is empty or marks the returns low enough
  // to be the floor: they confirm (ConfirmedIndices) but do not show a
  // structure (OnStructureIndices).
  void Remember(const Eigen::Vector2f& origin,
                const sensor::PointCloud& returns,
                const std::vector<char>& low = {});

  int num_remembered_nodes() const { return static_cast<int>(nodes_.size()); }

 private:
  struct RememberedNode {
    int64_t sequence;
    Eigen::Vector2f origin;
    double travel;               // distance driven since the first node (m)
    std::vector<int64_t> cells;  // distinct cells hit, see CellOf()
    std::vector<int64_t> structure_cells;  // those hit by a return not low
  };
  using NodesByCell = absl::flat_hash_map<int64_t, std::vector<int64_t>>;

  int64_t CellOf(const Eigen::Vector2f& point, int dx, int dy) const;
  // Which remembered nodes are min_baseline from 'origin', and if any is.
  bool FarEnoughNodes(const Eigen::Vector2f& origin,
                      std::vector<char>* far_enough) const;
  // The indices of 'points' near cells of far enough nodes in 'nodes_by_cell';
  // every finite point if 'all_if_none_far' and none is far enough.
  std::vector<int> IndicesNear(const NodesByCell& nodes_by_cell,
                               const common::Rigid2d& local_from_points,
                               const sensor::PointCloud& points,
                               bool all_if_none_far) const;
  bool IsConfirmed(const NodesByCell& nodes_by_cell,
                   const Eigen::Vector2f& point,
                   const std::vector<char>& far_enough,
                   std::vector<int64_t>* confirming) const;
  // Distinct cells of the finite 'returns', only those not 'low' if asked.
  std::vector<int64_t> DistinctCells(const sensor::PointCloud& returns,
                                     const std::vector<char>& low,
                                     bool only_not_low) const;
  void Forget();
  // Removes the oldest remembered node, which hit 'cells', from
  // 'nodes_by_cell'.
  static void ForgetCells(const std::vector<int64_t>& cells,
                          NodesByCell* nodes_by_cell);

  const proto::StaticReturnFilterOptions options_;
  std::deque<RememberedNode> nodes_;
  // Cell -> sequence numbers of the remembered nodes that hit it, ascending:
  // with any return, with a return not low.
  NodesByCell nodes_by_cell_;
  NodesByCell nodes_by_structure_cell_;
  int64_t next_sequence_ = 0;
};

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_STATIC_RETURN_FILTER_2D_H_
