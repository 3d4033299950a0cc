#ifndef THERMAL_SLAM_THERMAL_SLAM_APP_CONFIG_COMMAND_H_
#define THERMAL_SLAM_THERMAL_SLAM_APP_CONFIG_COMMAND_H_

#include <string>
#include <vector>

namespace thermal_slam {
namespace app {

// `thermal_slam config`: prints the fully resolved options as text proto (or,
// with
// --as_lua, as a Lua file that loads back to the same options); exit 1 on
// errors.
int RunConfigCommand(const std::vector<std::string>& arguments);

}  // namespace app
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_APP_CONFIG_COMMAND_H_
