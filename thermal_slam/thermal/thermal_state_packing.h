#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_STATE_PACKING_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_STATE_PACKING_H_

// The "float column" encoding of state files (proto/state.proto,
// ThermalCloudState): float32 bit patterns, delta-coded 'delta_order' times
// (mod 2^32), split into byte planes. Lossless for every bit pattern (NaN
// payloads and signed zeros included), so that a loaded state saves to the
// same bytes.

#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace thermal_slam {
namespace thermal {

// 4 * values.size() bytes.
std::string PackFloatColumn(const std::vector<float>& values, int delta_order);

// The inverse of PackFloatColumn; InvalidArgument "<what>: column <column>
// has B bytes, expected 4 * <expected_values>" if the size does not fit.
absl::StatusOr<std::vector<float>> UnpackFloatColumn(const std::string& bytes,
                                                     size_t expected_values,
                                                     int delta_order,
                                                     const std::string& what,
                                                     const std::string& column);

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_STATE_PACKING_H_
