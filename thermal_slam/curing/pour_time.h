#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_POUR_TIME_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_POUR_TIME_H_

#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "common/time.h"
#include "proto/curing_options.pb.h"
#include "thermal_slam/curing/site_series.h"

namespace thermal_slam {
namespace curing {

// An RFC 3339 time ("2026-06-01T08:00:00Z", "2026-06-01T10:00:00+02:00");
// "" is unknown (nullopt). 'key' names the option in errors.
absl::StatusOr<std::optional<common::Time>> ParseIsoTime(
    const std::string& text, const std::string& key);

// "2026-06-01T08:00:00Z" (UTC, whole seconds).
std::string FormatIsoTime(common::Time time);

// The pour time of the wall named 'wall_name': its entry in
// pour_time_by_wall, else default_pour_time; nullopt when neither is set.
absl::StatusOr<std::optional<common::Time>> PourTimeOfWall(
    const proto::PourTimeOptions& options, const std::string& wall_name);

// Every pour_time_by_wall key must name a wall of 'site' (a typo would
// silently use the default pour time); the error suggests the nearest name.
absl::Status CheckPourTimeWallNames(const proto::PourTimeOptions& options,
                                    const SiteSeries& site);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_POUR_TIME_H_
