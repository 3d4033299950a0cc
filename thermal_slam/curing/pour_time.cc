#include "thermal_slam/curing/pour_time.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/time/time.h"
#include "common/string_distance.h"

namespace thermal_slam {
namespace curing {
namespace {

double HoursApart(common::Time a, common::Time b) {
  return std::abs(common::ToSeconds(a - b)) / 3600.;
}

// "24" or "23.5".
std::string FormatHours(double hours) {
  return std::abs(hours - std::round(hours)) < 0.05
             ? absl::StrFormat("%.0f", hours)
             : absl::StrFormat("%.1f", hours);
}

// "a, b and c"; long lists end with "and N more".
std::string NameList(const std::vector<std::string>& names) {
  constexpr size_t kMaxNames = 6;
  if (names.size() == 1) return names[0];
  if (names.size() <= kMaxNames) {
    return absl::StrCat(absl::StrJoin(names.begin(), names.end() - 1, ", "),
                        " and ", names.back());
  }
  return absl::StrCat(
      absl::StrJoin(names.begin(), names.begin() + kMaxNames, ", "), " and ",
      names.size() - kMaxNames, " more");
}

std::string WallList(const std::vector<std::string>& names, size_t num_walls) {
  if (names.size() == num_walls && num_walls > 1) return "every wall";
  return NameList(names);
}

// "session 1: 24 h after the pour, i.e. poured 2026-06-01T08:00:00Z".
std::string StatementList(const std::vector<SessionPourStatement>& statements,
                          bool with_times) {
  std::vector<std::string> parts;
  for (const SessionPourStatement& s : statements) {
    parts.push_back(absl::StrCat(
        "session ", s.session_id, ": ", FormatHours(s.hours_since_pour), " h",
        with_times ? absl::StrCat(" → ", FormatIsoTime(s.pour_time)) : ""));
  }
  return NameList(parts);
}

// The pour implied by statements that may disagree: the median (the later of
// the two middle ones: less maturity, the safe side for formwork removal).
common::Time MedianPourTime(
    const std::vector<SessionPourStatement>& statements) {
  std::vector<common::Time> times;
  for (const SessionPourStatement& s : statements) {
    times.push_back(s.pour_time);
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

}  // namespace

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

const WallPourTime* SitePourTimes::Find(int64_t wall_id) const {
  for (const WallPourTime& wall : walls) {
    if (wall.wall_id == wall_id) return &wall;
  }
  return nullptr;
}

absl::StatusOr<SitePourTimes> ResolvePourTimes(
    const SiteSeries& site, const proto::PourTimeOptions& options) {
  std::map<int64_t, SessionPourStatement> statement_of_session;
  std::vector<SessionPourStatement> every_statement;
  for (const Session& session : site.sessions) {
    if (!session.hours_since_pour.has_value()) continue;
    const SessionPourStatement statement{
        session.id, *session.hours_since_pour,
        session.time - std::chrono::duration_cast<common::Duration>(
                           std::chrono::duration<double, std::ratio<3600>>(
                               *session.hours_since_pour))};
    statement_of_session[session.id] = statement;
    every_statement.push_back(statement);
  }
  std::map<int64_t, std::set<int64_t>> sessions_of_wall;
  std::map<int64_t, Sample> first_sample_of_wall;
  for (const MeasurementPoint& point : site.points) {
    for (const Sample& sample : point.samples) {
      sessions_of_wall[point.wall_id].insert(sample.session_id);
      const auto first = first_sample_of_wall.find(point.wall_id);
      if (first == first_sample_of_wall.end() ||
          sample.time < first->second.time) {
        first_sample_of_wall[point.wall_id] = sample;
      }
    }
  }

  // Warnings are about sessions, so walls sharing the same problem share
  // one warning: key -> the walls' names.
  std::map<std::string, std::vector<std::string>> disagreements;
  std::map<std::string, std::vector<std::string>> moved_to_first_sample;
  SitePourTimes result;
  for (const Wall& wall : site.walls) {
    WallPourTime pour;
    pour.wall_id = wall.id;
    pour.wall_name = wall.name;
    for (const Session& session : site.sessions) {
      const auto statement = statement_of_session.find(session.id);
      if (statement != statement_of_session.end() &&
          sessions_of_wall[wall.id].count(session.id) > 0) {
        pour.statements.push_back(statement->second);
      }
    }
    if (pour.statements.empty()) pour.statements = every_statement;

    absl::StatusOr<std::optional<common::Time>> configured =
        PourTimeOfWall(options, wall.name);
    if (!configured.ok()) return configured.status();
    if (configured->has_value()) {
      pour.time = *configured;
      pour.source = PourTimeSource::kConfigured;
      std::vector<SessionPourStatement> off;
      for (const SessionPourStatement& s : pour.statements) {
        if (HoursApart(s.pour_time, **configured) > kPourDisagreementHours) {
          off.push_back(s);
        }
      }
      if (!off.empty()) {
        disagreements[absl::StrCat("The pour time in curing.lua (",
                                   FormatIsoTime(**configured),
                                   ") disagrees with what the sessions say (",
                                   StatementList(off, /*with_times=*/true),
                                   ") by more than an hour for ")]
            .push_back(wall.name);
      }
    } else if (!pour.statements.empty()) {
      pour.time = MedianPourTime(pour.statements);
      pour.source = PourTimeSource::kSessions;
      common::Time earliest = pour.statements.front().pour_time;
      common::Time latest = earliest;
      for (const SessionPourStatement& s : pour.statements) {
        earliest = std::min(earliest, s.pour_time);
        latest = std::max(latest, s.pour_time);
      }
      if (HoursApart(earliest, latest) > kPourDisagreementHours) {
        disagreements[absl::StrCat(
                          "The sessions disagree on the pour time by ",
                          FormatHours(HoursApart(earliest, latest)), " h (",
                          StatementList(pour.statements, /*with_times=*/true),
                          "); the median ", FormatIsoTime(*pour.time),
                          " is used for ")]
            .push_back(wall.name);
      }
      const auto first = first_sample_of_wall.find(wall.id);
      if (first != first_sample_of_wall.end() &&
          first->second.time < *pour.time) {
        moved_to_first_sample[absl::StrCat(
                                  "The pour time the sessions give (",
                                  FormatIsoTime(*pour.time),
                                  ") is after the first sample (session ",
                                  first->second.session_id, ", ",
                                  FormatIsoTime(first->second.time), ") of ")]
            .push_back(wall.name);
        pour.time = first->second.time;
      }
    }
    result.walls.push_back(std::move(pour));
  }
  const size_t num_walls = site.walls.size();
  for (const auto& [text, walls] : disagreements) {
    result.warnings.push_back(absl::StrCat(
        text, WallList(walls, num_walls),
        ". Check each session's --hours_since_pour, or set "
        "pour.default_pour_time / pour.pour_time_by_wall in curing.lua."));
  }
  for (const auto& [text, walls] : moved_to_first_sample) {
    result.warnings.push_back(
        absl::StrCat(text, WallList(walls, num_walls),
                     "; maturity counts from that sample instead. Check the "
                     "sessions' --hours_since_pour."));
  }
  return result;
}

std::string DescribePourTimes(const SitePourTimes& pours) {
  constexpr char kUnknownConsequence[] =
      "maturity and strength count from the first session that saw each "
      "point, not from the pour, so they leave out the curing before that "
      "session and read low";
  // Walls with the same pour time and source, in order of first appearance.
  std::vector<std::tuple<PourTimeSource, std::optional<common::Time>,
                         std::vector<const WallPourTime*>>>
      groups;
  for (const WallPourTime& wall : pours.walls) {
    auto group = std::find_if(groups.begin(), groups.end(), [&](auto& g) {
      return std::get<0>(g) == wall.source && std::get<1>(g) == wall.time;
    });
    if (group == groups.end()) {
      groups.emplace_back(wall.source, wall.time,
                          std::vector<const WallPourTime*>());
      group = groups.end() - 1;
    }
    std::get<2>(*group).push_back(&wall);
  }
  const auto origin = [](PourTimeSource source,
                         const std::vector<const WallPourTime*>& walls) {
    if (source == PourTimeSource::kConfigured) return std::string("curing.lua");
    return absl::StrCat("the sessions' hours since the pour: ",
                        StatementList(walls.front()->statements,
                                      /*with_times=*/false));
  };
  if (groups.empty()) return "The site has no walls yet.";
  if (groups.size() == 1) {
    const auto& [source, time, walls] = groups.front();
    if (source == PourTimeSource::kUnknown) {
      return absl::StrCat(
          "No pour time is known: no session gives its hours since the pour "
          "(`thermal_slam run --hours_since_pour=H`) and curing.lua sets no "
          "pour.default_pour_time. So ",
          kUnknownConsequence, ".");
    }
    return absl::StrCat("Poured at ", FormatIsoTime(*time), " (",
                        origin(source, walls),
                        "); maturity counts from the pour.");
  }
  std::vector<std::string> parts;
  for (const auto& [source, time, walls] : groups) {
    std::vector<std::string> names;
    for (const WallPourTime* wall : walls) names.push_back(wall->wall_name);
    if (source == PourTimeSource::kUnknown) {
      parts.push_back(absl::StrCat(NameList(names),
                                   ": unknown (no session or setting gives "
                                   "it), so ",
                                   kUnknownConsequence));
    } else {
      parts.push_back(absl::StrCat(NameList(names), ": ", FormatIsoTime(*time),
                                   " (", origin(source, walls), ")"));
    }
  }
  return absl::StrCat("Walls poured at different times. ",
                      absl::StrJoin(parts, "; "), ".");
}

}  // namespace curing
}  // namespace thermal_slam
