#include "sensor/imu_gravity.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/options_checks.h"

namespace thermal_slam {
namespace sensor {

absl::Status ValidateImuGravityOptions(
    const proto::ImuGravityOptions& options) {
  return common::FirstError(
      {common::CheckFinite(
           "imu_gravity.",
           {{"max_imu_time_offset_s", options.max_imu_time_offset_s()},
            {"orientation_filter_time_constant_s",
             options.orientation_filter_time_constant_s()},
            {"floor_margin", options.floor_margin()},
            {"floor_margin_per_meter", options.floor_margin_per_meter()},
            {"ceiling_margin", options.ceiling_margin()}},
           /*positive=*/false),
       common::CheckFinite("imu_gravity.",
                           {{"buffer_duration_s", options.buffer_duration_s()}},
                           /*positive=*/true)});
}

GravityEstimator::GravityEstimator(
    const proto::ImuGravityOptions& options,
    const Eigen::Quaterniond& laser_from_imu_rotation)
    : options_(options), laser_from_imu_rotation_(laser_from_imu_rotation) {}

void GravityEstimator::AddImuData(const ImuData& imu_data) {
  if (!entries_.empty() && imu_data.time < entries_.back().time) {
    ++num_out_of_order_readings_;
    return;
  }
  const double norm = imu_data.linear_acceleration.norm();
  if (!std::isfinite(norm) || norm == 0.) {
    ++num_out_of_order_readings_;
    return;
  }
  Eigen::Vector3d up = imu_data.linear_acceleration / norm;
  const double time_constant = options_.orientation_filter_time_constant_s();
  if (time_constant > 0. && !entries_.empty()) {
    // Complementary filter: propagate the previous up vector with the gyro
    // (du/dt = -w x u in the body frame), then pull it towards the
    // accelerometer with weight 1 - exp(-dt / tau).
    const double dt = common::ToSeconds(imu_data.time - entries_.back().time);
    const Eigen::Vector3d rotation_vector = -imu_data.angular_velocity * dt;
    Eigen::Vector3d propagated = entries_.back().up_in_imu;
    if (rotation_vector.norm() > 0.) {
      propagated = Eigen::AngleAxisd(rotation_vector.norm(),
                                     rotation_vector.normalized()) *
                   propagated;
    }
    // While fewer than tau / dt readings are in, a weight of 1 / n makes the
    // estimate the (gyro-propagated) mean of all readings so far, instead of
    // one raw reading decaying over tau: the filter's start is as good as the
    // readings allow, not one sample's noise for seconds.
    const double alpha =
        std::max(1. - std::exp(-dt / time_constant),
                 1. / static_cast<double>(num_filtered_readings_ + 1));
    up = ((1. - alpha) * propagated + alpha * up).normalized();
  }
  ++num_filtered_readings_;
  entries_.push_back(Entry{imu_data.time, up});
  const common::Duration keep =
      common::FromSeconds(options_.buffer_duration_s());
  while (entries_.size() > 2 && entries_.front().time < imu_data.time - keep) {
    entries_.pop_front();
  }
}

std::optional<Eigen::Vector3d> GravityEstimator::UpDirectionAt(
    const common::Time time) const {
  if (entries_.empty()) return std::nullopt;
  // First entry not before 'time'; the nearest is it or the one before.
  auto it = std::lower_bound(
      entries_.begin(), entries_.end(), time,
      [](const Entry& entry, common::Time t) { return entry.time < t; });
  const Entry* nearest = nullptr;
  if (it == entries_.end()) {
    nearest = &entries_.back();
  } else if (it == entries_.begin()) {
    nearest = &*it;
  } else {
    const auto before = std::prev(it);
    nearest = (time - before->time) <= (it->time - time) ? &*before : &*it;
  }
  const common::Duration offset =
      nearest->time > time ? nearest->time - time : time - nearest->time;
  if (offset > common::FromSeconds(options_.max_imu_time_offset_s()))
    return std::nullopt;
  return (laser_from_imu_rotation_ * nearest->up_in_imu).normalized();
}

Eigen::Quaterniond GravityAlignment(const Eigen::Vector3d& up) {
  return Eigen::Quaterniond::FromTwoVectors(up, Eigen::Vector3d::UnitZ());
}

HorizontalProjector::HorizontalProjector(const Eigen::Vector3d& up,
                                         const double min_vertical_offset,
                                         const double max_vertical_offset)
    : up_(up.normalized().cast<float>()),
      alignment_(GravityAlignment(up.normalized()).cast<float>()),
      min_vertical_offset_(static_cast<float>(min_vertical_offset)),
      max_vertical_offset_(static_cast<float>(max_vertical_offset)) {}

std::optional<Eigen::Vector3f> HorizontalProjector::Project(
    const Eigen::Vector3f& point, float* const vertical_offset) const {
  const float vertical = point.dot(up_);
  if (vertical_offset != nullptr) *vertical_offset = vertical;
  if (vertical < min_vertical_offset_ || vertical > max_vertical_offset_) {
    return std::nullopt;
  }
  Eigen::Vector3f projected = alignment_ * (point - vertical * up_);
  projected.z() = 0.f;  // exactly in the plane, despite rounding
  return projected;
}

PointCloud ProjectOntoHorizontalPlane(const PointCloud& points,
                                      const Eigen::Vector3d& up,
                                      const double min_vertical_offset,
                                      const double max_vertical_offset) {
  const HorizontalProjector projector(up, min_vertical_offset,
                                      max_vertical_offset);
  PointCloud result;
  result.reserve(points.size());
  for (const Eigen::Vector3f& point : points) {
    const std::optional<Eigen::Vector3f> projected = projector.Project(point);
    if (projected.has_value()) result.push_back(*projected);
  }
  return result;
}

}  // namespace sensor
}  // namespace thermal_slam
