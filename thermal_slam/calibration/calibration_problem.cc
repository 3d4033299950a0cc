#include "thermal_slam/calibration/calibration_problem.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "ceres/ceres.h"
#include "glog/logging.h"
#include "thermal_slam/calibration/segment_priors.h"

namespace thermal_slam {
namespace calibration {
namespace {

using Matrix7 = Eigen::Matrix<double, kNumParameters, kNumParameters>;
// Columns of a residual's Jacobian row: the seven, then its segment's.
constexpr int kLocal = kNumParameters + kSegmentSize;
using LocalRows = Eigen::Matrix<double, Eigen::Dynamic, kLocal>;

// The Cauchy loss of a whitened residual r, rho(r^2) = a^2 log(1 + r^2 /
// a^2) with a = kLossScale, and its weight rho'(r^2).
double RobustWeight(const double r) {
  return 1. / (1. + r * r / (kLossScale * kLossScale));
}

double RobustCost(const double r) {
  return kLossScale * kLossScale *
         std::log1p(r * r / (kLossScale * kLossScale));
}

// Holds the parameters of 'block' (offset 'first' in Parameter order, 'size'
// of them) that 'fixed' says, or the whole block.
void FixParameters(const std::array<bool, kNumParameters>& fixed,
                   const int first, const int size, double* block,
                   ceres::Problem* problem) {
  std::vector<int> constant;
  for (int i = 0; i < size; ++i) {
    if (fixed[first + i]) constant.push_back(i);
  }
  if (constant.empty()) return;
  if (static_cast<int>(constant.size()) == size) {
    problem->SetParameterBlockConstant(block);
  } else {
    problem->SetManifold(block, new ceres::SubsetManifold(size, constant));
  }
}

// Keeps each parameter within +-bounds (clamping its start).
void BoundParameters(const ParameterArray& bounds, CameraCorrection* correction,
                     ceres::Problem* problem) {
  for (int i = 0; i < kNumParameters; ++i) {
    if (!(bounds[i] > 0.)) continue;
    double* const block = i < kTranslationX ? correction->rotation.data()
                          : i < kTimeOffset ? correction->translation.data()
                                            : correction->time_offset.data();
    const int index = i < kTranslationX ? i
                      : i < kTimeOffset ? i - kTranslationX
                                        : 0;
    block[index] = std::clamp(block[index], -bounds[i], bounds[i]);
    problem->SetParameterLowerBound(block, index, -bounds[i]);
    problem->SetParameterUpperBound(block, index, bounds[i]);
  }
}

// The pixel of a map point in a view as a function of the correction.
class ProjectionFunctor {
 public:
  ProjectionFunctor(const CalibrationContext* context, const ViewPose* view,
                    const Eigen::Vector3d& point)
      : context_(context), view_(view), point_(point) {}

  template <typename T>
  bool operator()(const T* rotation, const T* translation, const T* time_offset,
                  const T* segment, T* pixel) const {
    const Eigen::Matrix<T, 3, 1> p = MapPointInCamera(
        *view_, *context_->stated, context_->stated_time_offset, rotation,
        translation, time_offset, segment, point_);
    if (!(p.z() > T(kMinProjectionDepth))) return false;
    const Eigen::Matrix<T, 2, 1> projected =
        context_->camera->ProjectUnchecked(p);
    pixel[0] = projected.x();
    pixel[1] = projected.y();
    return true;
  }

