#include "sensor/voxel_filter.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "absl/container/flat_hash_set.h"

namespace thermal_slam {
namespace sensor {
namespace {

// Packs the integer voxel coordinates into one key (21 bits each, +-1e6
// voxels).
uint64_t VoxelKey(const Eigen::Vector3f& point, float resolution) {
  constexpr int64_t kOffset = int64_t{1} << 20;
  constexpr uint64_t kMask = (uint64_t{1} << 21) - 1;
  const auto index = [&](float v) {
    return static_cast<uint64_t>(
               static_cast<int64_t>(std::floor(v / resolution)) + kOffset) &
           kMask;
  };
  return (index(point.x()) << 42) | (index(point.y()) << 21) | index(point.z());
}

}  // namespace

PointCloud VoxelFilter(const PointCloud& point_cloud, const float resolution) {
  absl::flat_hash_set<uint64_t> occupied;
  occupied.reserve(point_cloud.size());
  PointCloud result;
  for (const Eigen::Vector3f& point : point_cloud) {
    if (occupied.insert(VoxelKey(point, resolution)).second)
      result.push_back(point);
  }
  return result;
}

std::vector<int> VoxelFilterIndices(const PointCloud& point_cloud,
                                    const float resolution) {
  absl::flat_hash_set<uint64_t> occupied;
  occupied.reserve(point_cloud.size());
  std::vector<int> indices;
  for (size_t i = 0; i < point_cloud.size(); ++i) {
    if (occupied.insert(VoxelKey(point_cloud[i], resolution)).second)
      indices.push_back(static_cast<int>(i));
  }
  return indices;
}

int AdaptiveVoxelFilterMinNumPoints(
    const proto::AdaptiveVoxelFilterOptions& options, const int num_beams) {
  const long per_beam = std::lround(options.min_num_points_per_beam() *
                                    static_cast<double>(num_beams));
  return static_cast<int>(std::max<long>(options.min_num_points(), per_beam));
}

PointCloud AdaptiveVoxelFilter(
    const PointCloud& point_cloud,
    const proto::AdaptiveVoxelFilterOptions& options) {
  PointCloud cropped;
  const float max_range_squared =
      static_cast<float>(options.max_range() * options.max_range());
  for (const Eigen::Vector3f& point : point_cloud) {
    if (point.squaredNorm() <= max_range_squared) cropped.push_back(point);
  }
  const size_t min_num_points = static_cast<size_t>(options.min_num_points());
  if (cropped.size() <= min_num_points) return cropped;
  PointCloud result =
      VoxelFilter(cropped, static_cast<float>(options.max_length()));
  if (result.size() >= min_num_points) return result;
  // Bisect the edge length: 'high' leaves too few points, 'low' enough.
  constexpr int kBisectionSteps = 8;
  float high = static_cast<float>(options.max_length());
  float low = high / 2.f;
  for (result = VoxelFilter(cropped, low);
       result.size() < min_num_points && low > 1e-3f;
       result = VoxelFilter(cropped, low)) {
    high = low;
    low /= 2.f;
  }
  for (int i = 0; i < kBisectionSteps; ++i) {
    const float middle = (low + high) / 2.f;
    PointCloud candidate = VoxelFilter(cropped, middle);
    if (candidate.size() >= min_num_points) {
      low = middle;
      result = std::move(candidate);
    } else {
      high = middle;
    }
  }
  return result;
}

}  // namespace sensor
}  // namespace thermal_slam
