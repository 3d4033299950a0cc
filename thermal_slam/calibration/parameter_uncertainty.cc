#include "thermal_slam/calibration/parameter_uncertainty.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "Eigen/Eigenvalues"

namespace thermal_slam {
namespace calibration {
namespace {

using Matrix7 = Eigen::Matrix<double, kNumParameters, kNumParameters>;

// A parameter that makes up this much of a direction (its squared share of
// the unit eigenvector) takes that direction's uncertainty.
constexpr double kMinShare = 0.25;
// Eigenvalues below this fraction of the largest are no information.
constexpr double kMinRelativeEigenvalue = 1e-9;

// The rows and columns 'free' of D M D, D = diag(pixel_units).
Eigen::MatrixXd FreeInPixelUnits(const Matrix7& matrix,
                                 const ParameterArray& pixel_units,
                                 const std::vector<int>& free) {
  const int n = static_cast<int>(free.size());
  Eigen::MatrixXd scaled(n, n);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      scaled(a, b) = pixel_units[free[a]] * matrix(free[a], free[b]) *
                     pixel_units[free[b]];
    }
  }
  return scaled;
}

// The consistency's information beyond the noise's, along the directions
// where it is more than kSignalOverNoise times the noise's.
Eigen::MatrixXd SignalOf(const Eigen::MatrixXd& consistency,
                         Eigen::MatrixXd noise) {
  const int n = static_cast<int>(noise.rows());
  // A direction the noise does not reach (a camera that never moves: the
  // time offset) still needs a positive definite pair.
  const double scale = std::max(
      {noise.diagonal().maxCoeff(), consistency.diagonal().maxCoeff(), 1e-300});
  noise.diagonal().array() += kMinRelativeEigenvalue * scale;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> pair(
      consistency, noise);
  // consistency = noise V L V^T noise with V^T noise V = I.
  Eigen::VectorXd signal(n);
  for (int j = 0; j < n; ++j) {
    const double ratio = pair.eigenvalues()[j];
    signal[j] = ratio > kSignalOverNoise ? ratio - 1. : 0.;
  }
  const Eigen::MatrixXd basis = noise * pair.eigenvectors();
  return basis * signal.asDiagonal() * basis.transpose();
}

}  // namespace

ParameterUncertainty AnalyseInformation(
    const Matrix7& consistency, const Matrix7& edges, const Matrix7& noise,
    const ParameterArray& pixel_units,
    const std::array<bool, kNumParameters>& fixed,
    const double max_stddev_pixels) {
  std::vector<int> free;
  for (int i = 0; i < kNumParameters; ++i) {
    if (!fixed[i]) free.push_back(i);
  }
  ParameterUncertainty result;
  result.constrained.fill(true);
  const int n = static_cast<int>(free.size());
  if (n == 0) return result;
  const Eigen::MatrixXd information =
      SignalOf(FreeInPixelUnits(consistency, pixel_units, free),
               FreeInPixelUnits(noise, pixel_units, free)) +
      FreeInPixelUnits(edges, pixel_units, free);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(information);
  const Eigen::VectorXd& values = solver.eigenvalues();
  const double largest = values.maxCoeff();
  for (int a = 0; a < n; ++a) {
    double variance = 0.;
    for (int j = 0; j < n; ++j) {
      const double share = std::pow(solver.eigenvectors()(a, j), 2.);
      if (!(largest > 0.) || values[j] <= kMinRelativeEigenvalue * largest) {
        if (share >= kMinShare) {
          variance = std::numeric_limits<double>::infinity();
        }
        continue;
      }
      variance += share / values[j];
    }
    const double stddev_pixels = std::sqrt(variance);
    result.stddev[free[a]] = stddev_pixels * pixel_units[free[a]];
    result.constrained[free[a]] = stddev_pixels <= max_stddev_pixels;
  }
  return result;
}

}  // namespace calibration
}  // namespace thermal_slam