 private:
  const CalibrationContext* context_;
  const ViewPose* view_;
  const Eigen::Vector3d point_;
};

// Evaluates 'cost' (blocks: rotation, translation, time offset, segment
// [, temperature]): the residuals and their Jacobian rows over the seven and
// the segment (and the derivative by the temperature). False if it cannot
// be evaluated.
bool Linearize(const ceres::CostFunction& cost, CameraCorrection correction,
               SegmentCorrection segment, double temperature, LocalRows* rows,
               Eigen::VectorXd* residuals, double* d_temperature) {
  const int m = cost.num_residuals();
  double* parameters[5] = {
      correction.rotation.data(), correction.translation.data(),
      correction.time_offset.data(), segment.data(), &temperature};
  std::vector<double> j_rotation(3 * m), j_translation(3 * m), j_time(m),
      j_segment(kSegmentSize * m), j_temperature(m);
  double* jacobians[5] = {j_rotation.data(), j_translation.data(),
                          j_time.data(), j_segment.data(),
                          j_temperature.data()};
  residuals->resize(m);
  if (!cost.Evaluate(parameters, residuals->data(), jacobians)) return false;
  rows->resize(m, kLocal);
  for (int r = 0; r < m; ++r) {
    for (int c = 0; c < 3; ++c) {
      (*rows)(r, c) = j_rotation[3 * r + c];
      (*rows)(r, 3 + c) = j_translation[3 * r + c];
    }
    (*rows)(r, 6) = j_time[r];
    for (int c = 0; c < kSegmentSize; ++c) {
      (*rows)(r, kNumParameters + c) = j_segment[kSegmentSize * r + c];
    }
  }
  if (d_temperature != nullptr) *d_temperature = j_temperature[0];
  return true;
}

}  // namespace

std::vector<std::optional<double>> SampleViews(
    const CalibrationProblemInputs& inputs, const ObservedPoint& point,
    const CameraCorrection& correction) {
  std::vector<std::optional<double>> values;
  values.reserve(point.views.size());
  for (const PointView& view : point.views) {
    const std::optional<Eigen::Vector2d> pixel =
        ProjectMapPoint(*inputs.context, (*inputs.views)[view.view], correction,
                        point.position);
    const ImagePyramid& image = *(*inputs.images)[view.view];
    if (!pixel.has_value() || !image.Inside(*pixel, kInterpolationBorder)) {
      values.push_back(std::nullopt);
    } else {
      values.push_back(image.Sample(pixel->x(), pixel->y(), view.blend));
    }
  }
  return values;
}

namespace {

// The mean of the values there are, and how many; nullopt for fewer than 2.
std::optional<double> MeanOf(const std::vector<std::optional<double>>& values) {
  double sum = 0.;
  int n = 0;
  for (const std::optional<double>& value : values) {
    if (value.has_value()) {
      sum += *value;
      ++n;
    }
  }
  if (n < 2) return std::nullopt;
  return sum / n;
}

}  // namespace

double ConsistencyScore(const CalibrationProblemInputs& inputs,
                        const CameraCorrection& correction) {
  double cost = 0.;
  int64_t count = 0;
  for (const ObservedPoint& point : *inputs.points) {
    const std::vector<std::optional<double>> values =
        SampleViews(inputs, point, correction);
    const std::optional<double> mean = MeanOf(values);
    if (!mean.has_value()) continue;
    for (const std::optional<double>& value : values) {
      if (!value.has_value()) continue;
      cost += RobustCost((*value - *mean) / inputs.consistency_sigma);
      ++count;
    }
  }
  return count > 0 ? cost / count : 0.;
}

CalibrationSolveResult SolveCalibration(
    const CalibrationProblemInputs& inputs,
    const CalibrationSolveOptions& options, CameraCorrection* correction,
    std::vector<SegmentCorrection>* segments) {
  ceres::Problem problem;
  double* const rotation = correction->rotation.data();
  double* const translation = correction->translation.data();
  double* const time_offset = correction->time_offset.data();
  auto* ordering = new ceres::ParameterBlockOrdering;
  for (double* block : {rotation, translation, time_offset}) {
    problem.AddParameterBlock(block, block == time_offset ? 1 : 3);
    ordering->AddElementToGroup(block, 1);
  }
  std::vector<bool> used(segments->size(), false);
  const auto segment_of = [&](const int view) {
    const int s = (*inputs.views)[view].segment;
    if (!used[s]) {
      used[s] = true;
      problem.AddParameterBlock((*segments)[s].data(), kSegmentSize);
      ordering->AddElementToGroup((*segments)[s].data(), 1);
    }
    return (*segments)[s].data();
  };
  // The problem deletes a shared loss once.
  ceres::LossFunction* const loss = new ceres::CauchyLoss(kLossScale);
  std::vector<double> temperatures(inputs.points->size());
  for (size_t i = 0; i < inputs.points->size(); ++i) {
    const ObservedPoint& point = (*inputs.points)[i];
    const std::vector<std::optional<double>> values =
        SampleViews(inputs, point, *correction);
    const std::optional<double> mean = MeanOf(values);
    if (!mean.has_value()) continue;
    temperatures[i] = *mean;
    for (size_t v = 0; v < values.size(); ++v) {
      if (!values[v].has_value()) continue;
      const PointView& view = point.views[v];
      problem.AddResidualBlock(
          ConsistencyCost::Create(inputs.context, &(*inputs.views)[view.view],
                                  (*inputs.images)[view.view].get(), view.blend,
                                  point.position,
                                  1. / inputs.consistency_sigma),
          loss, rotation, translation, time_offset, segment_of(view.view),
          &temperatures[i]);
    }
    ordering->AddElementToGroup(&temperatures[i], 0);
  }
  for (const ObservedEdge& edge : *inputs.edges) {
    problem.AddResidualBlock(
        EdgeCost::Create(inputs.context, &(*inputs.views)[edge.view],
                         edge.corner, edge.point, edge.normal,
                         1. / inputs.edge_sigma),
        loss, rotation, translation, time_offset, segment_of(edge.view));
  }
  AddSegmentPriors(options.segment_priors, used, segments, &problem);
  for (size_t s = 0; s < used.size(); ++s) {
    if (!used[s]) continue;
    if (!options.estimate_segments) {
      problem.SetParameterBlockConstant((*segments)[s].data());
    } else if (!options.estimate_segment_heights) {
      problem.SetManifold((*segments)[s].data(),
                          new ceres::SubsetManifold(kSegmentSize, {0}));
    }
  }
  FixParameters(options.fixed, kRoll, 3, rotation, &problem);
  FixParameters(options.fixed, kTranslationX, 3, translation, &problem);
  FixParameters(options.fixed, kTimeOffset, 1, time_offset, &problem);
  BoundParameters(options.bounds, correction, &problem);

  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_SCHUR;
  solver_options.linear_solver_ordering.reset(ordering);
  solver_options.max_num_iterations = options.max_num_iterations;
  solver_options.num_threads = options.num_threads;
  solver_options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);
  VLOG(1) << summary.BriefReport();

