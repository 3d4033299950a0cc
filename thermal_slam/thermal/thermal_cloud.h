#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_CLOUD_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_CLOUD_H_

#include <cstdint>
#include <vector>

#include "Eigen/Core"
#include "common/rigid_transform.h"
#include "common/time.h"
#include "opencv2/core/mat.hpp"
#include "proto/thermal_options.pb.h"
#include "sensor/range_data.h"
#include "thermal_slam/thermal/camera_projector.h"

namespace thermal_slam {
namespace thermal {

// A scan point that is extruded into a vertical column of wall points: its
// position at sensor level (z = 0) and the horizontal wall normal fitted to its
// neighbours, pointing towards the laser; both in the node frame (the
// gravity-aligned laser frame of the node).
struct WallColumn {
  Eigen::Vector2f position;
  Eigen::Vector2f normal;
};

// One wall point that the camera saw, in the node frame.
struct ThermalPoint {
  Eigen::Vector3f position;
  Eigen::Vector2f normal;  // horizontal wall normal (unit)
  float temperature;       // degC, bilinear sample of the image
  float range;             // camera to point (m)
  float incidence;         // angle between the viewing ray and the normal (rad)
  float footprint;         // size of one pixel at the point (m)
  int32_t column;          // index of its WallColumn
};

// The thermal cloud of one node: its wall points coloured from one thermal
// frame.
struct ThermalCloud {
  common::Time node_time;
  common::Time image_time;
  // Camera centre at the image stamp, in the node frame.
  Eigen::Vector3f camera_position = Eigen::Vector3f::Zero();
  std::vector<ThermalPoint> points;
};

// Scan points of 'returns' (node frame, z = 0) between min_range and max_range
// of the laser that have a fitted wall normal: a line fitted (PCA) to the
// 2 * normal_estimation_half_window + 1 nearest points (k-d tree) within
// normal_estimation_radius, at least 3 of them.
std::vector<WallColumn> ComputeWallColumns(
    const sensor::PointCloud& returns,
    const proto::WallExtrusionOptions& extrusion,
    const proto::ThermalProjectionOptions& projection);

// The heights (z in the node frame, the laser at z = 0) a column is repeated
// at: from the floor (laser_height_above_floor below the laser) to the ceiling
// (floor_to_ceiling_height above the floor), floor_ceiling_margin inside, every
// vertical_spacing. Empty if the heights leave no room.
std::vector<float> ExtrusionHeights(double laser_height_above_floor,
                                    double floor_to_ceiling_height,
                                    const proto::WallExtrusionOptions& options);

// Projects the columns, repeated at 'heights', into the image 'celsius'
// (CV_32FC1, degC) of a camera placed at 'camera_from_node': drops points
// behind the camera, outside the image (border_pixels), beyond the viewing
// range or the incidence angle, and points hidden behind a nearer projected
// point of the same view (a depth buffer splatting each point over its
// footprint); samples the temperature bilinearly (NaN pixels drop the point);
// then cuts the columns where the image does not continue the surface the
// laser saw (CutDiscontinuousColumns).
ThermalCloud ComputeThermalCloud(
    const std::vector<WallColumn>& columns, const std::vector<float>& heights,
    const common::Rigid3d& camera_from_node, const CameraProjector& camera,
    const cv::Mat& celsius, const proto::ThermalProjectionOptions& options);

// Drops the points of each column (consecutive points with the same 'column',
// ascending height) that do not continue, in temperature, the surface at the
// laser's height (z = 0): the parts of a column extruded above a handrail or
// a pallet or through a window opening (see ColumnContinuityOptions).
// 'vertical_spacing' is the extrusion's. No-op when disabled.
void CutDiscontinuousColumns(double vertical_spacing,
                             const proto::ColumnContinuityOptions& options,
                             std::vector<ThermalPoint>* points);

// The view-dependent values of a wall point, split out of ComputeThermalCloud
// so that CompactThermalCloud recomputes them with the same arithmetic (bit for
// bit) instead of storing them:
// The point of 'column' at 'height' (node frame) in the camera frame given by
// rotation/translation (camera_from_node); its norm (as float) is the point's
// range, its z (as float) the depth.
Eigen::Vector3d WallPointInCamera(const Eigen::Matrix3d& rotation,
                                  const Eigen::Vector3d& translation,
                                  const WallColumn& column, float height);
// The cosine of the angle between the viewing ray (from 'camera_position' to
// 'position', 'range' away) and the horizontal 'normal'.
float CosIncidence(const Eigen::Vector3f& position,
                   const Eigen::Vector2f& normal,
                   const Eigen::Vector3f& camera_position, float range);
// ThermalPoint::incidence and ::footprint from the cosine above, the depth and
// the camera's focal length fx (pixels).
float IncidenceAngle(float cos_incidence);
float PixelFootprint(float depth, double fx);

// Bilinear interpolation of a CV_32FC1 image at 'pixel' (pixel centres at
// integer coordinates); NaN outside the image or next to a NaN pixel.
float SampleBilinear(const cv::Mat& image, const Eigen::Vector2d& pixel);

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_CLOUD_H_
