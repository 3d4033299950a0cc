#include "common/options_checks.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace thermal_slam {
namespace common {

absl::Status Prefixed(absl::string_view prefix, const absl::Status& status) {
  if (status.ok()) return status;
  return absl::Status(status.code(), absl::StrCat(prefix, status.message()));
}

absl::Status CheckFinite(absl::string_view group,
                         std::initializer_list<OptionField> fields,
                         const bool positive) {
  for (const auto& [name, value] : fields) {
    if ((positive ? value > 0. : value >= 0.) && std::isfinite(value)) {
      continue;
    }
    return absl::InvalidArgumentError(
        absl::StrCat(group, name, ": expected a finite number ",
                     positive ? "> 0" : ">= 0", ", got ", value));
  }
  return absl::OkStatus();
}

absl::Status CheckAtLeast(absl::string_view key, const int64_t value,
                          const int64_t minimum) {
  if (value >= minimum) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrCat(key, ": expected an integer >= ", minimum, ", got ", value));
}

absl::Status CheckRatio(absl::string_view key, const double value) {
  if (value >= 0. && value <= 1.) return absl::OkStatus();
  return absl::InvalidArgumentError(
      absl::StrCat(key, ": expected a number in [0, 1], got ", value));
}

absl::Status FirstError(std::initializer_list<absl::Status> statuses) {
  for (const absl::Status& status : statuses) {
    if (!status.ok()) return status;
  }
  return absl::OkStatus();
}

}  // namespace common
}  // namespace thermal_slam
