#include "thermal_slam/calibration/camera_calibrator.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "glog/logging.h"
#include "thermal_slam/calibration/calibration_level.h"
#include "thermal_slam/calibration/calibration_views.h"
#include "thermal_slam/calibration/coarse_search.h"
#include "thermal_slam/calibration/segment_priors.h"

namespace thermal_slam {
namespace calibration {
namespace {

// Solves per level, each after re-linearising the views at the time offset
// and finding the edges again.
constexpr int kSolvesPerLevel = 2;
constexpr int kCoarseSweeps = 2;
// An edge's step must be this many times the pixel noise: a step edge is
// then placed to about a tenth of a pixel.
constexpr double kEdgeContrastInNoise = 10.;
// The edge search reaches this many blur sigmas (plus a pixel), and the
// visibility of a wall's foot or head as far up or down.
constexpr double kEdgeWindowInBlur = 3.;
// Iterations of each half's solve, from the whole data's solution.
constexpr int kSplitHalfIterations = 20;

std::string CorrectionText(const CameraCorrection& correction) {
  const Eigen::Vector3d rpy = CorrectionRollPitchYaw(correction);
  return absl::StrFormat(
      "roll %.3f pitch %.3f yaw %.3f deg, x %.2f y %.2f z %.2f cm, time "
      "offset %.1f ms",
      common::RadToDeg(rpy.x()), common::RadToDeg(rpy.y()),
      common::RadToDeg(rpy.z()), 100. * correction.translation[0],
      100. * correction.translation[1], 100. * correction.translation[2],
      1000. * correction.time_offset[0]);
}

absl::Status CheckData(const CalibrationData& data) {
  if (!data.camera.has_value()) {
    return absl::InvalidArgumentError("calibration: no camera intrinsics");
  }
  if (data.images.empty()) {
    return absl::InvalidArgumentError("calibration: no thermal images");
  }
  if (data.walls.columns.empty() || data.walls.heights.empty()) {
    return absl::InvalidArgumentError("calibration: no laser walls");
  }
  if (data.trajectory.empty()) {
    return absl::InvalidArgumentError("calibration: no trajectory");
  }
  return absl::OkStatus();
}

// The coarse-to-fine calibration of one CalibrationData.
class Calibrator {
 public:
  Calibrator(const CalibrationData& data,
             const CameraCalibratorOptions& options)
      : data_(data),
        options_(options),
        stated_(data.stated_laser_from_camera),
        context_{&*data.camera, &stated_, data.stated_time_offset, &segments_} {
    priors_.height = options.max_translation_error;
    priors_.tilt = options.max_rotation_error;
    fixed_ = options.held;
  }

  absl::StatusOr<CameraCalibrationResult> Run();

 private:
  // The views, the visibility with the stated values and the scales.
  absl::Status Prepare();
  // One level ('blur' in metres on the walls): visibility, points, (coarse
  // search,) solves.
  void RunLevel(double blur, bool first);
  // Solves with the level's points; the edges are found again first.
  CalibrationSolveResult Solve(double blur, bool first);
  // The uncertainty, and a last solve with the unconstrained parameters held
  // at the stated values.
  void Finish();
  // Of the parameters not fixed, at the correction.
  ParameterUncertainty Uncertainty() const;
  // Half the difference of the solutions on alternate segments' data.
  ParameterArray SplitHalfSpread();
  // Which segment means go into the camera: those of the parameters that
  // are not held.
  std::array<bool, kSegmentSize> IntoCamera() const {
    return {!fixed_[kTranslationZ], !fixed_[kRoll], !fixed_[kPitch]};
  }
  CalibrationSolveOptions SolveOptions() const {
    CalibrationSolveOptions solve_options;
    solve_options.num_threads = options_.num_threads;
    solve_options.fixed = fixed_;
    solve_options.bounds = Windows(options_);
    solve_options.segment_priors = priors_;
    // The segments' means stand for these (MoveSegmentMeans).
    solve_options.fixed[kTranslationZ] = true;
    solve_options.fixed[kRoll] = true;
    solve_options.fixed[kPitch] = true;
    return solve_options;
  }

  CalibrationProblemInputs Inputs() const {
    CalibrationProblemInputs inputs;
    inputs.context = &context_;
    inputs.views = &views_;
    inputs.images = &images_;
    inputs.points = &points_;
    inputs.edges = &edges_;
    inputs.consistency_sigma = consistency_sigma_;
    inputs.edge_sigma = edge_sigma_;
    inputs.gradient_noise = gradient_noise_;
    return inputs;
  }
  double Fx() const { return data_.camera->fx(); }
  // Metres of translation that move the image by about a pixel.
  double units_z() const { return result_.pixel_units[kTranslationZ]; }

