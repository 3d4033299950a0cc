#ifndef THERMAL_SLAM_SENSOR_RANGE_DATA_H_
#define THERMAL_SLAM_SENSOR_RANGE_DATA_H_

#include <vector>

#include "Eigen/Core"
#include "common/rigid_transform.h"

namespace thermal_slam {
namespace sensor {

// Points in some frame (the frame is named by the variable holding them). After
// gravity compensation the points of a 2D scan lie in the plane z = 0.
using PointCloud = std::vector<Eigen::Vector3f>;

// One scan prepared for insertion into grids: the sensor origin, the returns
// (hit cells) and the misses (beams without a return, shortened to a fixed
// length: only free space along them).
struct RangeData {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  PointCloud returns;
  PointCloud misses;
  // Height of each return above the laser's level plane (m, along gravity)
  // before it was projected onto it, one per return; empty if unknown (a level
  // laser). A beam that ends far above or below the plane has passed over or
  // under whatever stands at the laser's height there.
  std::vector<float> return_heights;
  // Angle between adjacent beams of the scan (rad), with the returns in scan
  // order; 0 if unknown. Two consecutive returns this close in angle came
  // from neighbouring beams, with nothing measured between them.
  float beam_angle_step = 0.f;
};

PointCloud TransformPointCloud(const PointCloud& point_cloud,
                               const common::Rigid3f& transform);
// 'transform' must keep the vertical (a 2D pose lifted to 3D): the return
// heights are copied unchanged.
RangeData TransformRangeData(const RangeData& range_data,
                             const common::Rigid3f& transform);

}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_RANGE_DATA_H_
