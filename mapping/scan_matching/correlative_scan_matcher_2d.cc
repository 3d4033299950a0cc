#include "mapping/scan_matching/correlative_scan_matcher_2d.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "Eigen/Geometry"
#include "common/math.h"
#include "glog/logging.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {
namespace {

// Keeps the angular step just below the one-cell bound of eq. (7), so the
// farthest point moves strictly less than a cell per step.
constexpr double kAngularStepSafetyFactor = 1. - 1e-3;

// The rotation of candidate scan 'scan_index': scan 0 is turned by
// -num_angular_perturbations steps, the middle one not at all.
Eigen::Matrix2f ScanRotation(const SearchParameters& search_parameters,
                             const int scan_index) {
  const double angle =
      (scan_index - search_parameters.num_angular_perturbations) *
      search_parameters.angular_perturbation_step_size;
  return Eigen::Rotation2Df(static_cast<float>(angle)).toRotationMatrix();
}

}  // namespace

SearchParameters::SearchParameters(const double linear_search_window,
                                   const double angular_search_window,
                                   const sensor::PointCloud& point_cloud,
                                   const double resolution)
    : resolution(resolution) {
  CHECK_GT(resolution, 0.);
  CHECK_GE(linear_search_window, 0.);
  CHECK_GE(angular_search_window, 0.);
  float max_scan_range = 0.f;
  for (const Eigen::Vector3f& point : point_cloud) {
    max_scan_range = std::max(max_scan_range, point.head<2>().norm());
  }
  // A scan within a cell of its origin: any rotation step of 60 degrees keeps
  // it within a cell.
  const double range = std::max<double>(max_scan_range, resolution);
  angular_perturbation_step_size =
      kAngularStepSafetyFactor *
      std::acos(1. - common::Pow2(resolution) / (2. * common::Pow2(range)));
  num_angular_perturbations = static_cast<int>(
      std::ceil(angular_search_window / angular_perturbation_step_size));
  num_scans = 2 * num_angular_perturbations + 1;
  const int num_linear_perturbations =
      static_cast<int>(std::ceil(linear_search_window / resolution));
  linear_bounds.assign(
      num_scans,
      LinearBounds{-num_linear_perturbations, num_linear_perturbations,
                   -num_linear_perturbations, num_linear_perturbations});
}

SearchParameters::SearchParameters(const int num_linear_perturbations,
                                   const int num_angular_perturbations,
                                   const double angular_perturbation_step_size,
                                   const double resolution)
    : num_angular_perturbations(num_angular_perturbations),
      angular_perturbation_step_size(angular_perturbation_step_size),
      resolution(resolution),
      num_scans(2 * num_angular_perturbations + 1),
      linear_bounds(
          num_scans,
          LinearBounds{-num_linear_perturbations, num_linear_perturbations,
                       -num_linear_perturbations, num_linear_perturbations}) {}

void SearchParameters::ShrinkToFit(const std::vector<DiscreteScan2D>& scans,
                                   const CellLimits& cell_limits) {
  CHECK_EQ(scans.size(), static_cast<size_t>(num_scans));
  for (int i = 0; i < num_scans; ++i) {
    if (scans[i].empty()) continue;
    Eigen::Array2i min_cell = scans[i].front();
    Eigen::Array2i max_cell = scans[i].front();
    for (const Eigen::Array2i& cell : scans[i]) {
      min_cell = min_cell.min(cell);
      max_cell = max_cell.max(cell);
    }
    // Offsets o with max_cell + o >= 0 and min_cell + o < num_cells: some
    // point can fall inside the grid along each axis.
    LinearBounds& bounds = linear_bounds[i];
    bounds.min_x = std::max(bounds.min_x, -max_cell.x());
    bounds.max_x =
        std::min(bounds.max_x, cell_limits.num_x_cells - 1 - min_cell.x());
    bounds.min_y = std::max(bounds.min_y, -max_cell.y());
    bounds.max_y =
        std::min(bounds.max_y, cell_limits.num_y_cells - 1 - min_cell.y());
  }
}

