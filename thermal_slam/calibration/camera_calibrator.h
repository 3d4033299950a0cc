#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CAMERA_CALIBRATOR_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CAMERA_CALIBRATOR_H_

#include <array>

#include "absl/status/statusor.h"
#include "common/math.h"
#include "common/rigid_transform.h"
#include "thermal_slam/calibration/calibration_data.h"
#include "thermal_slam/calibration/camera_correction.h"
#include "thermal_slam/calibration/parameter_uncertainty.h"

namespace thermal_slam {
namespace calibration {

// How CalibrateCamera searches. The windows are how far the stated values may
// be off; every other scale (grid steps, blur, edge search, the threshold of
// "constrained") comes from the camera model and the data.
struct CameraCalibratorOptions {
  // Largest error of the stated rotation about each laser axis (rad), of
  // each coordinate of the stated translation (m) and of the stated time
  // offset (s).
  double max_rotation_error = common::DegToRad(5.);
  double max_translation_error = 0.2;
  double max_time_offset_error = 0.2;
  // Wall points compared per level, views per point, edges per view: the
  // solver's work grows with their product.
  int max_points = 12000;
  int max_views_per_point = 16;
  int max_edges_per_view = 24;
  // A parameter whose standard deviation moves the image by more than this
  // many pixels is unconstrained: its stated value is kept.
  double max_stddev_pixels = 1.;
  // Parameters (Parameter order) held at their stated values throughout.
  std::array<bool, kNumParameters> held{};
  int num_threads = 1;
};

// What CalibrateCamera found.
struct CameraCalibrationResult {
  // The correction of the stated values; unconstrained parameters are 0.
  CameraCorrection correction;
  // The stated values with the correction.
  common::Rigid3d laser_from_camera;
  double time_offset = 0.;
  // Standard deviations and which parameters the data constrain (the
  // unconstrained ones were held at the stated value in the last solve).
  ParameterUncertainty uncertainty;
  // Per parameter, the change that moves the image by about one pixel (rad,
  // m at the median viewing distance, s at the typical image motion), and
  // the options' max_stddev_pixels.
  ParameterArray pixel_units{};
  double max_stddev_pixels = 0.;

  // The data: views used, wall points and their views compared at the
  // finest level, edges found there.
  int num_views = 0;
  int num_points = 0;
  int num_point_views = 0;
  int num_edges = 0;
  double median_depth = 0.;       // m, camera to the wall points seen
  double image_motion_rate = 0.;  // px/s, rms over the views
  double image_noise = 0.;        // degC, per pixel
  // Robust spread (degC) of a wall point's views about their mean at the
  // finest level, with the stated and with the calibrated values, and of the
  // edge residuals (pixels).
  double consistency_sigma_stated = 0.;
  double consistency_sigma_calibrated = 0.;
  double edge_sigma_stated = 0.;
  double edge_sigma_calibrated = 0.;
};

// Estimates the laser->camera extrinsic and the camera's time offset from
// 'data' (the trajectory and the walls held fixed), starting from the stated
// values: the extrinsic and time offset that make every wall point read the
// same temperature in all the images that see it (cross-view consistency),
// and that put the laser walls' heads (where they meet the ceiling; the feet
// at map z = 0 where no head is seen, FindWallEdges) on the thermal edges
// there. The images are
// first blurred (by a size on the walls) to reach over the windows of
// 'options', a coarse grid search takes the largest steps, Ceres refines
// each finer level. Every few views share a segment correction of the
// laser's height and tilt, which the 2D trajectory does not know; their means
// become the camera's z, roll and pitch (SegmentCorrection). The information
// (ComputeInformation, AnalyseInformation) and the spread between the two
// halves of the data tell which parameters the data constrain; the others
// are held at their stated values and the rest solved again.
// Errors: InvalidArgument when 'data' lacks a camera, images, walls or a
// trajectory, or no image overlaps the trajectory; FailedPrecondition when no
// wall point is seen by two images.
absl::StatusOr<CameraCalibrationResult> CalibrateCamera(
    const CalibrationData& data, const CameraCalibratorOptions& options);

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CAMERA_CALIBRATOR_H_
