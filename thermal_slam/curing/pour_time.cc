#include "thermal_slam/curing/pour_time.h"

#include <algorithm>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/time/time.h"
#include "common/string_distance.h"

namespace thermal_slam {
namespace curing {

absl::StatusOr<std::optional<common::Time>> ParseIsoTime(
    const std::string& text, const std::string& key) {
  if (text.empty()) return std::optional<common::Time>();
  absl::Time parsed;
  std::string error;
  if (!absl::ParseTime(absl::RFC3339_full, text, &parsed, &error)) {
    return absl::InvalidArgumentError(absl::StrCat(
        key, ": \"", text,
        "\" is not an RFC 3339 time (expected e.g. \"2026-06-01T08:00:00Z\"): ",
        error));
  }
  return std::optional<common::Time>(
      common::FromNanoseconds(absl::ToUnixNanos(parsed)));
}

std::string FormatIsoTime(common::Time time) {
  return absl::FormatTime("%Y-%m-%dT%H:%M:%SZ",
                          absl::FromUnixNanos(common::ToNanoseconds(time)),
                          absl::UTCTimeZone());
}

absl::StatusOr<std::optional<common::Time>> PourTimeOfWall(
    const proto::PourTimeOptions& options, const std::string& wall_name) {
  const auto it = options.pour_time_by_wall().find(wall_name);
  if (it != options.pour_time_by_wall().end()) {
    return ParseIsoTime(it->second, absl::StrCat("pour.pour_time_by_wall[\"",
                                                 wall_name, "\"]"));
  }
  return ParseIsoTime(options.default_pour_time(), "pour.default_pour_time");
}

absl::Status CheckPourTimeWallNames(const proto::PourTimeOptions& options,
                                    const SiteSeries& site) {
  std::vector<std::string> names;
  for (const Wall& wall : site.walls) names.push_back(wall.name);
  for (const auto& [name, time] : options.pour_time_by_wall()) {
    if (std::find(names.begin(), names.end(), name) != names.end()) continue;
    const std::string nearest = common::NearestString(name, names);
    return absl::InvalidArgumentError(absl::StrCat(
        "pour.pour_time_by_wall: site '", site.site_name, "' has no wall \"",
        name, "\"",
        nearest.empty() ? ""
                        : absl::StrCat(" (did you mean \"", nearest, "\"?)"),
        "; its walls are: \"", absl::StrJoin(names, "\", \""), "\""));
  }
  return absl::OkStatus();
}

}  // namespace curing
}  // namespace thermal_slam
