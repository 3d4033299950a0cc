#ifndef THERMAL_SLAM_THERMAL_SLAM_APP_MONITOR_COMMAND_H_
#define THERMAL_SLAM_THERMAL_SLAM_APP_MONITOR_COMMAND_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "proto/monitor_options.pb.h"

namespace thermal_slam {
namespace app {

// `thermal_slam monitor add|status|report`: the curing monitor over a site
// database (--site). add registers one state file (--state, optional --time)
// to the site; status prints a table; report writes the HTML report and
// points.csv into --output_dir. Options: --configuration_basename (default
// monitor.lua) through --configuration_directory.
int RunMonitorCommand(const std::vector<std::string>& arguments);

// The monitor options from the configuration flags, validated.
absl::StatusOr<proto::MonitorOptions> LoadMonitorOptionsFromFlags();

}  // namespace app
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_APP_MONITOR_COMMAND_H_
