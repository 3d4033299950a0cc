#include "thermal_slam/thermal/thermal_odometry.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <iterator>
#include <limits>
#include <utility>

namespace thermal_slam {
namespace thermal {

std::optional<PhotometricResidual> EvaluatePhotometricResidual(
    const TexturePoint& point, const WallTextureMap& map,
    const Eigen::Vector2f& along, const double shift) {
  const Eigen::Vector2f offset = static_cast<float>(shift) * along;
  const std::optional<WallTextureMap::ValueAndGradient> seen =
      map.LookupWithGradient(point.position +
                             Eigen::Vector3f(offset.x(), offset.y(), 0.f));
  if (!seen.has_value()) return std::nullopt;
  return PhotometricResidual{
      static_cast<double>(point.temperature) - seen->value,
      -static_cast<double>(seen->gradient.dot(along))};
}

namespace {

// The cost of one shift: the variance of the temperature differences.
struct ShiftCost {
  double variance = std::numeric_limits<double>::infinity();
  int num_points = 0;
};

// The temperature differences T_i - map(p_i + s_k * direction) of a frame's
// points at the shifts s_k = k * step, k in [first(), last()], NaN where the
// map holds no value: looked up point by point (neighbouring shifts share
// voxels). The span starts as [-num_steps, num_steps] and can be widened.
class ShiftedDifferences {
 public:
  ShiftedDifferences(const std::vector<const TexturePoint*>& points,
                     const WallTextureMap& map, const Eigen::Vector2f& along,
                     const double step, const int num_steps)
      : points_(points),
        map_(map),
        along_(along),
        step_(step),
        first_(-num_steps),
        last_(num_steps) {
    std::vector<std::vector<float>> rows = Compute(first_, last_);
    rows_.assign(std::make_move_iterator(rows.begin()),
                 std::make_move_iterator(rows.end()));
  }

  // Adds 'count' rows beyond the span's edge on 'side' (-1 or 1).
  void Widen(const int side, const int count) {
    const int from = side > 0 ? last_ + 1 : first_ - count;
    std::vector<std::vector<float>> rows = Compute(from, from + count - 1);
    rows_.insert(side > 0 ? rows_.end() : rows_.begin(),
                 std::make_move_iterator(rows.begin()),
                 std::make_move_iterator(rows.end()));
    first_ = std::min(first_, from);
    last_ = std::max(last_, from + count - 1);
  }

  int first() const { return first_; }
  int last() const { return last_; }
  double step() const { return step_; }
  // Row k in [first(), last()], one difference per point.
  const std::vector<float>& Row(const int k) const { return rows_[k - first_]; }

 private:
  // Rows 'from' to 'to'.
  std::vector<std::vector<float>> Compute(const int from, const int to) const {
    std::vector<Eigen::Vector3f> offsets;
    for (int k = from; k <= to; ++k) {
      const float s = static_cast<float>(k * step_);
      offsets.emplace_back(s * along_.x(), s * along_.y(), 0.f);
    }
    std::vector<std::vector<float>> rows(offsets.size());
    for (std::vector<float>& row : rows) row.reserve(points_.size());
    std::vector<std::optional<float>> seen;
    for (const TexturePoint* point : points_) {
      map_.LookupAtOffsets(point->position, offsets, &seen);
      for (size_t k = 0; k < rows.size(); ++k) {
        rows[k].push_back(seen[k].has_value()
                              ? point->temperature - *seen[k]
                              : std::numeric_limits<float>::quiet_NaN());
      }
    }
    return rows;
  }

