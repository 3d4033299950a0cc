#include "thermal_slam/registration/coarse_alignment.h"

#include <algorithm>
#include <cmath>

#include "mapping/map_limits.h"
#include "mapping/probability_grid.h"
#include "mapping/probability_values.h"
#include "mapping/scan_matching/fast_correlative_scan_matcher_2d.h"
#include "sensor/range_data.h"

namespace thermal_slam {
namespace registration {

std::optional<CoarseAlignment> AlignCoarse(
    const WallCloud& source, const WallCloud& target,
    const proto::MonitorRegistrationOptions& options) {
  const WallCloud thinned_source =
      ThinWallCloud(source, options.coarse_voxel_size());
  if (thinned_source.size() == 0 || target.size() == 0) return std::nullopt;

  // The grid around the target with a border of the blur plus one cell.
  const double resolution = options.coarse_resolution();
  const int blur = std::max(0, options.coarse_blur_cells());
  Eigen::Vector2d min = target.points.front();
  Eigen::Vector2d max = min;
  for (const Eigen::Vector2d& p : target.points) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  const double border = (blur + 2) * resolution;
  min -= Eigen::Vector2d::Constant(border);
  max += Eigen::Vector2d::Constant(border);
  const mapping::CellLimits cell_limits{
      static_cast<int>(std::ceil((max.x() - min.x()) / resolution)),
      static_cast<int>(std::ceil((max.y() - min.y()) / resolution))};
  mapping::ProbabilityGrid grid(
      mapping::MapLimits(resolution, max, cell_limits));
  // A point's cell gets the largest probability; cells at distance d (in
  // cells) within the blur fall off linearly towards 0.5 at blur + 1.
  for (const Eigen::Vector2d& p : target.points) {
    const Eigen::Array2i center = grid.limits().GetCellIndex(p.cast<float>());
    for (int dy = -blur; dy <= blur; ++dy) {
      for (int dx = -blur; dx <= blur; ++dx) {
        const double d = std::hypot(dx, dy);
        if (d > blur + 0.5) continue;
        const Eigen::Array2i cell = center + Eigen::Array2i(dx, dy);
        if (!grid.limits().Contains(cell)) continue;
        const float probability = static_cast<float>(
            mapping::kMaxProbability -
            (mapping::kMaxProbability - 0.5) * d / (blur + 1.));
        if (!grid.IsKnown(cell) || grid.GetProbability(cell) < probability) {
          grid.SetProbability(cell, probability);
        }
      }
    }
  }

  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : thinned_source.points) centroid += p;
  centroid /= static_cast<double>(thinned_source.size());
  sensor::PointCloud centred;
  centred.reserve(thinned_source.size());
  for (const Eigen::Vector2d& p : thinned_source.points) {
    centred.emplace_back((p - centroid).x(), (p - centroid).y(), 0.f);
  }

  proto::FastCorrelativeScanMatcherOptions2D matcher_options;
  matcher_options.set_branch_and_bound_depth(
      options.coarse_branch_and_bound_depth());
  mapping::scan_matching::FastCorrelativeScanMatcher2D matcher(grid,
                                                               matcher_options);
  float score = 0.f;
  common::Rigid2d grid_from_centred;
  if (!matcher.MatchFullSubmap(centred, /*min_score=*/0.f, &score,
                               &grid_from_centred)) {
    return std::nullopt;
  }
  CoarseAlignment alignment;
  alignment.target_from_source =
      grid_from_centred * common::Rigid2d::Translation(-centroid);
  alignment.score = score;
  return alignment;
}

}  // namespace registration
}  // namespace thermal_slam
