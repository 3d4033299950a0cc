#include "thermal_slam/app/options_validation.h"

#include "mapping/options_validation.h"
#include "thermal_slam/map_rendering.h"
#include "thermal_slam/thermal/thermal_options_validation.h"

namespace thermal_slam {
namespace app {

absl::Status ValidateThermalSlamOptions(
    const proto::ThermalSlamOptions& options) {
  absl::Status status = mapping::ValidateMapBuilderOptions(options);
  if (!status.ok()) return status;
  status = ValidateMapOutputOptions(options.map_output());
  if (!status.ok()) return status;
  return thermal::ValidateThermalOptions(options.thermal());
}

}  // namespace app
}  // namespace thermal_slam
