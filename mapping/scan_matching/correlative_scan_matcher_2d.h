#ifndef THERMAL_SLAM_MAPPING_SCAN_MATCHING_CORRELATIVE_SCAN_MATCHER_2D_H_
#define THERMAL_SLAM_MAPPING_SCAN_MATCHING_CORRELATIVE_SCAN_MATCHER_2D_H_

#include <vector>

#include "Eigen/Core"
#include "mapping/map_limits.h"
#include "sensor/range_data.h"

namespace thermal_slam {
namespace mapping {
namespace scan_matching {

// The shared machinery of the correlative scan matchers (Olson 2009; Hess et
// al. 2016, Sec. IV-B/V): a search window of rotations and cell offsets around
// an initial pose, scans rotated and discretized once per rotation.

// A scan as the cell indices of its points.
using DiscreteScan2D = std::vector<Eigen::Array2i>;

// Inclusive bounds of the cell offsets searched for one rotated scan.
struct LinearBounds {
  int min_x;
  int max_x;
  int min_y;
  int max_y;
};

struct SearchParameters {
  // Rotations searched: angle k * angular_perturbation_step_size for k in
  // [-num_angular_perturbations, num_angular_perturbations].
  int num_angular_perturbations;
  double angular_perturbation_step_size;
  double resolution;
  int num_scans;                            // 2 * num_angular_perturbations + 1
  std::vector<LinearBounds> linear_bounds;  // one per scan

  // The angular step is the largest for which the scan's farthest point moves
  // by at most one cell: acos(1 - r^2 / (2 d_max^2)) (Hess et al. 2016, eq.
  // (7)).
  SearchParameters(double linear_search_window, double angular_search_window,
                   const sensor::PointCloud& point_cloud, double resolution);
  // For tests: explicit window sizes (in cells) and step.
  SearchParameters(int num_linear_perturbations, int num_angular_perturbations,
                   double angular_perturbation_step_size, double resolution);

  // Narrows the linear bounds so that every candidate keeps at least one point
  // of its scan inside 'cell_limits' (saves evaluating all-outside candidates).
  void ShrinkToFit(const std::vector<DiscreteScan2D>& scans,
                   const CellLimits& cell_limits);
};

// The point cloud rotated by each of the search's angles (x, y used; z set to
// 0) about the origin of its frame: index k holds angle (k -
// num_angular_perturbations) * step. Callers rotate the cloud by the initial
// estimate's rotation first.
std::vector<sensor::PointCloud> GenerateRotatedScans(
    const sensor::PointCloud& point_cloud,
    const SearchParameters& search_parameters);

// Each rotated scan translated by 'initial_translation' and turned into cells.
std::vector<DiscreteScan2D> DiscretizeScans(
    const MapLimits& map_limits, const std::vector<sensor::PointCloud>& scans,
    const Eigen::Translation2f& initial_translation);

// The same as DiscretizeScans(map_limits, GenerateRotatedScans(point_cloud,
// search_parameters), initial_translation), cell for cell, without the
// intermediate rotated clouds.
std::vector<DiscreteScan2D> GenerateDiscreteRotatedScans(
    const MapLimits& map_limits, const sensor::PointCloud& point_cloud,
    const SearchParameters& search_parameters,
    const Eigen::Translation2f& initial_translation);

// One pose of the search: a rotated scan and a cell offset. x, y and
// orientation are the pose's deviation from the initial estimate (metres,
// radians).
struct Candidate2D {
  Candidate2D(int scan_index, int x_index_offset, int y_index_offset,
              const SearchParameters& search_parameters);

  int scan_index = 0;
  int x_index_offset = 0;
  int y_index_offset = 0;
  double x = 0.;
  double y = 0.;
  double orientation = 0.;
  float score = 0.f;

  bool operator<(const Candidate2D& other) const { return score < other.score; }
  bool operator>(const Candidate2D& other) const { return score > other.score; }
};

}  // namespace scan_matching
}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_SCAN_MATCHING_CORRELATIVE_SCAN_MATCHER_2D_H_
