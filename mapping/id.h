#ifndef THERMAL_SLAM_MAPPING_ID_H_
#define THERMAL_SLAM_MAPPING_ID_H_

#include <ostream>
#include <tuple>

namespace thermal_slam {
namespace mapping {

// A trajectory node: the 'node_index'-th accepted scan of trajectory
// 'trajectory_id'.
struct NodeId {
  int trajectory_id = 0;
  int node_index = 0;

  bool operator==(const NodeId& other) const {
    return std::tie(trajectory_id, node_index) ==
           std::tie(other.trajectory_id, other.node_index);
  }
  bool operator!=(const NodeId& other) const { return !operator==(other); }
  bool operator<(const NodeId& other) const {
    return std::tie(trajectory_id, node_index) <
           std::tie(other.trajectory_id, other.node_index);
  }
};

// The 'submap_index'-th submap of trajectory 'trajectory_id'.
struct SubmapId {
  int trajectory_id = 0;
  int submap_index = 0;

  bool operator==(const SubmapId& other) const {
    return std::tie(trajectory_id, submap_index) ==
           std::tie(other.trajectory_id, other.submap_index);
  }
  bool operator!=(const SubmapId& other) const { return !operator==(other); }
  bool operator<(const SubmapId& other) const {
    return std::tie(trajectory_id, submap_index) <
           std::tie(other.trajectory_id, other.submap_index);
  }
};

inline std::ostream& operator<<(std::ostream& os, const NodeId& id) {
  return os << "(" << id.trajectory_id << ", " << id.node_index << ")";
}
inline std::ostream& operator<<(std::ostream& os, const SubmapId& id) {
  return os << "(" << id.trajectory_id << ", " << id.submap_index << ")";
}

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_ID_H_
