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

  // Remembers a node's 'returns' (local frame) seen from 'origin' and forgets
  // nodes beyond the history.
  void Remember(const Eigen::Vector2f& origin,
                const sensor::PointCloud& returns);

  int num_remembered_nodes() const { return static_cast<int>(nodes_.size()); }

 private:
  struct RememberedNode {
    int64_t sequence;
    Eigen::Vector2f origin;
    double travel;               // distance driven since the first node (m)
    std::vector<int64_t> cells;  // distinct cells hit, see CellOf()
  };

  int64_t CellOf(const Eigen::Vector2f& point, int dx, int dy) const;
  bool IsConfirmed(const Eigen::Vector2f& point,
                   const std::vector<char>& far_enough,
                   std::vector<int64_t>* confirming) const;
  void Forget();

  const proto::StaticReturnFilterOptions options_;
  std::deque<RememberedNode> nodes_;
  // Cell -> sequence numbers of the remembered nodes that hit it, ascending.
  absl::flat_hash_map<int64_t, std::vector<int64_t>> nodes_by_cell_;
  int64_t next_sequence_ = 0;
};

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_STATIC_RETURN_FILTER_2D_H_
