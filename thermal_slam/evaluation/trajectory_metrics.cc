#include "thermal_slam/evaluation/trajectory_metrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "absl/strings/str_cat.h"
#include "common/math.h"

namespace thermal_slam {
namespace evaluation {
namespace {

bool ByTime(const io::TimedPose& a, const io::TimedPose& b) {
  return a.time < b.time;
}

// The index of the pose nearest in time to 't' in a time-sorted list.
size_t NearestIndex(const std::vector<io::TimedPose>& poses, common::Time t) {
  const auto it = std::lower_bound(poses.begin(), poses.end(),
                                   io::TimedPose{t, {}}, ByTime);
  if (it == poses.end()) return poses.size() - 1;
  if (it == poses.begin()) return 0;
  const auto before = std::prev(it);
  return static_cast<size_t>((t - before->time <= it->time - t ? before : it) -
                             poses.begin());
}

std::vector<double> Squares(const std::vector<double>& values) {
  std::vector<double> squares;
  squares.reserve(values.size());
  for (const double value : values) squares.push_back(value * value);
  return squares;
}

}  // namespace

ErrorStatistics ComputeStatistics(std::vector<double> errors) {
  ErrorStatistics statistics;
  statistics.count = static_cast<int>(errors.size());
  if (errors.empty()) return statistics;
  const double n = static_cast<double>(errors.size());
  statistics.mean = std::accumulate(errors.begin(), errors.end(), 0.) / n;
  double squares = 0.;
  double deviations = 0.;
  for (const double e : errors) {
    squares += e * e;
    deviations += common::Pow2(e - statistics.mean);
    statistics.max = std::max(statistics.max, e);
  }
  statistics.rmse = std::sqrt(squares / n);
  statistics.standard_deviation = std::sqrt(deviations / n);
  std::sort(errors.begin(), errors.end());
  statistics.median =
      errors.size() % 2 == 1
          ? errors[errors.size() / 2]
          : 0.5 * (errors[errors.size() / 2 - 1] + errors[errors.size() / 2]);
  return statistics;
}

absl::StatusOr<AbsoluteTrajectoryError> ComputeAbsoluteTrajectoryError(
    const std::vector<io::TimedPose>& estimate,
    const std::vector<io::TimedPose>& ground_truth,
    const double max_interpolation_gap_s) {
  std::vector<io::TimedPose> truth = ground_truth;
  std::sort(truth.begin(), truth.end(), ByTime);
  if (truth.size() < 2)
    return absl::InvalidArgumentError("ground truth has < 2 poses");
  // Pairs (estimate, interpolated truth).
  std::vector<std::pair<common::Rigid2d, common::Rigid2d>> pairs;
  for (const io::TimedPose& pose : estimate) {
    const auto it = std::lower_bound(truth.begin(), truth.end(), pose, ByTime);
    if (it == truth.end() || it == truth.begin()) {
      if (it != truth.end() && it->time == pose.time) {
        pairs.emplace_back(pose.pose.ToRigid2(), it->pose.ToRigid2());
      }
      continue;
    }
    const io::TimedPose& after = *it;
    const io::TimedPose& before = *std::prev(it);
    const double gap = common::ToSeconds(after.time - before.time);
    if (gap > max_interpolation_gap_s) continue;
    const double f =
        gap > 0. ? common::ToSeconds(pose.time - before.time) / gap : 0.;
    pairs.emplace_back(
        pose.pose.ToRigid2(),
        common::Interpolate(before.pose, after.pose, f).ToRigid2());
  }
  if (pairs.size() < 2) {
    return absl::InvalidArgumentError(absl::StrCat(
        "only ", pairs.size(),
        " estimated poses lie within the ground truth's time span"));
  }
  // Closed-form 2D rigid alignment: minimise sum |R p_i + t - q_i|^2.
  Eigen::Vector2d mean_p = Eigen::Vector2d::Zero();
  Eigen::Vector2d mean_q = Eigen::Vector2d::Zero();
  for (const auto& [p, q] : pairs) {
    mean_p += p.translation();
    mean_q += q.translation();
  }
  mean_p /= static_cast<double>(pairs.size());
  mean_q /= static_cast<double>(pairs.size());
  double sin_sum = 0.;
  double cos_sum = 0.;
  for (const auto& [p, q] : pairs) {
    const Eigen::Vector2d a = p.translation() - mean_p;
    const Eigen::Vector2d b = q.translation() - mean_q;
    cos_sum += a.dot(b);
    sin_sum += a.x() * b.y() - a.y() * b.x();
  }
  const double angle = std::atan2(sin_sum, cos_sum);
  const Eigen::Rotation2Dd rotation(angle);
  const common::Rigid2d alignment(mean_q - rotation * mean_p, angle);
  std::vector<double> translation_errors;
  std::vector<double> rotation_errors;
  for (const auto& [p, q] : pairs) {
    const common::Rigid2d aligned = alignment * p;
    translation_errors.push_back(
        (aligned.translation() - q.translation()).norm());
    rotation_errors.push_back(std::abs(common::NormalizeAngleDifference(
        aligned.rotation().angle() - q.rotation().angle())));
  }
  AbsoluteTrajectoryError result;
  result.squared_translation = ComputeStatistics(Squares(translation_errors));
  result.squared_rotation = ComputeStatistics(Squares(rotation_errors));
  result.translation = ComputeStatistics(std::move(translation_errors));
  result.rotation = ComputeStatistics(std::move(rotation_errors));
  result.alignment = alignment;
  return result;
}

absl::StatusOr<RelationsError> ComputeRelationsError(
    const std::vector<io::TimedPose>& estimate,
    const std::vector<io::Relation>& relations,
    const double max_time_difference_s) {
  std::vector<io::TimedPose> poses = estimate;
  std::sort(poses.begin(), poses.end(), ByTime);
  if (poses.empty())
    return absl::InvalidArgumentError("the estimate has no poses");
  const common::Duration tolerance = common::FromSeconds(max_time_difference_s);
  const auto near = [&](const io::TimedPose& pose, common::Time t) {
    return (pose.time > t ? pose.time - t : t - pose.time) <= tolerance;
  };
  RelationsError result;
  std::vector<double> translation, rotation, squared_translation,
      squared_rotation;
  for (const io::Relation& relation : relations) {
    const io::TimedPose& x1 = poses[NearestIndex(poses, relation.time1)];
    const io::TimedPose& x2 = poses[NearestIndex(poses, relation.time2)];
    if (!near(x1, relation.time1) || !near(x2, relation.time2)) {
      ++result.num_relations_unmatched;
      continue;
    }
    const common::Rigid2d estimated =
        x1.pose.ToRigid2().inverse() * x2.pose.ToRigid2();
    const common::Rigid2d error =
        relation.relative_pose.ToRigid2().inverse() * estimated;
    const double e_t = error.translation().norm();
    const double e_r = std::abs(error.normalized_angle());
    translation.push_back(e_t);
    rotation.push_back(e_r);
    squared_translation.push_back(e_t * e_t);
    squared_rotation.push_back(e_r * e_r);
  }
  if (translation.empty()) {
    return absl::InvalidArgumentError(
        "no relation matches the estimate's stamps (wrong log or time base?)");
  }
  result.translation = ComputeStatistics(std::move(translation));
  result.rotation = ComputeStatistics(std::move(rotation));
  result.squared_translation =
      ComputeStatistics(std::move(squared_translation));
  result.squared_rotation = ComputeStatistics(std::move(squared_rotation));
  return result;
}

}  // namespace evaluation
}  // namespace thermal_slam
