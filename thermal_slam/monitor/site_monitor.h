#ifndef THERMAL_SLAM_THERMAL_SLAM_MONITOR_SITE_MONITOR_H_
#define THERMAL_SLAM_THERMAL_SLAM_MONITOR_SITE_MONITOR_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/time.h"
#include "io/site_database.h"
#include "proto/monitor_options.pb.h"
#include "proto/state.pb.h"
#include "thermal_slam/curing/site_series.h"
#include "thermal_slam/monitor/surface_points.h"
#include "thermal_slam/registration/session_registration.h"
#include "thermal_slam/thermal/reference_temperatures.h"

namespace thermal_slam {
namespace monitor {

// What the monitor takes from one state file.
struct SessionInput {
  std::string state_path;
  std::string state_sha256;
  proto::SessionMetadata metadata;
  std::vector<SurfacePoint> map_points;  // the session's map frame
  // When the session was measured, if not the metadata's start time.
  std::optional<common::Time> time;
  // The session's occupancy map for the report's site plan (session_id
  // ignored), if there is one.
  std::optional<io::SiteSessionMapRow> map;
  // Contact readings (embedded loggers, contact thermometers) whose
  // positions are in the site's frame, or none. Once the session is
  // registered, its temperatures are anchored to them
  // (thermal::FitReferenceTemperatures on map_points moved to the session's
  // frame) before any point is sampled. The first session defines the site
  // frame: its probes are in its own map frame.
  std::optional<thermal::ReferenceReadings> probes;
  thermal::ProbeFitOptions probe_fit;  // as run's --reference_* flags
  // The session's time span (its newest trajectory's scans): probes outside
  // it are an error.
  common::Time session_start{};
  common::Time session_end{};
};

struct AddSessionReport {
  int64_t session_id = 0;
  bool defines_site = false;  // the first session of the site
  registration::RegistrationResult registration;
  int new_walls = 0;
  int new_points = 0;
  int samples = 0;      // points of the site that got a value
  int site_points = 0;  // all measurement points after the session
  // With SessionInput::probes: the correction applied to the session's
  // temperatures, each probe's residual at its site-frame position.
  std::optional<thermal::TemperatureCorrection> temperature_correction;
};

// Every section of the options, with errors naming the key.
absl::Status ValidateMonitorOptions(const proto::MonitorOptions& options);

// Adds one session to the site database in one transaction: the first session
// defines the site frame, finds the walls and lays the measurement points;
// a later one is registered to the site's reference points (refused with
// FailedPrecondition and the reason, nothing written, when it does not
// register), extends the site with walls on surface no wall covers, and
// samples every measurement point (anchored to the probes first, if there
// are any; a probe that does not fit is an error naming its CSV line, and
// nothing is written). AlreadyExists when the state file (by
// SHA-256) was added before; Aborted, nothing written, when another process
// added a session between this one's reads and its write.
absl::StatusOr<AddSessionReport> AddSessionToSite(
    const SessionInput& input, const proto::MonitorOptions& options,
    io::SiteDatabase* database);

// The whole site for the curing analytics: walls, sessions in time order,
// points with their samples in time order. Read in one snapshot, so a
// concurrent add is wholly in it or not at all.
absl::StatusOr<curing::SiteSeries> LoadSiteSeries(
    const io::SiteDatabase& database);

}  // namespace monitor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_MONITOR_SITE_MONITOR_H_
