#ifndef THERMAL_SLAM_THERMAL_SLAM_MAP_RENDERING_H_
#define THERMAL_SLAM_THERMAL_SLAM_MAP_RENDERING_H_

#include <vector>

#include "Eigen/Core"
#include "absl/status/status.h"
#include "common/rigid_transform.h"
#include "opencv2/core/mat.hpp"
#include "proto/map_output_options.pb.h"
#include "proto/submaps_options.pb.h"
#include "sensor/range_data.h"

namespace thermal_slam {

// An occupancy image of the whole map in ROS map_server's convention: 254 free,
// 0 occupied, 205 unknown; row 0 is the top (largest y).
struct OccupancyImage {
  cv::Mat pixels;  // CV_8UC1
  double resolution = 0.;
  // World coordinates of the lower-left corner of the lower-left pixel.
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();

  // The pixel (column, row) of a world point.
  cv::Point ToPixel(const Eigen::Vector2d& point) const;
  // True if the world point lies in a free pixel (the laser saw through it);
  // false for occupied, uncertain and unknown pixels and outside the image.
  bool IsFree(const Eigen::Vector2d& point) const;
};

// OK if max_side_in_pixels >= 0; otherwise an error naming the field.
absl::Status ValidateMapOutputOptions(const proto::MapOutputOptions& options);

// Inserts every scan, placed with its global pose, into one probability grid
// with the submaps' resolution (doubled as often as needed to keep both sides
// within map_output.max_side_in_pixels) and inserter, and turns it into an
// occupancy image. 'scans_in_local' are the scans in the trajectory's local
// frame with their local poses: a scan moves by global_pose * local_pose^-1.
struct PlacedScan {
  common::Rigid3d local_pose;
  common::Rigid3d global_pose;
  sensor::RangeData range_data_in_local;
};
OccupancyImage RenderOccupancy(const std::vector<PlacedScan>& scans,
                               const proto::SubmapsOptions& submaps_options,
                               const proto::MapOutputOptions& map_output);

// A colour copy of the occupancy image with the trajectory drawn on it (blue
// line), its start as a green dot and its end as a red dot.
cv::Mat DrawTrajectory(const OccupancyImage& map,
                       const std::vector<Eigen::Vector2d>& trajectory);

}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_MAP_RENDERING_H_
