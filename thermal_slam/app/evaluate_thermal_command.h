#ifndef THERMAL_SLAM_THERMAL_SLAM_APP_EVALUATE_THERMAL_COMMAND_H_
#define THERMAL_SLAM_THERMAL_SLAM_APP_EVALUATE_THERMAL_COMMAND_H_

#include <string>
#include <vector>

namespace thermal_slam {
namespace app {

// `thermal_slam evaluate_thermal`: a thermal map (PLY) against the true wall
// temperatures of a simulated run (wall_truth.ply): mean absolute error,
// coverage, points off the walls / off any real surface.
int RunEvaluateThermalCommand(const std::vector<std::string>& arguments);

}  // namespace app
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_APP_EVALUATE_THERMAL_COMMAND_H_
