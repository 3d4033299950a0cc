#include "common/rigid_transform.h"

#include "absl/strings/str_format.h"

namespace thermal_slam {
namespace common {

Rigid2d Interpolate(const Rigid2d& start, const Rigid2d& end, const double f) {
  const Eigen::Vector2d translation =
      start.translation() + f * (end.translation() - start.translation());
  const double delta = NormalizeAngleDifference(end.rotation().angle() -
                                                start.rotation().angle());
  return Rigid2d(translation, NormalizeAngleDifference(
                                  start.rotation().angle() + f * delta));
}

Rigid3d Interpolate(const Rigid3d& start, const Rigid3d& end, const double f) {
  const Eigen::Vector3d translation =
      start.translation() + f * (end.translation() - start.translation());
  return Rigid3d(translation, start.rotation().slerp(f, end.rotation()));
}

std::string ToString(const Rigid2d& rigid) {
  return absl::StrFormat("{ t: [%g, %g], r: [%g] }", rigid.translation().x(),
                         rigid.translation().y(), rigid.rotation().angle());
}

std::string ToString(const Rigid3d& rigid) {
  const Eigen::Quaterniond& q = rigid.rotation();
  return absl::StrFormat("{ t: [%g, %g, %g], q: [%g, %g, %g, %g] }",
                         rigid.translation().x(), rigid.translation().y(),
                         rigid.translation().z(), q.w(), q.x(), q.y(), q.z());
}

std::ostream& operator<<(std::ostream& os, const Rigid2d& rigid) {
  return os << ToString(rigid);
}

std::ostream& operator<<(std::ostream& os, const Rigid3d& rigid) {
  return os << ToString(rigid);
}

}  // namespace common
}  // namespace thermal_slam
