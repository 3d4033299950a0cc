#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATION_PROBLEM_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATION_PROBLEM_H_

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "Eigen/Core"
#include "common/math.h"
#include "thermal_slam/calibration/calibration_costs.h"
#include "thermal_slam/calibration/camera_correction.h"
#include "thermal_slam/calibration/image_pyramid.h"
#include "thermal_slam/calibration/view_projection.h"

namespace thermal_slam {
namespace calibration {

// One view of a wall point: the view's index and the blur it is sampled at.
struct PointView {
  int view = 0;
  ImagePyramid::Blend blend;
};

// A wall point (map frame) and the views whose images it is compared in.
struct ObservedPoint {
  Eigen::Vector3d position;
  std::vector<PointView> views;  // at least two
};

// A laser wall's foot or head and the thermal edge found for it in a view.
struct ObservedEdge {
  int view = 0;
  Eigen::Vector3d corner;  // map frame
  Eigen::Vector2d point;   // the edge point found (pixels)
  Eigen::Vector2d normal;  // the projected line's unit normal
};

// The data of one calibration problem; pointers must outlive the solve.
struct CalibrationProblemInputs {
  const CalibrationContext* context = nullptr;
  const std::vector<ViewPose>* views = nullptr;
  // One per view.
  const std::vector<std::unique_ptr<ImagePyramid>>* images = nullptr;
  const std::vector<ObservedPoint>* points = nullptr;
  const std::vector<ObservedEdge>* edges = nullptr;
  // The residuals' scales (degC, pixels): each residual is divided by its
  // scale and robustified with a Cauchy loss at kLossScale of them.
  double consistency_sigma = 1.;
  double edge_sigma = 1.;
  // Standard deviation (degC per pixel) of the gradient that the images'
  // pixel noise alone gives in octave 1 of their pyramids (ComputeInformation).
  double gradient_noise = 0.;
};

// Residuals farther than this many scales from zero weigh less (a Cauchy
// loss: a sample that reads another surface, across an occlusion or a
// floor edge, hardly counts).
inline constexpr double kLossScale = 2.;
// The bicubic interpolation reads two pixels either side: closer to the
// image's border it reads repeated border pixels.
inline constexpr double kInterpolationBorder = 2.;

// How the segments' corrections (SegmentCorrection) are held: each within
// a prior (a residual of value / prior per component).
struct SegmentPriors {
  double height = 0.2;                 // m
  double tilt = common::DegToRad(5.);  // rad
};

struct CalibrationSolveOptions {
  int max_num_iterations = 50;
  int num_threads = 1;
  // Parameters (Parameter order) held at their value.
  std::array<bool, kNumParameters> fixed{};
  // Each parameter stays within +-bounds[i] (its unit; 0: unbounded).
  ParameterArray bounds{};
  // Whether the segments' corrections are estimated (else held at their
  // values), and how. Their means cannot be told from the camera's roll,
  // pitch and height (z): hold those when they are estimated, and move the
  // means into them afterwards (MoveSegmentMeans).
  bool estimate_segments = true;
  // Whether their heights are estimated too (else only their tilts).
  bool estimate_segment_heights = true;
  SegmentPriors segment_priors;
};

struct CalibrationSolveResult {
  bool converged = false;
  int num_iterations = 0;
  double initial_cost = 0.;
  double final_cost = 0.;
};

// Minimises the consistency residuals of every point in its views plus the
// edge residuals over the correction and the segments' corrections
// (Levenberg-Marquardt, the points' temperatures eliminated by the Schur
// complement), starting from and writing to 'correction' and 'segments'
// (the vector inputs.context->segments points to).
CalibrationSolveResult SolveCalibration(
    const CalibrationProblemInputs& inputs,
    const CalibrationSolveOptions& options, CameraCorrection* correction,
    std::vector<SegmentCorrection>* segments);

// The information the data hold about the seven parameters at
// 'correction', the segments' corrections held (the inverse of the seven's
// covariance given them): the Gauss-Newton J^T W J of the consistency
// residuals (W the robust loss's weights, the points' temperatures eliminated)
// and of the edge residuals. The consistency residuals are linearised in the
// images blurred by one pixel (ImagePyramid octave 1), where the pixel noise
// adds little to the gradient; 'noise' is what the noise alone gives them
// there: each residual's pixel Jacobian P contributes gradient_noise^2 P^T P
// / consistency_sigma^2. In a flat image the consistency's information is no
// more than that.
struct CalibrationInformation {
  Eigen::Matrix<double, kNumParameters, kNumParameters> consistency;
  Eigen::Matrix<double, kNumParameters, kNumParameters> edges;
  Eigen::Matrix<double, kNumParameters, kNumParameters> noise;
};
CalibrationInformation ComputeInformation(
    const CalibrationProblemInputs& inputs, const CameraCorrection& correction);

// The values of 'point' in its views (nullopt where it comes closer than
// kInterpolationBorder to the image's border or lies behind the camera) with
// 'correction'.
std::vector<std::optional<double>> SampleViews(
    const CalibrationProblemInputs& inputs, const ObservedPoint& point,
    const CameraCorrection& correction);

// The consistency cost of 'correction' without the solver: the mean over the
// views of every point of the robust (Cauchy) cost of (value - mean of the
// point's values) / consistency_sigma; points with fewer than two values in the
// image are left out. For the coarse search and the tests.
double ConsistencyScore(const CalibrationProblemInputs& inputs,
                        const CameraCorrection& correction);

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_CALIBRATION_PROBLEM_H_
