#ifndef THERMAL_SLAM_MAPPING_MAP_FRAME_H_
#define THERMAL_SLAM_MAPPING_MAP_FRAME_H_

// The map frame, the one frame of every output of a run (trajectory.tum, the
// thermal clouds, map.yaml, the node and submap poses of a state file): z up,
// the floor at z = 0, so a laser 0.45 m above the floor has z = 0.45.
//
// Global SLAM works in the laser plane instead: its poses are planar, the laser
// at z = 0 (PoseGraph2D, TrajectoryNode::global_pose). A trajectory's laser
// plane lies its sensors.laser_height_above_floor above the floor; a height of
// 0 means unknown, and then the laser plane is taken as the floor (z = 0).
// MapBuilder::SaveState moves the global poses into the map frame with this
// helper; LoadState drops z again (the pose graph is planar).

#include "common/rigid_transform.h"
#include "proto/sensor_options.pb.h"
#include "proto/transform.pb.h"

namespace thermal_slam {
namespace mapping {

// 'laser_plane_pose' (a pose of global SLAM) in the map frame: its z raised
// by sensors.laser_height_above_floor. Only z changes: x, y and the rotation
// are kept bit for bit, so a state's or trajectory.tum's x, y and heading are
// exactly what SLAM computed.
common::Rigid3d LaserPlaneToMapFrame(const common::Rigid3d& laser_plane_pose,
                                     const proto::SensorSetupOptions& sensors);
// The same for a pose record of a state file (read and written exactly: no
// re-normalised quaternion).
proto::Rigid3d LaserPlaneToMapFrame(const proto::Rigid3d& laser_plane_pose,
                                    const proto::SensorSetupOptions& sensors);

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_MAP_FRAME_H_
