#include "thermal_slam/thermal/thermal_odometry.h"

#include <cmath>
#include <limits>

namespace thermal_slam {
namespace thermal {
namespace {

// The cost of one shift: the variance of the temperature differences.
struct ShiftCost {
  double variance = std::numeric_limits<double>::infinity();
  int num_points = 0;
};

ShiftCost CostAt(const std::vector<const TexturePoint*>& points,
                 const WallTextureMap& map, const Eigen::Vector3f& offset) {
  double sum = 0.;
  double sum_squares = 0.;
  int n = 0;
  for (const TexturePoint* point : points) {
    const std::optional<float> seen = map.Lookup(point->position + offset);
    if (!seen.has_value()) continue;
    const double difference = point->temperature - *seen;
    sum += difference;
    sum_squares += difference * difference;
    ++n;
  }
  ShiftCost cost;
  cost.num_points = n;
  if (n > 0) cost.variance = sum_squares / n - (sum / n) * (sum / n);
  return cost;
}

}  // namespace

std::optional<AlongRegistration> RegisterAlong(
    const std::vector<TexturePoint>& points,
    const std::vector<Eigen::Vector2f>& normals, const WallTextureMap& map,
    const Eigen::Vector2d& direction,
    const proto::ThermalOdometryOptions& options) {
  const Eigen::Vector2f along = direction.normalized().cast<float>();
  // Points on walls along the direction, thinned evenly to max_points.
  std::vector<const TexturePoint*> usable;
  for (size_t i = 0; i < points.size(); ++i) {
    if (std::abs(normals[i].dot(along)) <= 0.5f) usable.push_back(&points[i]);
  }
  const size_t stride =
      usable.size() > static_cast<size_t>(options.max_points())
          ? (usable.size() + options.max_points() - 1) / options.max_points()
          : 1;
  std::vector<const TexturePoint*> used;
  for (size_t i = 0; i < usable.size(); i += stride) used.push_back(usable[i]);

  const int num_steps = static_cast<int>(
      std::floor(options.search_half_width() / options.search_step()));
  if (num_steps < 1) return std::nullopt;
  std::vector<ShiftCost> costs;
  int best = -1;
  for (int k = -num_steps; k <= num_steps; ++k) {
    const float s = static_cast<float>(k * options.search_step());
    costs.push_back(CostAt(used, map, Eigen::Vector3f(s * along.x(),
                                                      s * along.y(), 0.f)));
    if (costs.back().num_points < options.min_points()) return std::nullopt;
    if (best < 0 || costs.back().variance < costs[best].variance) {
      best = static_cast<int>(costs.size()) - 1;
    }
  }
  if (best == 0 || best == static_cast<int>(costs.size()) - 1) {
    return std::nullopt;
  }
  const double left = costs[best - 1].variance;
  const double centre = costs[best].variance;
  const double right = costs[best + 1].variance;
  const double step = options.search_step();
  const double curvature = (left - 2. * centre + right) / (step * step);
  if (!(curvature > 0.)) return std::nullopt;
  AlongRegistration result;
  result.shift = (best - num_steps) * step +
                 0.5 * step * (left - right) / (left - 2. * centre + right);
  result.num_points = costs[best].num_points;
  result.shift_stddev =
      std::sqrt(2. * std::max(centre, 1e-12) / (result.num_points * curvature));
  return result;
}

}  // namespace thermal
}  // namespace thermal_slam
