#include "thermal_slam/monitor/point_sampler.h"

#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/kd_tree.h"
#include "common/math.h"

namespace thermal_slam {
namespace monitor {
namespace {

using Adaptor =
    common::PointsAdaptor<SurfacePoint, double, common::PointPosition>;

}  // namespace

struct PointSampler::Tree {
  explicit Tree(const std::vector<SurfacePoint>* points)
      : adaptor{points},
        index(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}
  Adaptor adaptor;
  common::KdTree<Adaptor, double, 3> index;
};

absl::Status ValidateSamplingOptions(const proto::MonitorSamplingOptions& o) {
  const std::pair<const char*, double> positive[] = {
      {"radius", o.radius()},
      {"max_normal_angle_degrees", o.max_normal_angle_degrees()},
      {"max_standard_deviation", o.max_standard_deviation()},
      {"reference_standard_deviation", o.reference_standard_deviation()}};
  for (const auto& [key, value] : positive) {
    if (!(value > 0.) || !std::isfinite(value)) {
      return absl::InvalidArgumentError(absl::StrCat(
          "sampling.", key, ": expected a finite number > 0, got ", value));
    }
  }
  if (o.min_points() < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "sampling.min_points: expected >= 1, got ", o.min_points()));
  }
  if (o.min_views() < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("sampling.min_views: expected >= 0, got ", o.min_views()));
  }
  return absl::OkStatus();
}

PointSampler::PointSampler(std::vector<SurfacePoint> points,
                           const proto::MonitorSamplingOptions& options)
    : points_(std::move(points)), options_(options) {
  if (!points_.empty()) tree_ = std::make_unique<Tree>(&points_);
}

PointSampler::~PointSampler() = default;

std::optional<PointSample> PointSampler::Sample(
    const Eigen::Vector3d& position, const Eigen::Vector2d& normal) const {
  if (tree_ == nullptr) return std::nullopt;
  std::vector<std::pair<uint32_t, double>> neighbours;
  nanoflann::SearchParams params;
  params.sorted = false;
  tree_->index.radiusSearch(position.data(),
                            options_.radius() * options_.radius(), neighbours,
                            params);
  const double min_cosine =
      std::cos(common::DegToRad(options_.max_normal_angle_degrees()));
  const double reference = options_.reference_standard_deviation();
  double sum_w = 0., sum_wt = 0.;
  int32_t max_views = 0;
  std::vector<std::pair<double, const SurfacePoint*>> used;
  for (const auto& [index, distance_squared] : neighbours) {
    const SurfacePoint& p = points_[index];
    if (p.normal.dot(normal) < min_cosine) continue;
    if (p.num_views < options_.min_views()) continue;
    if (p.standard_deviation > options_.max_standard_deviation()) continue;
    const double relative = p.standard_deviation / reference;
    const double w = std::max(1, p.num_views) / (1. + relative * relative);
    used.emplace_back(w, &p);
    sum_w += w;
    sum_wt += w * p.temperature;
    max_views = std::max(max_views, p.num_views);
  }
  if (static_cast<int>(used.size()) < options_.min_points() || sum_w <= 0.) {
    return std::nullopt;
  }
  const double mean = sum_wt / sum_w;
  double sum_variance = 0.;
  for (const auto& [w, p] : used) {
    const double deviation = p->temperature - mean;
    sum_variance += w * (static_cast<double>(p->standard_deviation) *
                             p->standard_deviation +
                         deviation * deviation);
  }
  PointSample sample;
  sample.temperature = static_cast<float>(mean);
  sample.standard_deviation =
      static_cast<float>(std::sqrt(sum_variance / sum_w));
  sample.num_views = max_views;
  sample.num_points = static_cast<int32_t>(used.size());
  return sample;
}

}  // namespace monitor
}  // namespace thermal_slam
