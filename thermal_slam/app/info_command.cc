#include "thermal_slam/app/info_command.h"

#include <filesystem>
#include <iostream>
#include <map>

#include "absl/strings/str_format.h"
#include "common/time.h"
#include "gflags/gflags.h"
#include "io/proto_stream.h"

DECLARE_string(state);

namespace thermal_slam {
namespace app {
namespace {

struct TrajectoryCounts {
  int nodes = 0;
  int submaps = 0;
  int scans = 0;
  bool frozen = false;
  int64_t first_ns = 0;
  int64_t last_ns = 0;
};

std::string Stamp(int64_t ns) {
  return common::ToString(common::FromNanoseconds(ns));
}

}  // namespace

std::string FormatStateSummary(const state::SavedState& state,
                               const std::string& path,
                               const uint64_t file_bytes) {
  std::string out;
  absl::StrAppendFormat(&out, "%s: %d bytes (%.2f MB)\n", path, file_bytes,
                        file_bytes / 1e6);
  // The file's content version, not the one it was converted to on reading.
  const uint32_t content_version = state.read_content_version != 0
                                       ? state.read_content_version
                                       : state.header.content_version();
  absl::StrAppendFormat(
      &out,
      "format version %d, content version %d%s, written by thermal_slam %s\n",
      io::kProtoStreamFormatVersion, content_version,
      content_version < state::kStateContentVersion
          ? absl::StrFormat(" (read as version %d)",
                            state::kStateContentVersion)
          : "",
      state.header.software_version());
  const proto::SessionMetadata& session = state.session;
  absl::StrAppendFormat(&out, "session: site \"%s\", robot \"%s\"\n",
                        session.site_name(), session.robot_name());
  absl::StrAppendFormat(
      &out, "  from %s to %s (%.1f s)\n", Stamp(session.start_time_ns()),
      Stamp(session.end_time_ns()),
      1e-9 * (session.end_time_ns() - session.start_time_ns()));
  if (session.has_hours_since_pour()) {
    absl::StrAppendFormat(&out, "  %.2f hours since pour\n",
                          session.hours_since_pour());
  } else {
    out += "  hours since pour: not given\n";
  }
  absl::StrAppendFormat(
      &out, "  sensors: laser \"%s\", IMU \"%s\", odometry \"%s\"\n",
      session.sensors().laser().topic(), session.sensors().imu().topic(),
      session.sensors().odometry().topic());
  for (const std::string& input : session.inputs()) {
    absl::StrAppendFormat(&out, "  input: %s\n", input);
  }
  std::map<int, TrajectoryCounts> trajectories;
  for (const proto::TrajectoryState& t : state.trajectories) {
    TrajectoryCounts& counts = trajectories[t.trajectory_id()];
    counts.frozen = t.frozen();
    counts.scans = t.scans().time_ns_size();
  }
  for (const proto::SubmapState& s : state.submaps) {
    ++trajectories[s.id().trajectory_id()].submaps;
  }
  for (const proto::NodeState& n : state.nodes) {
    TrajectoryCounts& counts = trajectories[n.id().trajectory_id()];
    if (counts.nodes++ == 0) counts.first_ns = n.time_ns();
    counts.last_ns = n.time_ns();
  }
  absl::StrAppendFormat(&out, "%d trajectories:\n", trajectories.size());
  for (const auto& [id, c] : trajectories) {
    absl::StrAppendFormat(
        &out, "  trajectory %d: %d nodes, %d submaps, %d scans, %s%s\n", id,
        c.nodes, c.submaps, c.scans, c.frozen ? "frozen" : "not frozen",
        c.nodes > 0 ? absl::StrFormat(", nodes from %s to %s",
                                      Stamp(c.first_ns), Stamp(c.last_ns))
                    : std::string());
  }
  int intra = 0;
  int inter = 0;
  int inter_trajectory = 0;
  for (const proto::ConstraintState& c : state.constraints) {
    if (c.tag() == proto::ConstraintState::INTRA_SUBMAP) {
      ++intra;
    } else {
      ++inter;
      if (c.submap_id().trajectory_id() != c.node_id().trajectory_id()) {
        ++inter_trajectory;
      }
    }
  }
  absl::StrAppendFormat(&out,
                        "constraints: %d (%d intra-submap, %d inter-submap of "
                        "which %d between trajectories)\n",
                        intra + inter, intra, inter, inter_trajectory);
  int64_t cloud_points = 0;
  for (const proto::ThermalCloudState& cloud : state.thermal_clouds) {
    cloud_points += cloud.num_points();
  }
  absl::StrAppendFormat(&out, "thermal clouds: %d nodes, %d points\n",
                        state.thermal_clouds.size(), cloud_points);
  absl::StrAppendFormat(&out, "thermal map: %d points\n",
                        state.thermal_map.temperature_size());
  return out;
}

int RunInfoCommand(const std::vector<std::string>& arguments) {
  if (!arguments.empty()) {
    std::cerr << "info: unexpected argument '" << arguments.front() << "'\n";
    return 1;
  }
  if (FLAGS_state.empty()) {
    std::cerr << "info: give --state=FILE\n";
    return 1;
  }
  const absl::StatusOr<state::SavedState> saved =
      state::ReadStateFile(FLAGS_state);
  if (!saved.ok()) {
    std::cerr << "info: " << saved.status().message() << "\n";
    return 1;
  }
  std::error_code error;
  const uint64_t size = std::filesystem::file_size(FLAGS_state, error);
  std::cout << FormatStateSummary(*saved, FLAGS_state, error ? 0 : size);
  return 0;
}

}  // namespace app
}  // namespace thermal_slam
