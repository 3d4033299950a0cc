#ifndef THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_COARSE_SEARCH_H_
#define THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_COARSE_SEARCH_H_

#include "thermal_slam/calibration/calibration_problem.h"
#include "thermal_slam/calibration/camera_correction.h"

namespace thermal_slam {
namespace calibration {

// A search over a grid before the solver, for errors of the stated values
// beyond the reach of its derivatives: one parameter at a time (Parameter
// order), each over [-windows[i], windows[i]] in steps of steps[i] (a
// parameter with a zero step or window is left alone), keeping the value of
// the lowest ConsistencyScore; 'sweeps' passes over the parameters. Ties keep
// the value nearest the stated one.
void CoarseSearch(const CalibrationProblemInputs& inputs,
                  const ParameterArray& steps, const ParameterArray& windows,
                  int sweeps, CameraCorrection* correction);

}  // namespace calibration
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CALIBRATION_COARSE_SEARCH_H_
