#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_PARAMETER_UNCERTAINTY_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_PARAMETER_UNCERTAINTY_H_

#include <array>
#include <cstdint>

#include "Eigen/Core"
#include "thermal_slam/calibration/camera_correction.h"

namespace thermal_slam {
namespace calibration {

// The standard deviation of each parameter and whether the data constrain it.
struct ParameterUncertainty {
  // In the parameter's unit (rad, m, s); infinity where the information has
  // no curvature along a direction the parameter takes part in.
  ParameterArray stddev{};
  std::array<bool, kNumParameters> constrained{};
};

// The standard deviations of the parameters that are not 'fixed' (the
// fixed ones get 0 and count as constrained) and which ones the data
// constrain, from the consistency's and the edges' information and what the
// images' noise alone would give the consistency (CalibrationInformation).
// In 'pixel_units' (per parameter, the change that moves the image by about
// one pixel):
//  - the consistency's information counts only along directions where it is
//    more than kSignalOverNoise times the noise's (the generalised
//    eigenvectors of the pair), less the noise's: in a flat image the
//    gradient is noise;
//  - with the edges' added, directions with eigenvalue below 1e-9 of the
//    largest hold no information, and a parameter that makes up at least a
//    quarter of one is unconstrained (infinite standard deviation); the
//    others' variances are the rest's inverse;
//  - a parameter whose standard deviation exceeds 'max_stddev_pixels' pixel
//    units is unconstrained too.
ParameterUncertainty AnalyseInformation(
    const Eigen::Matrix<double, kNumParameters, kNumParameters>& consistency,
    const Eigen::Matrix<double, kNumParameters, kNumParameters>& edges,
    const Eigen::Matrix<double, kNumParameters, kNumParameters>& noise,
    const ParameterArray& pixel_units,
    const std::array<bool, kNumParameters>& fixed, double max_stddev_pixels);

// Information more than this many times the noise's counts as signal.
inline constexpr double kSignalOverNoise = 2.;

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_PARAMETER_UNCERTAINTY_H_
