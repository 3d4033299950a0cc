#include "mapping/range_data_inserter_2d.h"

#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "glog/logging.h"
#include "mapping/probability_values.h"

namespace thermal_slam {
namespace mapping {
namespace {

bool IsFinite(const Eigen::Vector3f& point) {
  return std::isfinite(point.x()) && std::isfinite(point.y());
}

// The axis-aligned box (x, y) of the origin and every finite return and miss
// of 'range_data': what Insert grows the grid to. False (and 'min', 'max'
// unset) if the origin is not finite.
bool ComputeRangeDataBox(const sensor::RangeData& range_data,
                         Eigen::Vector2f* min, Eigen::Vector2f* max) {
  if (!IsFinite(range_data.origin)) return false;
  *min = range_data.origin.head<2>();
  *max = *min;
  for (const sensor::PointCloud* cloud :
       {&range_data.returns, &range_data.misses}) {
    for (const Eigen::Vector3f& point : *cloud) {
      if (!IsFinite(point)) continue;
      *min = min->cwiseMin(point.head<2>());
      *max = max->cwiseMax(point.head<2>());
    }
  }
  return true;
}

}  // namespace

bool ContinuesOneLine(const Eigen::Vector3f& before, const Eigen::Vector2f& a,
                      const Eigen::Vector2f& b, const Eigen::Vector3f& after,
                      const Eigen::Vector2f& origin,
                      const float beam_angle_step, const float tolerance) {
  if (!(beam_angle_step > 0.f) || !IsFinite(before) || !IsFinite(after)) {
    return false;
  }
  // Neighbouring beams: nothing was measured between 'a' and 'b' (1.5 steps
  // leave room for the gravity alignment of a tilted scan).
  const Eigen::Vector2f to_a = a - origin;
  const Eigen::Vector2f to_b = b - origin;
  const float angle = std::atan2(
      std::abs(to_a.x() * to_b.y() - to_a.y() * to_b.x()), to_a.dot(to_b));
  if (!(angle <= 1.5f * beam_angle_step)) return false;
  const Eigen::Vector2f along = (b - a).normalized();
  const Eigen::Vector2f across(-along.y(), along.x());
  const Eigen::Vector2f p = before.head<2>();
  const Eigen::Vector2f q = after.head<2>();
  return std::abs(across.dot(p - a)) <= tolerance &&
         std::abs(across.dot(q - b)) <= tolerance && along.dot(a - p) > 0.f &&
         along.dot(q - b) > 0.f;
}

void ApplyAlongRay(const Eigen::Vector2f& begin, const Eigen::Vector2f& end,
                   const bool include_end, const std::vector<uint16_t>& table,
                   ProbabilityGrid* grid) {
  const MapLimits& limits = grid->limits();
  bool visited = false;
  Eigen::Array2i last;
  CastRay(limits, begin, end, include_end, [&](const Eigen::Array2i& cell) {
    grid->ApplyLookupTableWithoutKnownBox(cell, table);
    last = cell;
    visited = true;
  });
  if (!visited) return;
  // The first cell CastRay visits is the one of 'begin'.
  grid->IncludeInKnownBox(limits.GetCellIndex(begin));
  grid->IncludeInKnownBox(last);
}

absl::Status ValidateRangeDataInserterOptions(
    const proto::RangeDataInserterOptions2D& options) {
  if (!(options.hit_probability() > 0.5 && options.hit_probability() < 1.)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "range_data_inserter.hit_probability: expected a value in (0.5, 1), "
        "got ",
        options.hit_probability()));
  }
  if (!(options.miss_probability() > 0. && options.miss_probability() < 0.5)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "range_data_inserter.miss_probability: expected a value in (0, 0.5), "
        "got ",
        options.miss_probability()));
  }
  if (!(options.free_space_max_height_offset() >= 0.) ||
      !std::isfinite(options.free_space_max_height_offset())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "range_data_inserter.free_space_max_height_offset: expected >= 0 m "
        "(0: no limit), got ",
        options.free_space_max_height_offset()));
  }
  if (!(options.max_surface_gap() >= 0.) ||
      !std::isfinite(options.max_surface_gap())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "range_data_inserter.max_surface_gap: expected >= 0 m (0: off), got ",
        options.max_surface_gap()));
  }
  return absl::OkStatus();
}

