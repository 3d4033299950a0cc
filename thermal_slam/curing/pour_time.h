#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_POUR_TIME_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_POUR_TIME_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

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

// Where a wall's pour time comes from, in order of precedence.
enum class PourTimeSource {
  kConfigured,  // pour.pour_time_by_wall, else pour.default_pour_time
  kSessions,    // the hours_since_pour of the sessions (state files)
  kUnknown,     // neither: maturity counts from each point's first sample
};

// One session's statement "measured H hours after the pour", i.e. poured at
// session time - H.
struct SessionPourStatement {
  int64_t session_id = 0;
  double hours_since_pour = 0.;
  common::Time pour_time;
};

struct WallPourTime {
  int64_t wall_id = 0;
  std::string wall_name;
  std::optional<common::Time> time;
  PourTimeSource source = PourTimeSource::kUnknown;
  // The statements of the sessions that saw the wall (or, when none of
  // those has one, of every session of the site), in session order.
  std::vector<SessionPourStatement> statements;
};

struct SitePourTimes {
  std::vector<WallPourTime> walls;  // in SiteSeries::walls order
  // Sessions that disagree with each other or with curing.lua by more than
  // kPourDisagreementHours, and derived pours moved to a wall's first sample.
  std::vector<std::string> warnings;

  // nullptr when 'wall_id' is not a wall of the site.
  const WallPourTime* Find(int64_t wall_id) const;
};

// Pour times further apart than this (h) disagree.
inline constexpr double kPourDisagreementHours = 1.;

// The pour time of every wall: the configured one when curing.lua gives it;
// else derived from the sessions' hours_since_pour: the median of the pour
// times stated by the sessions that sampled the wall (so walls poured apart
// and seen by different sessions get their own), falling back to every
// session's statements; unknown when no session has one. A derived pour is
// never after the wall's first sample (a statement that says so is wrong;
// the warning says which). Errors: a configured time that does not parse.
absl::StatusOr<SitePourTimes> ResolvePourTimes(
    const SiteSeries& site, const proto::PourTimeOptions& options);

// Plain sentences for the report and the status table: when the concrete was
// poured and where that comes from, or that nothing is known and maturity
// therefore counts from the first session that saw each point.
std::string DescribePourTimes(const SitePourTimes& pours);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_POUR_TIME_H_
