#ifndef THERMAL_SLAM_COMMON_TRANSFORM_PROTO_H_
#define THERMAL_SLAM_COMMON_TRANSFORM_PROTO_H_

#include "Eigen/Core"
#include "common/rigid_transform.h"
#include "proto/transform.pb.h"

namespace thermal_slam {
namespace common {

// Conversions between Eigen/rigid types and their protos
// (proto/transform.proto).
Eigen::Vector2d ToEigen(const proto::Vector2d& vector);
Eigen::Vector3d ToEigen(const proto::Vector3d& vector);
// Normalizes; an all-zero proto quaternion (the proto default) is the identity.
Eigen::Quaterniond ToEigen(const proto::Quaterniond& quaternion);
proto::Vector2d ToProto(const Eigen::Vector2d& vector);
proto::Vector3d ToProto(const Eigen::Vector3d& vector);
proto::Quaterniond ToProto(const Eigen::Quaterniond& quaternion);

Rigid2d ToRigid2(const proto::Rigid2d& rigid);
Rigid3d ToRigid3(const proto::Rigid3d& rigid);
proto::Rigid2d ToProto(const Rigid2d& rigid);
proto::Rigid3d ToProto(const Rigid3d& rigid);

}  // namespace common
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_COMMON_TRANSFORM_PROTO_H_
