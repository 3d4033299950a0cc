#ifndef THERMAL_SLAM_SENSOR_VOXEL_FILTER_H_
#define THERMAL_SLAM_SENSOR_VOXEL_FILTER_H_

#include <vector>

#include "proto/filters_options.pb.h"
#include "sensor/range_data.h"

namespace thermal_slam {
namespace sensor {

// Keeps one point per cubic voxel of edge 'resolution' (the first one met, so
// the result is deterministic and keeps the input order).
PointCloud VoxelFilter(const PointCloud& point_cloud, float resolution);

// The indices (ascending) of the points VoxelFilter() keeps, for callers that
// carry other per-point values alongside the cloud.
std::vector<int> VoxelFilterIndices(const PointCloud& point_cloud,
                                    float resolution);

// The number of points AdaptiveVoxelFilter keeps at least for a scan of
// 'num_beams' beams: max(min_num_points, round(min_num_points_per_beam *
// num_beams)).
int AdaptiveVoxelFilterMinNumPoints(
    const proto::AdaptiveVoxelFilterOptions& options, int num_beams);

// Drops points beyond options.max_range(), then voxel-filters with the largest
// voxel size (at most options.max_length()) that still leaves at least
// options.min_num_points() points, found by bisection.
PointCloud AdaptiveVoxelFilter(
    const PointCloud& point_cloud,
    const proto::AdaptiveVoxelFilterOptions& options);

}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_VOXEL_FILTER_H_
