#include "common/transform_proto.h"

namespace thermal_slam {
namespace common {

Eigen::Vector2d ToEigen(const proto::Vector2d& vector) {
  return Eigen::Vector2d(vector.x(), vector.y());
}

Eigen::Vector3d ToEigen(const proto::Vector3d& vector) {
  return Eigen::Vector3d(vector.x(), vector.y(), vector.z());
}

Eigen::Quaterniond ToEigen(const proto::Quaterniond& quaternion) {
  Eigen::Quaterniond q(quaternion.w(), quaternion.x(), quaternion.y(),
                       quaternion.z());
  if (q.squaredNorm() == 0.) return Eigen::Quaterniond::Identity();
  return q.normalized();
}

proto::Vector2d ToProto(const Eigen::Vector2d& vector) {
  proto::Vector2d result;
  result.set_x(vector.x());
  result.set_y(vector.y());
  return result;
}

proto::Vector3d ToProto(const Eigen::Vector3d& vector) {
  proto::Vector3d result;
  result.set_x(vector.x());
  result.set_y(vector.y());
  result.set_z(vector.z());
  return result;
}

proto::Quaterniond ToProto(const Eigen::Quaterniond& quaternion) {
  proto::Quaterniond result;
  result.set_w(quaternion.w());
  result.set_x(quaternion.x());
  result.set_y(quaternion.y());
  result.set_z(quaternion.z());
  return result;
}

Rigid2d ToRigid2(const proto::Rigid2d& rigid) {
  return Rigid2d(ToEigen(rigid.translation()), rigid.rotation());
}

Rigid3d ToRigid3(const proto::Rigid3d& rigid) {
  return Rigid3d(ToEigen(rigid.translation()), ToEigen(rigid.rotation()));
}

proto::Rigid2d ToProto(const Rigid2d& rigid) {
  proto::Rigid2d result;
  *result.mutable_translation() = ToProto(rigid.translation());
  result.set_rotation(rigid.rotation().angle());
  return result;
}

proto::Rigid3d ToProto(const Rigid3d& rigid) {
  proto::Rigid3d result;
  *result.mutable_translation() = ToProto(rigid.translation());
  *result.mutable_rotation() = ToProto(rigid.rotation());
  return result;
}

}  // namespace common
}  // namespace thermal_slam
