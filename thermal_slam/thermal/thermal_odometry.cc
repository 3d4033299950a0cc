#include "thermal_slam/thermal/thermal_odometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace thermal_slam {
namespace thermal {
namespace {

// The cost of one shift: the variance of the temperature differences.
struct ShiftCost {
  double variance = std::numeric_limits<double>::infinity();
  int num_points = 0;
};

// The temperature differences T_i - map(p_i + s_k * direction) of a frame's
// points at the window's shifts s_k = k * step, k in [-num_steps,
// num_steps], NaN where the map holds no value: looked up once, point by
// point (neighbouring shifts share voxels), for the frame and its two halves.
class ShiftedDifferences {
 public:
  ShiftedDifferences(const std::vector<const TexturePoint*>& points,
                     const WallTextureMap& map, const Eigen::Vector2f& along,
                     const double step, const int num_steps)
      : step_(step), num_steps_(num_steps), rows_(2 * num_steps + 1) {
    std::vector<Eigen::Vector3f> offsets;
    for (int k = -num_steps; k <= num_steps; ++k) {
      const float s = static_cast<float>(k * step);
      offsets.emplace_back(s * along.x(), s * along.y(), 0.f);
    }
    for (std::vector<float>& row : rows_) row.reserve(points.size());
    std::vector<std::optional<float>> seen;
    for (const TexturePoint* point : points) {
      map.LookupAtOffsets(point->position, offsets, &seen);
      for (size_t k = 0; k < rows_.size(); ++k) {
        rows_[k].push_back(seen[k].has_value()
                               ? point->temperature - *seen[k]
                               : std::numeric_limits<float>::quiet_NaN());
      }
    }
  }

  int num_steps() const { return num_steps_; }
  double step() const { return step_; }
  // Row k in [-num_steps, num_steps], one difference per point.
  const std::vector<float>& Row(const int k) const {
    return rows_[k + num_steps_];
  }

 private:
  const double step_;
  const int num_steps_;
  std::vector<std::vector<float>> rows_;
};

// The cost of the points 'indices' (in that order) in 'row'.
ShiftCost CostAt(const std::vector<float>& row,
                 const std::vector<int>& indices) {
  double sum = 0.;
  double sum_squares = 0.;
  int n = 0;
  for (const int i : indices) {
    if (std::isnan(row[i])) continue;
    const double difference = row[i];
    sum += difference;
    sum_squares += difference * difference;
    ++n;
  }
  ShiftCost cost;
  cost.num_points = n;
  if (n > 0) cost.variance = sum_squares / n - (sum / n) * (sum / n);
  return cost;
}

// The share of the temperature differences' variance (averaged over the
// search window) that the best shift must explain.
constexpr double kMinExplainedVariance = 0.5;

// RegisterAlong's search over the points 'indices' of 'differences', at least
// 'min_points' of them overlapping the map at every step.
std::optional<AlongRegistration> SearchAlong(
    const ShiftedDifferences& differences, const std::vector<int>& indices,
    const int min_points) {
  const double step = differences.step();
  const int num_steps = differences.num_steps();
  std::vector<ShiftCost> costs;
  int best = -1;
  for (int k = -num_steps; k <= num_steps; ++k) {
    costs.push_back(CostAt(differences.Row(k), indices));
    if (costs.back().num_points < min_points) return std::nullopt;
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
  const double curvature = (left - 2. * centre + right) / (step * step);
  if (!(curvature > 0.)) return std::nullopt;
  AlongRegistration result;
  result.shift = (best - num_steps) * step +
                 0.5 * step * (left - right) / (left - 2. * centre + right);
  result.num_points = costs[best].num_points;
  result.residual_variance = centre;
  for (const ShiftCost& cost : costs) result.mean_variance += cost.variance;
  result.mean_variance /= static_cast<double>(costs.size());
  result.shift_stddev =
      std::sqrt(2. * std::max(centre, 1e-12) / (result.num_points * curvature));
  return result;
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
  const ShiftedDifferences differences(used, map, along, options.search_step(),
                                       num_steps);
  std::vector<int> all(used.size());
  for (size_t i = 0; i < used.size(); ++i) all[i] = static_cast<int>(i);
  std::optional<AlongRegistration> result =
      SearchAlong(differences, all, options.min_points());
  if (!result.has_value()) return std::nullopt;
  // On a thermally flat wall the temperature differences are the camera's
  // noise at every shift, and the best shift is where the noise happened to
  // be smallest: at most a few per cent below the window's mean (corridor
  // with flat walls: median 5 %), against 88-97 % for a textured one. Half
  // is where the texture carries as much of the differences as the noise.
  if (!(result->residual_variance <=
        (1. - kMinExplainedVariance) * result->mean_variance)) {
    return std::nullopt;
  }

  // The same search on the frame's two halves along the direction: their
  // difference shows what the curvature cannot, a texture too weak for the
  // frame's systematic errors (a rail's columns, parallax, tilt) and the
  // correlation of neighbouring points. Independent halves of standard
  // deviation sigma_h differ by sqrt(2) sigma_h, the whole frame has
  // sigma_h / sqrt(2): half their difference estimates the frame's.
  std::vector<std::pair<float, int>> by_position;
  by_position.reserve(used.size());
  for (size_t i = 0; i < used.size(); ++i) {
    by_position.emplace_back(along.dot(used[i]->position.head<2>()),
                             static_cast<int>(i));
  }
  std::sort(by_position.begin(), by_position.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<int> halves[2];
  for (size_t i = 0; i < by_position.size(); ++i) {
    halves[2 * i < by_position.size() ? 0 : 1].push_back(by_position[i].second);
  }
  double half_shifts[2];
  for (int h = 0; h < 2; ++h) {
    const std::optional<AlongRegistration> half =
        SearchAlong(differences, halves[h], options.min_points() / 2);
    if (!half.has_value()) return std::nullopt;
    half_shifts[h] = half->shift;
  }
  result->shift_stddev = std::max(
      result->shift_stddev, 0.5 * std::abs(half_shifts[0] - half_shifts[1]));
  return result;
}

}  // namespace thermal
}  // namespace thermal_slam
