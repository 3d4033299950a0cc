#include "thermal_slam/thermal/thermal_residual.h"

#include <cmath>
#include <limits>

#include "Eigen/Dense"
#include "glog/logging.h"

namespace thermal_slam {
namespace thermal {
namespace {

// Points per k-d tree leaf. An index serves a few hundred queries of a cloud
// of thousands of points and lives for one optimisation, so building it is
// most of its cost: larger leaves build faster (nanoflann's default is 10).
constexpr size_t kLeafSize = 32;

}  // namespace

ThermalCloudIndex::ThermalCloudIndex(std::shared_ptr<const ThermalCloud> cloud,
                                     const double temperature_scale,
                                     const int gradient_neighbours)
    : cloud_(std::move(cloud)),
      temperature_scale_(temperature_scale),
      gradient_neighbours_(gradient_neighbours) {
  const std::vector<ThermalPoint>& points = cloud_->points;
  features_.reserve(points.size());
  for (const ThermalPoint& p : points) {
    features_.emplace_back(
        p.position.x(), p.position.y(), p.position.z(),
        static_cast<float>(temperature_scale_) * p.temperature);
  }
  if (points.empty()) return;
  adaptor_ = std::make_unique<Adaptor>(Adaptor{&features_});
  // The constructor builds the index.
  tree_ = std::make_unique<Tree>(
      4, *adaptor_, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize));
}

const Eigen::Vector3d& ThermalCloudIndex::gradient(const int i) const {
  if (gradients_.empty()) {
    gradients_.assign(cloud_->points.size(), Eigen::Vector3d::Zero());
    has_gradient_.assign(cloud_->points.size(), false);
  }
  if (!has_gradient_[i]) {
    gradients_[i] = FitGradient(i);
    has_gradient_[i] = true;
  }
  return gradients_[i];
}

// Gradient in the wall plane: T ~ T_b + alpha * (t . dp) + beta * dz, a
// least-squares fit over the gradient_neighbours nearest points (positions).
Eigen::Vector3d ThermalCloudIndex::FitGradient(const int i) const {
  if (gradient_neighbours_ < 3) return Eigen::Vector3d::Zero();
  const std::vector<ThermalPoint>& points = cloud_->points;
  const size_t k =
      std::min(points.size(), static_cast<size_t>(gradient_neighbours_) + 1);
  std::vector<uint32_t> indices(k);
  std::vector<float> distances(k);
  const ThermalPoint& b = points[i];
  const size_t found = position_tree().knnSearch(
      b.position.data(), k, indices.data(), distances.data());
  const Eigen::Vector3d tangent(-b.normal.y(), b.normal.x(), 0.);
  Eigen::Matrix2d normal_matrix = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  for (size_t n = 0; n < found; ++n) {
    if (indices[n] == static_cast<uint32_t>(i)) continue;
    const ThermalPoint& q = points[indices[n]];
    const Eigen::Vector3d dp = (q.position - b.position).cast<double>();
    const Eigen::Vector2d basis(tangent.dot(dp), dp.z());
    normal_matrix += basis * basis.transpose();
    rhs += basis * (q.temperature - b.temperature);
  }
  // Rank-deficient neighbourhoods (one column) get no gradient across it.
  const Eigen::Vector2d coefficients =
      normal_matrix.completeOrthogonalDecomposition().solve(rhs);
  if (!coefficients.allFinite()) return Eigen::Vector3d::Zero();
  return coefficients.x() * tangent +
         coefficients.y() * Eigen::Vector3d::UnitZ();
}

ThermalCloudIndex::~ThermalCloudIndex() = default;

const ThermalCloudIndex::PositionTree& ThermalCloudIndex::position_tree()
    const {
  if (position_tree_ == nullptr) {
    position_adaptor_ =
        std::make_unique<PositionAdaptor>(PositionAdaptor{&cloud_->points});
    position_tree_ = std::make_unique<PositionTree>(
        3, *position_adaptor_,
        nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize));
  }
  return *position_tree_;
}

std::optional<int> ThermalCloudIndex::FindNearestPosition(
    const Eigen::Vector3d& p, const double max_distance) const {
  if (cloud_->points.empty()) return std::nullopt;
  const Eigen::Vector3f query = p.cast<float>();
  uint32_t index = 0;
  float distance_squared = 0.f;
  if (position_tree().knnSearch(query.data(), 1, &index, &distance_squared) !=
      1) {
    return std::nullopt;
  }
  if (distance_squared > max_distance * max_distance) return std::nullopt;
  return static_cast<int>(index);
}

std::optional<int> ThermalCloudIndex::FindNearest(
    const Eigen::Vector3d& p, const double temperature,
    const double max_distance) const {
  if (tree_ == nullptr) return std::nullopt;
  const Eigen::Vector4f query(
      static_cast<float>(p.x()), static_cast<float>(p.y()),
      static_cast<float>(p.z()),
      static_cast<float>(temperature_scale_ * temperature));
  uint32_t index = 0;
  float distance_squared = 0.f;
  if (tree_->knnSearch(query.data(), 1, &index, &distance_squared) != 1) {
    return std::nullopt;
  }
  if (distance_squared > max_distance * max_distance) return std::nullopt;
  return static_cast<int>(index);
}

double FindOffsetAlong(const std::vector<ThermalPoint>& points,
                       const common::Rigid2d& j_from_i,
                       const Eigen::Vector2d& direction,
                       const ThermalCloudIndex& index,
                       const OffsetSearchOptions& options) {
  CHECK_GT(options.step, 0.);
  const int num_steps =
      static_cast<int>(std::floor(options.window / options.step + 0.5));
  double best_offset = 0.;
  double best_score = std::numeric_limits<double>::infinity();
  for (int s = 0; s <= 2 * num_steps; ++s) {
    // 0, +step, -step, +2 step, ...: ties keep the smaller offset.
    const int k = (s + 1) / 2 * (s % 2 == 1 ? 1 : -1);
    const double offset = k * options.step;
    double sum = 0.;
    int num_partners = 0;
    for (const ThermalPoint& a : points) {
      const Eigen::Vector2d a_in_j =
          j_from_i * a.position.head<2>().cast<double>() + offset * direction;
      const std::optional<int> b = index.FindNearestPosition(
          Eigen::Vector3d(a_in_j.x(), a_in_j.y(), a.position.z()),
          options.radius);
      if (!b.has_value()) continue;
      sum += std::abs(index.cloud().points[*b].temperature - a.temperature);
      ++num_partners;
    }
    if (num_partners < options.min_partners) continue;
    const double score = sum / num_partners;
    if (score < best_score) {
      best_score = score;
      best_offset = offset;
    }
  }
  return best_offset;
}

}  // namespace thermal
}  // namespace thermal_slam
