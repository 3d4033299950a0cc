#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_WALL_IMAGE_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_WALL_IMAGE_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "opencv2/core.hpp"
#include "proto/curing_options.pb.h"
#include "thermal_slam/curing/colour_scale.h"
#include "thermal_slam/curing/site_series.h"

namespace thermal_slam {
namespace curing {

// A numbered marker drawn on a wall image (an alert's location).
struct WallMarker {
  double u = 0.;
  double v = 0.;
  std::string label;
};

// The wall unrolled: u (along the wall from its start) to the right, v (up
// from its bottom edge) up. Every measurement point paints the cell of the
// measurement grid around it (the grid spacing is the median spacing of the
// points' u and v); NaN values paint the "no value" grey, wall area without
// points a lighter grey. BGR, 8 bit.
cv::Mat RenderWallImage(const Wall& wall,
                        const std::vector<const MeasurementPoint*>& points,
                        const std::vector<double>& values,
                        const ColourScale& scale,
                        const std::vector<WallMarker>& markers,
                        const proto::CuringReportOptions& options);

// The image as a "data:image/png;base64,..." URI.
absl::StatusOr<std::string> PngDataUri(const cv::Mat& image);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_WALL_IMAGE_H_