  const CalibrationData& data_;
  const CameraCalibratorOptions options_;
  const StatedCamera stated_;
  // The segments' corrections (parameter blocks), their priors.
  std::vector<SegmentCorrection> segments_;
  SegmentPriors priors_;
  const CalibrationContext context_;
  CameraCorrection correction_;
  std::array<bool, kNumParameters> fixed_{};
  std::vector<ViewPose> views_;
  WallVisibility visibility_;
  std::vector<std::unique_ptr<ImagePyramid>> images_;
  std::vector<ObservedPoint> points_;
  std::vector<ObservedEdge> edges_;
  double consistency_sigma_ = 1.;
  double edge_sigma_ = 1.;
  double gradient_noise_ = 0.;
  CameraCalibrationResult result_;
};

absl::Status Calibrator::Prepare() {
  views_ = MakeViews(data_, data_.stated_time_offset,
                     options_.max_time_offset_error);
  if (views_.empty()) {
    return absl::InvalidArgumentError(
        "calibration: no thermal image lies within the trajectory's time "
        "span");
  }
  segments_.assign(views_.back().segment + 1, SegmentCorrection{});
  // The scales come from what the stated values see.
  VisibilityOptions visibility;
  visibility.num_threads = options_.num_threads;
  visibility_ = ComputeWallVisibility(
      data_, views_, data_.stated_laser_from_camera, 0., visibility);
  if (visibility_.points.empty()) {
    return absl::FailedPreconditionError(
        "calibration: no laser wall point is seen by two thermal images");
  }
  const double depth = visibility_.median_depth;
  const double rate = ImageMotionRate(views_, Fx(), depth);
  ParameterArray& units = result_.pixel_units;
  for (int i = kRoll; i <= kYaw; ++i) units[i] = 1. / Fx();
  for (int i = kTranslationX; i <= kTranslationZ; ++i) units[i] = depth / Fx();
  // A camera that never moved: a time offset changes nothing.
  units[kTimeOffset] = rate > 0. ? 1. / rate : options_.max_time_offset_error;
  result_.max_stddev_pixels = options_.max_stddev_pixels;
  result_.num_views = static_cast<int>(views_.size());
  result_.median_depth = depth;
  result_.image_motion_rate = rate;
  result_.image_noise = ImageNoise(data_, views_);
  // The information is taken in the images blurred by one pixel.
  gradient_noise_ = GradientNoiseGain(1.) * result_.image_noise;
  images_ = BuildPyramids(data_, views_, options_.num_threads);
  return absl::OkStatus();
}

CalibrationSolveResult Calibrator::Solve(const double blur, const bool first) {
  Relinearize(data_, data_.stated_time_offset + correction_.time_offset[0],
              &views_);
  EdgeSearchOptions search;
  search.window = 1.;
  if (first) search.window += options_.max_translation_error / units_z();
  search.min_contrast = kEdgeContrastInNoise * result_.image_noise;
  edges_ =
      FindWallEdges(visibility_, data_.walls, context_, views_, images_,
                    correction_, blur, search, options_.max_edges_per_view);
  const CalibrationProblemInputs inputs = Inputs();
  consistency_sigma_ =
      RobustSigma(ConsistencyResiduals(inputs, correction_), 1.);
  edge_sigma_ = RobustSigma(EdgeResiduals(inputs, correction_), 1.);
  const CalibrationSolveResult solve =
      SolveCalibration(Inputs(), SolveOptions(), &correction_, &segments_);
  MoveSegmentMeans(IntoCamera(), &segments_, &correction_);
  VLOG(1) << "blur " << blur << ": " << points_.size() << " points, "
          << edges_.size() << " edges, sigma " << consistency_sigma_
          << " degC / " << edge_sigma_ << " px, cost " << solve.initial_cost
          << " -> " << solve.final_cost << " in " << solve.num_iterations
          << " iterations: " << CorrectionText(correction_);
  return solve;
}

void Calibrator::RunLevel(const double blur, const bool first) {
  Relinearize(data_, data_.stated_time_offset + correction_.time_offset[0],
              &views_);
  VisibilityOptions visibility;
  // A camera off by up to the translation window still sees a wall's foot
  // that much above the floor.
  visibility.edge_reach =
      first ? options_.max_translation_error
            : std::max(kEdgeWindowInBlur * blur,
                       data_.walls.heights.size() >= 2
                           ? data_.walls.heights[1] - data_.walls.heights[0]
                           : 0.);
  visibility.world_blur = blur;
  visibility.num_threads = options_.num_threads;
  visibility_ = ComputeWallVisibility(
      data_, views_,
      CorrectedLaserFromCamera(data_.stated_laser_from_camera, correction_),
      correction_.time_offset[0], visibility);
  PointSelection selection;
  selection.world_blur = blur;
  selection.max_points = options_.max_points;
  selection.max_views_per_point = options_.max_views_per_point;
  points_ = SelectPoints(visibility_, context_, views_, correction_, selection);
  if (first) {
    edges_.clear();
    consistency_sigma_ =
        RobustSigma(ConsistencyResiduals(Inputs(), correction_), 1.);
    ParameterArray steps;
    const double blur_pixels = blur / units_z();
    for (int i = 0; i < kNumParameters; ++i) {
      steps[i] = std::max(blur_pixels, 1.) * result_.pixel_units[i];
    }
    // The walls are vertical: their consistency does not see the height.
    steps[kTranslationZ] = 0.;
    for (int i = 0; i < kNumParameters; ++i) {
      if (fixed_[i]) steps[i] = 0.;
    }
    CoarseSearch(Inputs(), steps, Windows(options_), kCoarseSweeps,
                 &correction_);
  }
  for (int solve = 0; solve < kSolvesPerLevel; ++solve) {
    Solve(blur, first && solve == 0);
  }
}

ParameterUncertainty Calibrator::Uncertainty() const {
  const CalibrationInformation information =
      ComputeInformation(Inputs(), correction_);
  return AnalyseInformation(information.consistency, information.edges,
                            information.noise, result_.pixel_units, fixed_,
                            options_.max_stddev_pixels);
}

ParameterArray Calibrator::SplitHalfSpread() {
  std::array<CameraCorrection, 2> halves;
  for (int half = 0; half < 2; ++half) {
    std::vector<ObservedPoint> points;
    for (const ObservedPoint& point : points_) {
      ObservedPoint kept{point.position, {}};
      for (const PointView& view : point.views) {
        if (views_[view.view].segment % 2 == half) kept.views.push_back(view);
      }
      if (kept.views.size() >= 2) points.push_back(std::move(kept));
    }
    std::vector<ObservedEdge> edges;
    for (const ObservedEdge& edge : edges_) {
      if (views_[edge.view].segment % 2 == half) edges.push_back(edge);
    }
    CalibrationProblemInputs inputs = Inputs();
    inputs.points = &points;
    inputs.edges = &edges;
    halves[half] = correction_;
    std::vector<SegmentCorrection> segments = segments_;
    CalibrationSolveOptions solve_options = SolveOptions();
    solve_options.max_num_iterations = kSplitHalfIterations;
    SolveCalibration(inputs, solve_options, &halves[half], &segments);
    MoveSegmentMeans(IntoCamera(), &segments, &halves[half]);
  }
  ParameterArray spread;
  for (int i = 0; i < kNumParameters; ++i) {
    spread[i] = 0.5 * std::abs(ParameterValue(i, halves[0]) -
                               ParameterValue(i, halves[1]));
  }
  return spread;
}

void Calibrator::Finish() {
  // The formal uncertainty, widened by how far the two halves of the data
  // (alternate segments) disagree: the residuals of one wall point are not
  // independent, and the trajectory's errors are not noise.
  const ParameterUncertainty formal = Uncertainty();
  const ParameterArray spread = SplitHalfSpread();
  for (int i = 0; i < kNumParameters; ++i) {
    const double stddev = std::hypot(formal.stddev[i], spread[i]);
    result_.uncertainty.stddev[i] = stddev;
    result_.uncertainty.constrained[i] =
        formal.constrained[i] &&
        stddev <= options_.max_stddev_pixels * result_.pixel_units[i];
  }
  bool any_unconstrained = false;
  for (int i = 0; i < kNumParameters; ++i) {
    if (result_.uncertainty.constrained[i]) continue;
    fixed_[i] = true;
    ParameterValue(i, &correction_) = 0.;
    any_unconstrained = true;
  }
  if (any_unconstrained) {
    Solve(0., false);
    const ParameterUncertainty rest = Uncertainty();
    for (int i = 0; i < kNumParameters; ++i) {
      if (fixed_[i]) continue;
      result_.uncertainty.stddev[i] = std::hypot(rest.stddev[i], spread[i]);
    }
  }
  const CalibrationProblemInputs inputs = Inputs();
  result_.consistency_sigma_stated =
      RobustSigma(ConsistencyResiduals(inputs, CameraCorrection()), 0.);
  result_.consistency_sigma_calibrated =
      RobustSigma(ConsistencyResiduals(inputs, correction_), 0.);
  result_.edge_sigma_stated =
      RobustSigma(EdgeResiduals(inputs, CameraCorrection()), 0.);
  result_.edge_sigma_calibrated =
      RobustSigma(EdgeResiduals(inputs, correction_), 0.);
  result_.num_points = static_cast<int>(points_.size());
  result_.num_point_views = 0;
  for (const ObservedPoint& point : points_) {
    result_.num_point_views += static_cast<int>(point.views.size());
  }
  result_.num_edges = static_cast<int>(edges_.size());
  result_.correction = correction_;
  result_.laser_from_camera =
      CorrectedLaserFromCamera(data_.stated_laser_from_camera, correction_);
  result_.time_offset = data_.stated_time_offset + correction_.time_offset[0];
}

absl::StatusOr<CameraCalibrationResult> Calibrator::Run() {
  if (absl::Status status = Prepare(); !status.ok()) return status;
  const std::vector<double> blurs = LevelBlurs(options_, result_.pixel_units);
  for (size_t level = 0; level < blurs.size(); ++level) {
    RunLevel(blurs[level], level == 0);
  }
  Finish();
  return result_;
}

}  // namespace

absl::StatusOr<CameraCalibrationResult> CalibrateCamera(
    const CalibrationData& data, const CameraCalibratorOptions& options) {
  if (absl::Status status = CheckData(data); !status.ok()) return status;
  Calibrator calibrator(data, options);
  return calibrator.Run();
}

}  // namespace calibration
}  // namespace thermal_slam
