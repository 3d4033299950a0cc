#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_EDGE_DETECTION_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_EDGE_DETECTION_H_

#include <optional>

#include "Eigen/Core"
#include "thermal_slam/calibration/calibration_costs.h"
#include "thermal_slam/calibration/camera_correction.h"
#include "thermal_slam/calibration/image_sampler.h"
#include "thermal_slam/calibration/view_projection.h"

namespace thermal_slam {
namespace calibration {

// The foot (or head) of a laser wall column, where the wall meets the floor
// (ceiling): a corner point of the map and the wall's horizontal normal.
struct WallCorner {
  Eigen::Vector3d point;   // map frame
  Eigen::Vector2d normal;  // map frame, unit
  bool ceiling = false;    // false: the foot (the wall is above the corner)
};

// An edge found in one view's image near where a WallCorner projects.
struct EdgeMeasurement {
  Eigen::Vector2d point;   // on the edge (pixels)
  Eigen::Vector2d normal;  // unit normal of the projected wall-floor line
  double offset = 0.;      // signed distance from the projected corner (px)
  double contrast = 0.;    // degC across the edge (wall side minus other)
};

struct EdgeSearchOptions {
  // Pixels searched on either side of the projected corner, across the
  // projected wall-floor line.
  double window = 3.;
  // The smallest temperature step (degC) taken for an edge.
  double min_contrast = 1.;
  // The Gaussian blur of the image (pixels): the edge's profile is that wide.
  double blur = 0.;
};

// Looks for the thermal edge of 'corner' in 'image' of 'view': the image is
// sampled along the projected vertical through the projected corner, every
// half pixel over +-window; the edge is where the sampled profile changes
// most (to a fraction of a pixel by a parabola), if the step across it
// (2 + 2 blur pixels either side) is at least min_contrast and no place of
// the window farther than that from it changes half as much. Nullopt if
// there is no such edge, it lies at the window's end, or the profile leaves
// the image.
std::optional<EdgeMeasurement> FindEdge(const CalibrationContext& context,
                                        const ViewPose& view,
                                        const ImageSampler& image,
                                        const CameraCorrection& correction,
                                        const WallCorner& corner,
                                        const EdgeSearchOptions& options);

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_EDGE_DETECTION_H_
