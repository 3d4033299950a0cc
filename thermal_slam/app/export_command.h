#ifndef THERMAL_SLAM_THERMAL_SLAM_APP_EXPORT_COMMAND_H_
#define THERMAL_SLAM_THERMAL_SLAM_APP_EXPORT_COMMAND_H_

#include <string>
#include <vector>

namespace thermal_slam {
namespace app {

// `thermal_slam export --state=FILE --output_dir=DIR`: writes the outputs
// `run` wrote from the same state (state::WriteStateOutputs), byte for byte.
int RunExportCommand(const std::vector<std::string>& arguments);

}  // namespace app
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_APP_EXPORT_COMMAND_H_