  CalibrationSolveResult result;
  result.converged = summary.termination_type == ceres::CONVERGENCE;
  result.num_iterations = static_cast<int>(summary.iterations.size());
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  return result;
}

namespace {

// Where the information is linearised: one pixel of blur.
const ImagePyramid::Blend kInformationBlend{1, 0.};

// One point's consistency information (its temperature eliminated) and
// what the images' noise contributes to it, the segments held.
void AddPointInformation(const CalibrationProblemInputs& inputs,
                         const ObservedPoint& point,
                         const CameraCorrection& correction,
                         CalibrationInformation* information) {
  const std::vector<std::optional<double>> values =
      SampleViews(inputs, point, correction);
  const std::optional<double> mean = MeanOf(values);
  if (!mean.has_value()) return;
  const double noise_weight =
      std::pow(inputs.gradient_noise / inputs.consistency_sigma, 2.);
  const CalibrationContext& context = *inputs.context;
  Eigen::Matrix<double, 1, kNumParameters> sum_row =
      Eigen::Matrix<double, 1, kNumParameters>::Zero();
  double sum_t2 = 0.;
  LocalRows rows;
  Eigen::VectorXd residual;
  for (size_t v = 0; v < values.size(); ++v) {
    if (!values[v].has_value()) continue;
    const PointView& point_view = point.views[v];
    const ViewPose* view = &(*inputs.views)[point_view.view];
    SegmentCorrection segment;
    std::copy_n(context.SegmentOf(*view), kSegmentSize, segment.begin());
    const std::unique_ptr<ceres::CostFunction> cost(ConsistencyCost::Create(
        &context, view, (*inputs.images)[point_view.view].get(),
        kInformationBlend, point.position, 1. / inputs.consistency_sigma));
    double d_t = 0.;
    if (!Linearize(*cost, correction, segment, *mean, &rows, &residual, &d_t)) {
      continue;
    }
    const double w = RobustWeight(residual[0]);
    const auto row = rows.leftCols<kNumParameters>();
    information->consistency += w * row.transpose() * row;
    sum_row += w * d_t * row;
    sum_t2 += w * d_t * d_t;
    const ceres::AutoDiffCostFunction<ProjectionFunctor, 2, 3, 3, 1,
                                      kSegmentSize>
        projection(new ProjectionFunctor(&context, view, point.position));
    if (Linearize(projection, correction, segment, 0., &rows, &residual,
                  nullptr)) {
      const auto pixel = rows.leftCols<kNumParameters>();
      information->noise += w * noise_weight * pixel.transpose() * pixel;
    }
  }
  if (sum_t2 > 0.) {
    information->consistency -= sum_row.transpose() * sum_row / sum_t2;
  }
}

}  // namespace

CalibrationInformation ComputeInformation(
    const CalibrationProblemInputs& inputs,
    const CameraCorrection& correction) {
  CalibrationInformation information;
  information.consistency.setZero();
  information.edges.setZero();
  information.noise.setZero();
  for (const ObservedPoint& point : *inputs.points) {
    AddPointInformation(inputs, point, correction, &information);
  }
  LocalRows rows;
  Eigen::VectorXd residual;
  for (const ObservedEdge& edge : *inputs.edges) {
    const ViewPose& view = (*inputs.views)[edge.view];
    SegmentCorrection segment;
    std::copy_n(inputs.context->SegmentOf(view), kSegmentSize, segment.begin());
    const std::unique_ptr<ceres::CostFunction> cost(
        EdgeCost::Create(inputs.context, &view, edge.corner, edge.point,
                         edge.normal, 1. / inputs.edge_sigma));
    if (Linearize(*cost, correction, segment, 0., &rows, &residual, nullptr)) {
      const auto row = rows.leftCols<kNumParameters>();
      information.edges += RobustWeight(residual[0]) * row.transpose() * row;
    }
  }
  return information;
}

}  // namespace calibration
}  // namespace thermal_slam