  const std::vector<const TexturePoint*>& points_;
  const WallTextureMap& map_;
  const Eigen::Vector2f along_;
  const double step_;
  int first_;
  int last_;
  std::deque<std::vector<float>> rows_;
};

// The cost of the points 'indices' in 'row'.
ShiftCost CostAt(const std::vector<float>& row,
                 const std::vector<int>& indices) {
  double sum = 0.;
  double sum_squares = 0.;
  int n = 0;
  for (const int i : indices) {
    const float difference = row[i];
    if (std::isnan(difference)) continue;
    sum += difference;
    sum_squares += static_cast<double>(difference) * difference;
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

// The search over the points 'indices' and the span of 'differences': the
// best step, refined by a parabola through it and its neighbours, with
// 'min_points' overlapping the map at every step; shift_stddev is left for
// the refinement. When the best step is at the span's edge, 'found' is empty
// and 'edge' is its side (-1 or 1).
struct WindowSearch {
  std::optional<AlongRegistration> found;
  int edge = 0;
};

WindowSearch SearchWindow(const ShiftedDifferences& differences,
                          const std::vector<int>& indices,
                          const int min_points) {
  const double step = differences.step();
  std::vector<ShiftCost> costs;
  int best = -1;
  for (int k = differences.first(); k <= differences.last(); ++k) {
    costs.push_back(CostAt(differences.Row(k), indices));
    if (costs.back().num_points < min_points) return {};
    if (best < 0 || costs.back().variance < costs[best].variance) {
      best = static_cast<int>(costs.size()) - 1;
    }
  }
  if (best == 0) return {std::nullopt, -1};
  if (best == static_cast<int>(costs.size()) - 1) return {std::nullopt, 1};
  const double left = costs[best - 1].variance;
  const double centre = costs[best].variance;
  const double right = costs[best + 1].variance;
  if (!(left - 2. * centre + right > 0.)) return {};
  AlongRegistration result;
  result.shift = (best + differences.first()) * step +
                 0.5 * step * (left - right) / (left - 2. * centre + right);
  result.num_points = costs[best].num_points;
  result.residual_variance = centre;
  for (const ShiftCost& cost : costs) result.mean_variance += cost.variance;
  result.mean_variance /= static_cast<double>(costs.size());
  return {result, 0};
}

// Sums over the photometric residuals r_i, with derivatives J_i, of one
// shift: a Gauss-Newton step on their variance solves the linearised
// residuals minus their mean, (r_i - mean r) + (J_i - mean J) ds, in least
// squares.
struct ResidualSums {
  void Add(const PhotometricResidual& residual) {
    r += residual.difference;
    j += residual.derivative;
    rr += residual.difference * residual.difference;
    jj += residual.derivative * residual.derivative;
    rj += residual.difference * residual.derivative;
    ++n;
  }
  double Variance() const { return rr / n - (r / n) * (r / n); }
  // sum (J_i - mean J)^2 ((degC/m)^2): the step's normal equation.
  double Information() const { return jj - j * j / n; }
  double Step() const { return -(rj - r * j / n) / Information(); }

  double r = 0., j = 0., rr = 0., jj = 0., rj = 0.;
  int n = 0;
};

// A shift after Gauss-Newton, with the variance and information of the
// residuals where the last step started.
struct RefinedShift {
  double shift = 0.;
  double variance = 0.;
  double information = 0.;
  int num_points = 0;
};

// The window is searched with every kSearchStride-th point (see
// RegisterAlong).
constexpr size_t kSearchStride = 2;

// How often RegisterAlong widens its window after a minimum beyond its edge:
// up to 4 half-widths on that side. Farther out, a frame's best shift is as
// likely another stretch of similar texture.
constexpr int kMaxWindowWidenings = 3;

// Gauss-Newton from a parabola's shift: the cost is a sum of squares of
// residuals linear within a voxel, so one step lands near its minimum.
// The frame takes a second to measure its residuals there.
constexpr int kFrameGaussNewtonSteps = 2;
constexpr int kHalfGaussNewtonSteps = 1;

// Refines 'shift' for 'points' in 'num_steps' Gauss-Newton steps. nullopt
// when fewer than 'min_points' overlap the map, or the information
// vanishes.
std::optional<RefinedShift> RefineShift(
    const std::vector<const TexturePoint*>& points, const WallTextureMap& map,
    const Eigen::Vector2f& along, const double shift, const int min_points,
    const int num_steps) {
  RefinedShift refined;
  refined.shift = shift;
  for (int iteration = 0; iteration < num_steps; ++iteration) {
    ResidualSums sums;
    for (const TexturePoint* point : points) {
      const std::optional<PhotometricResidual> residual =
          EvaluatePhotometricResidual(*point, map, along, refined.shift);
      if (residual.has_value()) sums.Add(*residual);
    }
    if (sums.n < min_points || !(sums.Information() > 0.)) {
      return std::nullopt;
    }
    refined.variance = sums.Variance();
    refined.information = sums.Information();
    refined.num_points = sums.n;
    refined.shift += sums.Step();
  }
  return refined;
}

// A frame's points split for RegisterAlong: its two halves along the
// direction, and every kSearchStride-th point (the window's search) with
// the indices of those in each half.
//
// The halves are searched and refined alone. The difference of their
// shifts shows what the information cannot, a texture too weak for the
// frame's systematic errors (a rail's columns, parallax, tilt) and the
// correlation of neighbouring points. Independent halves of standard
// deviation sigma_h differ by sqrt(2) sigma_h, the whole frame has
// sigma_h / sqrt(2): half their difference estimates the frame's. The
// window's search has only to find the basin of the cost, which every
// kSearchStride-th point finds as well; Gauss-Newton uses them all.
struct FramePartition {
  std::vector<const TexturePoint*> halves[2];
  std::vector<const TexturePoint*> searched;
  std::vector<int> searched_all;  // 0 .. searched.size() - 1
  std::vector<int> searched_halves[2];
};

FramePartition PartitionFrame(const std::vector<const TexturePoint*>& used,
                              const Eigen::Vector2f& along) {
  std::vector<std::pair<float, int>> by_position;
  by_position.reserve(used.size());
  for (size_t i = 0; i < used.size(); ++i) {
    by_position.emplace_back(along.dot(used[i]->position.head<2>()),
                             static_cast<int>(i));
  }
  std::sort(by_position.begin(), by_position.end());
  std::vector<bool> in_second_half(used.size(), false);
  for (size_t rank = 0; rank < by_position.size(); ++rank) {
    in_second_half[by_position[rank].second] = 2 * rank >= by_position.size();
  }
  FramePartition frame;
  for (size_t i = 0; i < used.size(); ++i) {
    const int half = in_second_half[i] ? 1 : 0;
    frame.halves[half].push_back(used[i]);
    if (i % kSearchStride != 0) continue;
    frame.searched_all.push_back(static_cast<int>(frame.searched.size()));
    frame.searched_halves[half].push_back(
        static_cast<int>(frame.searched.size()));
    frame.searched.push_back(used[i]);
  }
  return frame;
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
  const double step = map.voxel_size();
  const int num_steps =
      static_cast<int>(std::floor(options.search_half_width() / step));
  if (num_steps < 1) return std::nullopt;
  const FramePartition frame = PartitionFrame(used, along);
  const int search_min_points = options.min_points() / kSearchStride;

  // A cost still falling at the window's edge: the prediction is off by
  // more than the window (the robot sped up or slowed down where nothing
  // fixed it). The window widens by its half-width on that side until the
  // minimum is inside it; the mean variance is then the whole span's.
  ShiftedDifferences differences(frame.searched, map, along, step, num_steps);
  WindowSearch search;
  for (int widened = 0;; ++widened) {
    search = SearchWindow(differences, frame.searched_all, search_min_points);
    if (search.edge == 0 || widened == kMaxWindowWidenings) break;
    differences.Widen(search.edge, num_steps);
  }
  std::optional<AlongRegistration>& result = search.found;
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
  const std::optional<RefinedShift> refined =
      RefineShift(used, map, along, result->shift, options.min_points(),
                  kFrameGaussNewtonSteps);
  // A refinement that leaves the best step's neighbourhood found another
  // basin of the cost: the frame is ambiguous.
  if (!refined.has_value() || std::abs(refined->shift - result->shift) > step) {
    return std::nullopt;
  }
  double half_shifts[2];
  for (int h = 0; h < 2; ++h) {
    const std::optional<AlongRegistration> found =
        SearchWindow(differences, frame.searched_halves[h],
                     search_min_points / 2)
            .found;
    if (!found.has_value()) return std::nullopt;
    const std::optional<RefinedShift> half =
        RefineShift(frame.halves[h], map, along, found->shift,
                    options.min_points() / 2, kHalfGaussNewtonSteps);
    if (!half.has_value()) return std::nullopt;
    half_shifts[h] = half->shift;
  }
  result->shift = refined->shift;
  result->residual_variance = refined->variance;
  result->num_points = refined->num_points;
  result->shift_stddev = std::max(
      std::sqrt(std::max(refined->variance, 1e-12) / refined->information),
      0.5 * std::abs(half_shifts[0] - half_shifts[1]));
  return result;
}

}  // namespace thermal
}  // namespace thermal_slam
