#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_OPTIONS_VALIDATION_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_OPTIONS_VALIDATION_H_

#include "absl/status/status.h"
#include "proto/thermal_options.pb.h"

namespace thermal_slam {
namespace thermal {

// The thermal plugin's options, checked once before anything is built (the
// same mechanism as mapping/options_validation.h): InvalidArgument naming
// "thermal.<key path>", the value and what is allowed. Checked when the plugin
// is disabled too (the values are in the file). Spacings, sizes, ranges,
// resolutions and the correspondence distance must be finite and > 0;
// margins, tolerances, thresholds and weights finite and >= 0;
// max_incidence_angle in (0, pi/2]; max_inconsistent_fraction in [0, 1];
// extrusion max_range > min_range; colour_scale_max > colour_scale_min; counts
// within their documented ranges.
absl::Status ValidateThermalOptions(const proto::ThermalOptions& options);

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_OPTIONS_VALIDATION_H_
