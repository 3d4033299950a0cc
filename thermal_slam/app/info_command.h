#ifndef THERMAL_SLAM_THERMAL_SLAM_APP_INFO_COMMAND_H_
#define THERMAL_SLAM_THERMAL_SLAM_APP_INFO_COMMAND_H_

#include <string>
#include <vector>

#include "thermal_slam/state/state_file.h"

namespace thermal_slam {
namespace app {

// A person-readable summary of a state file: versions, session metadata, per
// trajectory nodes / submaps / scans / frozen, constraints (intra / inter),
// thermal clouds and points, thermal map points, file size.
std::string FormatStateSummary(const state::SavedState& state,
                               const std::string& path, uint64_t file_bytes);

// `thermal_slam info --state=FILE`; a damaged file exits 1 with the reader's
// message.
int RunInfoCommand(const std::vector<std::string>& arguments);

}  // namespace app
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_APP_INFO_COMMAND_H_
