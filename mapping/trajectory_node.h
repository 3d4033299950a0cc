#ifndef THERMAL_SLAM_MAPPING_TRAJECTORY_NODE_H_
#define THERMAL_SLAM_MAPPING_TRAJECTORY_NODE_H_

#include <memory>

#include "Eigen/Geometry"
#include "common/rigid_transform.h"
#include "common/time.h"
#include "sensor/range_data.h"

namespace thermal_slam {
namespace mapping {

// One accepted scan of local SLAM.
struct TrajectoryNode {
  struct Data {
    common::Time time;
    // Rotation that takes the laser frame to the gravity-aligned frame (z up).
    Eigen::Quaterniond gravity_alignment = Eigen::Quaterniond::Identity();
    // The filtered scan returns in the gravity-aligned frame centred at the
    // laser, projected on the horizontal plane (z = 0): what scan matching
    // uses.
    sensor::PointCloud filtered_gravity_aligned_point_cloud;
    // The denser voxel-filtered returns (trajectory_builder.voxel_filter_size)
    // in the same frame: what plugins (wall extrusion) use.
    sensor::PointCloud gravity_aligned_returns;
    // Pose of the gravity-aligned laser frame in the trajectory's local frame
    // (a planar pose: z = 0, rotation about z).
    common::Rigid3d local_pose;
    // Unit direction (in this node's frame) along which the scan fixed nothing
    // and local SLAM kept the motion prediction (trajectory_builder.
    // prediction_fusion); zero if the scan constrained every direction. Not
    // kept in state files: a loaded node counts as constrained.
    Eigen::Vector2d unconstrained_direction = Eigen::Vector2d::Zero();
  };

  common::Time time() const { return constant_data->time; }

  std::shared_ptr<const Data> constant_data;
  // Pose in the global (map) frame, after pose graph optimisation.
  common::Rigid3d global_pose;
};

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_TRAJECTORY_NODE_H_
