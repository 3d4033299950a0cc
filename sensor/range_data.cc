#include "sensor/range_data.h"

namespace thermal_slam {
namespace sensor {

PointCloud TransformPointCloud(const PointCloud& point_cloud,
                               const common::Rigid3f& transform) {
  PointCloud result;
  result.reserve(point_cloud.size());
  for (const Eigen::Vector3f& point : point_cloud)
    result.push_back(transform * point);
  return result;
}

RangeData TransformRangeData(const RangeData& range_data,
                             const common::Rigid3f& transform) {
  return RangeData{transform * range_data.origin,
                   TransformPointCloud(range_data.returns, transform),
                   TransformPointCloud(range_data.misses, transform),
                   range_data.return_heights, range_data.beam_angle_step};
}

}  // namespace sensor
}  // namespace thermal_slam
