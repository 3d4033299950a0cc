#ifndef THERMAL_SLAM_THERMAL_SLAM_LIVE_INTERNAL_SESSION_OUTPUTS_H_
#define THERMAL_SLAM_THERMAL_SLAM_LIVE_INTERNAL_SESSION_OUTPUTS_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "mapping/map_builder.h"
#include "proto/state.pb.h"
#include "proto/thermal_slam_options.pb.h"
#include "thermal_slam/live/session_result.h"
#include "thermal_slam/thermal/reference_temperatures.h"
#include "thermal_slam/thermal/thermal_plugin.h"

namespace thermal_slam {
namespace live {

// The end of a session, after the final optimisation: fills the counters and
// the trajectory of 'result', frees the map builder (peak memory), fuses this
// session's thermal map, saves OUT/state.pbstream and writes the outputs from
// that state (state::WriteStateOutputs, as `export` does). 'loaded_clouds' are
// the thermal clouds of a loaded state (kept in the new state as they were);
// 'thermal_plugin' may be null (thermal.enabled = false). With
// 'references' (may be null), the thermal map is anchored to them
// (state::AnchorThermalMap) before anything is written: an error there
// returns with nothing written.
absl::Status WriteSessionOutputs(
    const proto::ThermalSlamOptions& options,
    const proto::SessionMetadata& session, int trajectory_id,
    const std::vector<proto::ThermalCloudState>& loaded_clouds,
    std::unique_ptr<mapping::MapBuilder> map_builder,
    thermal::ThermalPlugin* thermal_plugin, const std::string& output_dir,
    const thermal::ReferenceReadings* references,
    const thermal::ProbeFitOptions& reference_fit, SessionResult* result);

}  // namespace live
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_LIVE_INTERNAL_SESSION_OUTPUTS_H_