ProbabilityGridRangeDataInserter2D::ProbabilityGridRangeDataInserter2D(
    const proto::RangeDataInserterOptions2D& options)
    : options_(options) {
  const absl::Status status = ValidateRangeDataInserterOptions(options);
  CHECK(status.ok()) << status;
  hit_table_ = ComputeLookupTableToApplyOdds(
      Odds(static_cast<float>(options.hit_probability())));
  miss_table_ = ComputeLookupTableToApplyOdds(
      Odds(static_cast<float>(options.miss_probability())));
}

void ProbabilityGridRangeDataInserter2D::Insert(
    const sensor::RangeData& range_data, ProbabilityGrid* grid) const {
  Insert(range_data, /*max_side_in_cells=*/std::numeric_limits<int>::max(),
         grid);
}

bool ProbabilityGridRangeDataInserter2D::Insert(
    const sensor::RangeData& range_data, const int max_side_in_cells,
    ProbabilityGrid* grid) const {
  // Grow once to the bounding box of everything inserted.
  Eigen::Vector2f min;
  Eigen::Vector2f max;
  if (!ComputeRangeDataBox(range_data, &min, &max)) {
    LOG(WARNING) << "Skipping range data with a non-finite origin.";
    return true;
  }
  const CellLimits grown = grid->GrownCellLimits(min, max);
  if (grown.num_x_cells > max_side_in_cells ||
      grown.num_y_cells > max_side_in_cells) {
    return false;
  }
  grid->GrowLimits(min);
  grid->GrowLimits(max);

  const MapLimits& limits = grid->limits();
  // Hits first, so that no beam of this scan clears a hit cell.
  for (const Eigen::Vector3f& hit : range_data.returns) {
    if (!IsFinite(hit)) continue;
    grid->ApplyLookupTable(limits.GetCellIndex(hit.head<2>()), hit_table_);
  }
  if (options_.max_surface_gap() > 0.) {
    const float max_gap_squared = static_cast<float>(
        options_.max_surface_gap() * options_.max_surface_gap());
    const sensor::PointCloud& returns = range_data.returns;
    for (size_t i = 1; i < returns.size(); ++i) {
      if (!IsFinite(returns[i - 1]) || !IsFinite(returns[i])) continue;
      const Eigen::Vector2f a = returns[i - 1].head<2>();
      const Eigen::Vector2f b = returns[i].head<2>();
      if ((b - a).squaredNorm() > max_gap_squared &&
          !(i >= 2 && i + 1 < returns.size() &&
            ContinuesOneLine(returns[i - 2], a, b, returns[i + 1],
                             range_data.origin.head<2>(),
                             range_data.beam_angle_step,
                             static_cast<float>(limits.resolution())))) {
        continue;
      }
      ApplyAlongRay(a, b, /*include_end=*/false, hit_table_, grid);
    }
  }
  if (options_.insert_free_space()) {
    const Eigen::Vector2f origin = range_data.origin.head<2>();
    const bool limit_free_space =
        options_.free_space_max_height_offset() > 0. &&
        range_data.return_heights.size() == range_data.returns.size();
    const float max_height_offset =
        static_cast<float>(options_.free_space_max_height_offset());
    for (size_t i = 0; i < range_data.returns.size(); ++i) {
      const Eigen::Vector3f& hit = range_data.returns[i];
      if (!IsFinite(hit)) continue;
      const float height =
          limit_free_space ? std::abs(range_data.return_heights[i]) : 0.f;
      if (height <= max_height_offset || !std::isfinite(height)) {
        ApplyAlongRay(origin, hit.head<2>(), /*include_end=*/false, miss_table_,
                      grid);
      } else {
        // The beam's height grows linearly along it: free up to where it
        // leaves the band.
        const Eigen::Vector2f end =
            origin + (max_height_offset / height) * (hit.head<2>() - origin);
        ApplyAlongRay(origin, end, /*include_end=*/true, miss_table_, grid);
      }
    }
    for (const Eigen::Vector3f& miss : range_data.misses) {
      if (!IsFinite(miss)) continue;
      ApplyAlongRay(origin, miss.head<2>(), /*include_end=*/true, miss_table_,
                    grid);
    }
  }
  grid->FinishUpdate();
  return true;
}

}  // namespace mapping
}  // namespace thermal_slam
