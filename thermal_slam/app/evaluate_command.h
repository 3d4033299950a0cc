#ifndef THERMAL_SLAM_THERMAL_SLAM_APP_EVALUATE_COMMAND_H_
#define THERMAL_SLAM_THERMAL_SLAM_APP_EVALUATE_COMMAND_H_

#include <string>
#include <vector>

namespace thermal_slam {
namespace app {

// `thermal_slam evaluate`: accuracy of a TUM trajectory against a ground-truth
// TUM trajectory (ATE) and/or ground-truth relations (Kuemmerle et al. 2009).
int RunEvaluateCommand(const std::vector<std::string>& arguments);

}  // namespace app
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_APP_EVALUATE_COMMAND_H_
