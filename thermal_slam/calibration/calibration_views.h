#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATION_VIEWS_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATION_VIEWS_H_

#include <optional>
#include <vector>

#include "thermal_slam/calibration/calibration_data.h"
#include "thermal_slam/calibration/camera_calibrator.h"
#include "thermal_slam/calibration/view_projection.h"

namespace thermal_slam {
namespace calibration {

// The views CalibrateCamera compares and the scales it derives from them.

// Consecutive views that share one segment correction (the floor under the
// robot and the IMU's tilt error): a few seconds of a site robot's drive.
inline constexpr int kViewsPerSegment = 5;

// The pose of image 'image' at the time offset, or nullopt outside the
// trajectory.
std::optional<ViewPose> ViewOf(const CalibrationData& data, int image,
                               double time_offset);

// The views of the images within the trajectory (by 'window' seconds either
// side), linearised at 'time_offset', kViewsPerSegment to a segment.
std::vector<ViewPose> MakeViews(const CalibrationData& data, double time_offset,
                                double window);

// The views linearised again at 'time_offset' (their segments kept).
void Relinearize(const CalibrationData& data, double time_offset,
                 std::vector<ViewPose>* views);

// RMS over the views of |yaw rate| fx + |velocity| fx / depth (px/s): how
// fast the image moves, for the time offset's pixel unit.
double ImageMotionRate(const std::vector<ViewPose>& views, double fx,
                       double depth);

// The median of the images' pixel noise (EstimateImageNoise) over up to 64
// of the views.
double ImageNoise(const CalibrationData& data,
                  const std::vector<ViewPose>& views);

// The blur of each level in metres on the walls: a quarter of the windows'
// largest reach in pixels at the median viewing distance, halving while
// that is at least a pixel there, then none.
std::vector<double> LevelBlurs(const CameraCalibratorOptions& options,
                               const ParameterArray& pixel_units);

// The options' windows per parameter.
ParameterArray Windows(const CameraCalibratorOptions& options);

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATION_VIEWS_H_
