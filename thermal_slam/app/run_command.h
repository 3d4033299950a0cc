#ifndef THERMAL_SLAM_THERMAL_SLAM_APP_RUN_COMMAND_H_
#define THERMAL_SLAM_THERMAL_SLAM_APP_RUN_COMMAND_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "thermal_slam/thermal/reference_temperatures.h"

namespace thermal_slam {
namespace app {

// `thermal_slam run`: SLAM over recorded inputs (any registered source),
// writing OUT/state.pbstream, OUT/trajectory.tum, OUT/map.png, OUT/map.pgm
// and OUT/map.yaml; --load_state=FILE continues a saved map (--localize_only:
// localises in it without keeping new submaps).
int RunRunCommand(const std::vector<std::string>& arguments);

// The readings of --reference_temperatures (shared by `run`, `export` and
// `monitor add`), after checking --reference_max_distance and
// --reference_stddev.
absl::StatusOr<thermal::ReferenceReadings> ReadReferenceTemperaturesFromFlags();
// --reference_max_distance and --reference_stddev, once checked by
// ReadReferenceTemperaturesFromFlags.
thermal::ProbeFitOptions ProbeFitOptionsFromFlags();

}  // namespace app
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_APP_RUN_COMMAND_H_
