#ifndef THERMAL_SLAM_THERMAL_SLAM_STATE_STATE_MCAP_H_
#define THERMAL_SLAM_THERMAL_SLAM_STATE_STATE_MCAP_H_

#include <string>

#include "absl/status/status.h"
#include "thermal_slam/state/state_file.h"

namespace thermal_slam {
namespace state {

// Writes a state's results as ROS 2 messages into one MCAP file (zstd
// chunks), in the map frame ("map") of the other outputs:
//   /trajectory   geometry_msgs/msg/PoseStamped, the scan poses of the newest
//                 trajectory (trajectory.tum), each at its scan's stamp
//   /map          nav_msgs/msg/OccupancyGrid, map.pgm as occupancy 0/100/-1
//                 (map_server's thresholds), rows from the origin up, stamped
//                 at the last scan
//   /thermal_map  sensor_msgs/msg/PointCloud2 with float32 x, y, z and
//                 temperature (degC), the thermal map of thermal_map.ply, when
//                 the options have the thermal plugin enabled
absl::Status WriteStateMcap(const SavedState& state, const std::string& path);

}  // namespace state
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_STATE_STATE_MCAP_H_
