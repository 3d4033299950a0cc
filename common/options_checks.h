#ifndef THERMAL_SLAM_COMMON_OPTIONS_CHECKS_H_
#define THERMAL_SLAM_COMMON_OPTIONS_CHECKS_H_

// Checks of option values that name the key and what was expected, for the
// Validate*Options functions of every module.

#include <cstdint>
#include <initializer_list>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"

namespace thermal_slam {
namespace common {

// A key (after its group) and its value.
using OptionField = std::pair<const char*, double>;

// The child's message under the parent's key ("trajectory_builder." +
// "submaps.num_range_data: ...").
absl::Status Prefixed(absl::string_view prefix, const absl::Status& status);

// The first field that is not finite and >= 0 (or > 0 if 'positive'), named
// 'group' + its key.
absl::Status CheckFinite(absl::string_view group,
                         std::initializer_list<OptionField> fields,
                         bool positive);

// 'value' >= 'minimum'.
absl::Status CheckAtLeast(absl::string_view key, int64_t value,
                          int64_t minimum);

// 'value' in [0, 1].
absl::Status CheckRatio(absl::string_view key, double value);

// The first error of 'statuses', in order.
absl::Status FirstError(std::initializer_list<absl::Status> statuses);

}  // namespace common
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_COMMON_OPTIONS_CHECKS_H_
