#ifndef THERMAL_SLAM_COMMON_RIGID_TRANSFORM_H_
#define THERMAL_SLAM_COMMON_RIGID_TRANSFORM_H_

#include <cmath>
#include <ostream>
#include <string>

#include "Eigen/Core"
#include "Eigen/Geometry"
#include "common/math.h"

namespace thermal_slam {
namespace common {

// A rigid transform in the plane: x -> R(theta) x + t. Naming convention as in
// Cartographer: `a_from_b` maps coordinates in frame b into frame a, so
// `map_from_laser * point_in_laser` is the point in the map.
template <typename FloatType>
class Rigid2 {
 public:
  using Vector = Eigen::Matrix<FloatType, 2, 1>;
  using Rotation2D = Eigen::Rotation2D<FloatType>;

  Rigid2() : translation_(Vector::Zero()), rotation_(FloatType(0)) {}
  Rigid2(const Vector& translation, const Rotation2D& rotation)
      : translation_(translation), rotation_(rotation) {}
  Rigid2(const Vector& translation, FloatType angle)
      : translation_(translation), rotation_(angle) {}

  static Rigid2 Identity() { return Rigid2(); }
  static Rigid2 Translation(const Vector& t) { return Rigid2(t, FloatType(0)); }
  static Rigid2 Rotation(FloatType angle) {
    return Rigid2(Vector::Zero(), angle);
  }

  template <typename OtherType>
  Rigid2<OtherType> cast() const {
    return Rigid2<OtherType>(translation_.template cast<OtherType>(),
                             static_cast<OtherType>(rotation_.angle()));
  }

  const Vector& translation() const { return translation_; }
  Rotation2D rotation() const { return rotation_; }
  // The rotation angle normalized to [-pi, pi].
  FloatType normalized_angle() const {
    return NormalizeAngleDifference(rotation_.angle());
  }

  Rigid2 inverse() const {
    const Rotation2D inverse_rotation = rotation_.inverse();
    return Rigid2(-(inverse_rotation * translation_), inverse_rotation);
  }

 private:
  Vector translation_;
  Rotation2D rotation_;
};

template <typename FloatType>
Rigid2<FloatType> operator*(const Rigid2<FloatType>& lhs,
                            const Rigid2<FloatType>& rhs) {
  return Rigid2<FloatType>(
      lhs.rotation() * rhs.translation() + lhs.translation(),
      NormalizeAngleDifference(lhs.rotation().angle() +
                               rhs.rotation().angle()));
}

template <typename FloatType>
typename Rigid2<FloatType>::Vector operator*(
    const Rigid2<FloatType>& rigid,
    const typename Rigid2<FloatType>::Vector& point) {
  return rigid.rotation() * point + rigid.translation();
}

using Rigid2d = Rigid2<double>;
using Rigid2f = Rigid2<float>;

// A rigid transform in space: x -> q x + t, q a unit quaternion.
template <typename FloatType>
class Rigid3 {
 public:
  using Vector = Eigen::Matrix<FloatType, 3, 1>;
  using Quaternion = Eigen::Quaternion<FloatType>;
  using AngleAxis = Eigen::AngleAxis<FloatType>;

  Rigid3() : translation_(Vector::Zero()), rotation_(Quaternion::Identity()) {}
  Rigid3(const Vector& translation, const Quaternion& rotation)
      : translation_(translation), rotation_(rotation) {}
  Rigid3(const Vector& translation, const AngleAxis& rotation)
      : translation_(translation), rotation_(rotation) {}

  static Rigid3 Identity() { return Rigid3(); }
  static Rigid3 Translation(const Vector& t) {
    return Rigid3(t, Quaternion::Identity());
  }
  static Rigid3 Rotation(const Quaternion& q) {
    return Rigid3(Vector::Zero(), q);
  }
  static Rigid3 Rotation(const AngleAxis& a) {
    return Rigid3(Vector::Zero(), a);
  }
  // Roll about x, then pitch about y, then yaw about z (extrinsic), i.e.
  // R = Rz(yaw) * Ry(pitch) * Rx(roll).
  static Rigid3 FromRollPitchYaw(const Vector& translation, FloatType roll,
                                 FloatType pitch, FloatType yaw) {
    const Quaternion q = AngleAxis(yaw, Vector::UnitZ()) *
                         AngleAxis(pitch, Vector::UnitY()) *
                         AngleAxis(roll, Vector::UnitX());
    return Rigid3(translation, q);
  }
  // Lifts a planar transform into space (rotation about z).
  static Rigid3 FromRigid2(const Rigid2<FloatType>& rigid2) {
    return Rigid3(Vector(rigid2.translation().x(), rigid2.translation().y(), 0),
                  AngleAxis(rigid2.rotation().angle(), Vector::UnitZ()));
  }

  template <typename OtherType>
  Rigid3<OtherType> cast() const {
    return Rigid3<OtherType>(translation_.template cast<OtherType>(),
                             rotation_.template cast<OtherType>());
  }

  const Vector& translation() const { return translation_; }
  const Quaternion& rotation() const { return rotation_; }

  Rigid3 inverse() const {
    const Quaternion rotation = rotation_.conjugate();
    return Rigid3(-(rotation * translation_), rotation);
  }

  // Yaw of the rotation about z (the heading of a planar pose).
  FloatType yaw() const {
    const Quaternion& q = rotation_;
    return std::atan2(
        FloatType(2) * (q.w() * q.z() + q.x() * q.y()),
        FloatType(1) - FloatType(2) * (q.y() * q.y() + q.z() * q.z()));
  }
  // Projects onto the plane: x, y and yaw.
  Rigid2<FloatType> ToRigid2() const {
    return Rigid2<FloatType>(translation_.template head<2>(), yaw());
  }

  bool IsValid() const {
    return !std::isnan(translation_.x()) && !std::isnan(translation_.y()) &&
           !std::isnan(translation_.z()) &&
           std::abs(FloatType(1) - rotation_.norm()) < FloatType(1e-3);
  }

 private:
  Vector translation_;
  Quaternion rotation_;
};

template <typename FloatType>
Rigid3<FloatType> operator*(const Rigid3<FloatType>& lhs,
                            const Rigid3<FloatType>& rhs) {
  return Rigid3<FloatType>(
      lhs.rotation() * rhs.translation() + lhs.translation(),
      (lhs.rotation() * rhs.rotation()).normalized());
}

template <typename FloatType>
typename Rigid3<FloatType>::Vector operator*(
    const Rigid3<FloatType>& rigid,
    const typename Rigid3<FloatType>::Vector& point) {
  return rigid.rotation() * point + rigid.translation();
}

using Rigid3d = Rigid3<double>;
using Rigid3f = Rigid3<float>;

// Interpolation at fraction 'f' in [0, 1] between 'start' (f = 0) and 'end' (f
// = 1): linear in translation, shortest-path in rotation (slerp in 3D).
Rigid2d Interpolate(const Rigid2d& start, const Rigid2d& end, double f);
Rigid3d Interpolate(const Rigid3d& start, const Rigid3d& end, double f);

std::string ToString(const Rigid2d& rigid);
std::string ToString(const Rigid3d& rigid);
std::ostream& operator<<(std::ostream& os, const Rigid2d& rigid);
std::ostream& operator<<(std::ostream& os, const Rigid3d& rigid);

}  // namespace common
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_COMMON_RIGID_TRANSFORM_H_
