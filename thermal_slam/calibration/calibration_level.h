#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATION_LEVEL_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATION_LEVEL_H_

#include <memory>
#include <vector>

#include "thermal_slam/calibration/calibration_data.h"
#include "thermal_slam/calibration/calibration_problem.h"
#include "thermal_slam/calibration/edge_detection.h"
#include "thermal_slam/calibration/image_pyramid.h"
#include "thermal_slam/calibration/wall_visibility.h"

namespace thermal_slam {
namespace calibration {

// The image pyramid of every view.
std::vector<std::unique_ptr<ImagePyramid>> BuildPyramids(
    const CalibrationData& data, const std::vector<ViewPose>& views,
    int num_threads);

// The image blur (pixels) of 'world_blur' metres at 'depth' metres.
double PixelBlur(const CalibrationContext& context, double world_blur,
                 double depth);

// The wall points a level compares: of the points 'visibility' found in at
// least three views, at most 'max_points' spread evenly over them (chosen
// without looking at the images, which would favour the current estimate),
// each with at most 'max_views_per_point' of its views, spread evenly, each
// sampled at the blur of 'world_blur' metres at the point's depth in it.
struct PointSelection {
  double world_blur = 0.;
  int max_points = 0;
  int max_views_per_point = 0;
};
std::vector<ObservedPoint> SelectPoints(const WallVisibility& visibility,
                                        const CalibrationContext& context,
                                        const std::vector<ViewPose>& views,
                                        const CameraCorrection& correction,
                                        const PointSelection& selection);

// The thermal edges of the feet and heads of the walls 'visibility' found,
// at most 'max_edges_per_view' per view spread over its columns: FindEdge
// with 'search' in the octave nearest 'world_blur' metres at the corner's
// depth, the window widened by three times that blur. The corners lie on
// the floor (map z = 0) and at walls.ceiling_height. Where the walls have a
// ceiling and some view sees a head, only the heads are used: a slab's
// soffit is cast flat, while the floor under construction has relief of
// several centimetres at the walls (notes: floors.md) that would bias the
// camera's height and pitch.
std::vector<ObservedEdge> FindWallEdges(
    const WallVisibility& visibility, const WallModel& walls,
    const CalibrationContext& context, const std::vector<ViewPose>& views,
    const std::vector<std::unique_ptr<ImagePyramid>>& images,
    const CameraCorrection& correction, double world_blur,
    const EdgeSearchOptions& search, int max_edges_per_view);

// 1.4826 times the median absolute value: the standard deviation of the
// normal part of residuals with outliers; 'fallback' for no residuals.
double RobustSigma(std::vector<double> residuals, double fallback);

// The residuals the solver starts from: every value of a point less the mean
// of its values, and the edges' offsets (pixels).
std::vector<double> ConsistencyResiduals(const CalibrationProblemInputs& inputs,
                                         const CameraCorrection& correction);
std::vector<double> EdgeResiduals(const CalibrationProblemInputs& inputs,
                                  const CameraCorrection& correction);

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATION_LEVEL_H_
