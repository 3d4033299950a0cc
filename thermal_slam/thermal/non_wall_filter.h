#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_NON_WALL_FILTER_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_NON_WALL_FILTER_H_

#include <vector>

#include "proto/thermal_options.pb.h"
#include "thermal_slam/thermal/thermal_map.h"

namespace thermal_slam {
namespace thermal {

struct NonWallFilterResult {
  std::vector<ThermalMapPoint> kept;
  int num_tested = 0;        // points seen from a wide enough baseline
  int num_inconsistent = 0;  // of those, temperature spread too large
  int num_dropped_columns = 0;
  int num_dropped_by_consistency = 0;  // points of the dropped columns
  int num_dropped_by_segment = 0;      // points of short isolated segments
};

// Drops map points that were extruded from something that is not a
// floor-to-ceiling wall (a handrail, a pallet), the method's stated weakness:
//  1. Temperature consistency across viewpoints. A point on a surface shows
//     the same temperature from every camera position; an extruded point in
//     free air above a rail shows whatever lies behind it, which changes with
//     the viewpoint. Points seen from camera positions at least
//     min_viewpoint_baseline apart are tested against max_temperature_stddev.
//  2. Per wall column (a footprint cell of the map's voxel size): the column
//     of an obstacle fails the test over much of its height (the top sees the
//     far background), so a column with more than max_inconsistent_fraction
//     of its tested points failing is dropped whole (its consistent points
//     included: seen through from one side only, they are not trusted).
//  3. Short isolated segments: connected groups of footprint cells (within
//     segment_connection_distance) spanning less than min_segment_length.
// 'voxel_size' is the map's.
NonWallFilterResult FilterNonWallPoints(
    const std::vector<ThermalMapPoint>& points, double voxel_size,
    const proto::NonWallFilterOptions& options);

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_NON_WALL_FILTER_H_