std::vector<sensor::PointCloud> GenerateRotatedScans(
    const sensor::PointCloud& point_cloud,
    const SearchParameters& search_parameters) {
  std::vector<sensor::PointCloud> rotated_scans;
  rotated_scans.reserve(search_parameters.num_scans);
  for (int scan_index = 0; scan_index < search_parameters.num_scans;
       ++scan_index) {
    const Eigen::Matrix2f matrix = ScanRotation(search_parameters, scan_index);
    sensor::PointCloud rotated;
    rotated.reserve(point_cloud.size());
    for (const Eigen::Vector3f& point : point_cloud) {
      const Eigen::Vector2f xy = matrix * point.head<2>();
      rotated.emplace_back(xy.x(), xy.y(), 0.f);
    }
    rotated_scans.push_back(std::move(rotated));
  }
  return rotated_scans;
}

std::vector<DiscreteScan2D> DiscretizeScans(
    const MapLimits& map_limits, const std::vector<sensor::PointCloud>& scans,
    const Eigen::Translation2f& initial_translation) {
  std::vector<DiscreteScan2D> discrete_scans;
  discrete_scans.reserve(scans.size());
  for (const sensor::PointCloud& scan : scans) {
    DiscreteScan2D discrete_scan;
    discrete_scan.reserve(scan.size());
    for (const Eigen::Vector3f& point : scan) {
      discrete_scan.push_back(map_limits.GetCellIndex(
          point.head<2>() + initial_translation.translation()));
    }
    discrete_scans.push_back(std::move(discrete_scan));
  }
  return discrete_scans;
}

std::vector<DiscreteScan2D> GenerateDiscreteRotatedScans(
    const MapLimits& map_limits, const sensor::PointCloud& point_cloud,
    const SearchParameters& search_parameters,
    const Eigen::Translation2f& initial_translation) {
  // Exactly MapLimits::GetCellIndex's arithmetic (float point, double offset
  // and division), with floor done inline: the search discretizes every point
  // once per rotation.
  const Eigen::Vector2d& min = map_limits.min();
  const double resolution = map_limits.resolution();
  const auto floor_to_int = [](const double value) {
    const int truncated = static_cast<int>(value);
    return truncated - (value < static_cast<double>(truncated) ? 1 : 0);
  };
  // floor(d / resolution) by a multiplication: the product differs from the
  // correctly rounded quotient by a few ulps, which only matters within a
  // hair of a cell border, where the division decides.
  const double inverse_resolution = 1. / resolution;
  constexpr double kBorderMargin = 1e-6;
  const auto cell_index = [&](const double d) {
    const double scaled = d * inverse_resolution;
    const int index = floor_to_int(scaled);
    if (scaled - index < kBorderMargin || index + 1 - scaled < kBorderMargin) {
      return floor_to_int(d / resolution);
    }
    return index;
  };
  const Eigen::Vector2f translation = initial_translation.translation();
  std::vector<DiscreteScan2D> discrete_scans;
  discrete_scans.reserve(search_parameters.num_scans);
  for (int scan_index = 0; scan_index < search_parameters.num_scans;
       ++scan_index) {
    const Eigen::Matrix2f matrix = ScanRotation(search_parameters, scan_index);
    DiscreteScan2D discrete_scan;
    discrete_scan.reserve(point_cloud.size());
    for (const Eigen::Vector3f& point : point_cloud) {
      const Eigen::Vector2f xy = matrix * point.head<2>();
      const Eigen::Vector2f moved = xy + translation;
      discrete_scan.emplace_back(cell_index(moved.x() - min.x()),
                                 cell_index(moved.y() - min.y()));
    }
    discrete_scans.push_back(std::move(discrete_scan));
  }
  return discrete_scans;
}

Candidate2D::Candidate2D(const int scan_index, const int x_index_offset,
                         const int y_index_offset,
                         const SearchParameters& search_parameters)
    : scan_index(scan_index),
      x_index_offset(x_index_offset),
      y_index_offset(y_index_offset),
      x(x_index_offset * search_parameters.resolution),
      y(y_index_offset * search_parameters.resolution),
      orientation((scan_index - search_parameters.num_angular_perturbations) *
                  search_parameters.angular_perturbation_step_size) {}

}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam
