#include "thermal_slam/app/monitor_command.h"

#include <iostream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/time/time.h"
#include "common/lua_configuration.h"
#include "common/math.h"
#include "gflags/gflags.h"
#include "io/site_database.h"
#include "io/site_database_sha256.h"
#include "opencv2/imgcodecs.hpp"
#include "thermal_slam/app/configuration_flags.h"
#include "thermal_slam/app/run_command.h"
#include "thermal_slam/curing/curing_report.h"
#include "thermal_slam/curing/pour_time.h"
#include "thermal_slam/curing/report_pdf.h"
#include "thermal_slam/monitor/site_monitor.h"
#include "thermal_slam/monitor/surface_points.h"
#include "thermal_slam/state/state_file.h"
#include "thermal_slam/state/state_outputs.h"

DEFINE_string(site, "",
              "monitor: the site database (SQLite, created by the first "
              "'monitor add').");
DEFINE_string(time, "",
              "monitor add: when the session was measured, ISO 8601 / RFC "
              "3339 (e.g. 2026-06-02T08:00:00Z); default: the state file's "
              "session start.");
DEFINE_string(forecast_csv, "",
              "monitor status|report: the temperature forecast (CSV, header "
              "time,temperature; RFC 3339 times, degC) the readiness forecast "
              "assumes after each point's latest sample; overrides "
              "curing.forecast.");
DEFINE_bool(pdf, false,
            "monitor report: also print report.html to report.pdf (headless "
            "Chromium).");
// Shared with other commands: --state (export_command.cc), --output_dir
// (simulate_command.cc).
DECLARE_string(state);
// Shared with run and export (run_command.cc).
DECLARE_string(reference_temperatures);
DECLARE_string(output_dir);

namespace thermal_slam {
namespace app {
namespace {

constexpr char kDefaultConfiguration[] = "monitor.lua";

int Fail(const std::string& message) {
  std::cerr << message << "\n";
  return 1;
}

int RunAdd() {
  if (FLAGS_state.empty()) return Fail("monitor add: --state is required");
  const absl::StatusOr<proto::MonitorOptions> options =
      LoadMonitorOptionsFromFlags();
  if (!options.ok()) return Fail(std::string(options.status().message()));
  monitor::SessionInput input;
  input.state_path = FLAGS_state;
  if (!FLAGS_time.empty()) {
    absl::Time time;
    std::string error;
    if (!absl::ParseTime(absl::RFC3339_full, FLAGS_time, &time, &error)) {
      return Fail(absl::StrCat("monitor add: --time '", FLAGS_time,
                               "' is not ISO 8601 / RFC 3339 (expected e.g. "
                               "2026-06-02T08:00:00Z): ",
                               error));
    }
    input.time = common::FromNanoseconds(absl::ToUnixNanos(time));
  }
  const absl::StatusOr<std::string> sha = io::Sha256HexOfFile(FLAGS_state);
  if (!sha.ok()) return Fail(std::string(sha.status().message()));
  input.state_sha256 = *sha;
  absl::StatusOr<state::SavedState> saved = state::ReadStateFile(FLAGS_state);
  if (!saved.ok()) return Fail(std::string(saved.status().message()));
  input.metadata = saved->session;
  absl::StatusOr<std::vector<monitor::SurfacePoint>> points =
      monitor::SurfacePointsFromThermalMap(saved->thermal_map, FLAGS_state);
  if (!points.ok()) return Fail(std::string(points.status().message()));
  input.map_points = std::move(*points);
  if (!FLAGS_reference_temperatures.empty()) {
    absl::StatusOr<thermal::ReferenceReadings> probes =
        ReadReferenceTemperaturesFromFlags();
    if (!probes.ok()) return Fail(std::string(probes.status().message()));
    const absl::StatusOr<std::pair<common::Time, common::Time>> span =
        state::ProbeTimeSpan(*saved, *probes);
    if (!span.ok()) return Fail(std::string(span.status().message()));
    input.probes = std::move(*probes);
    input.probe_fit = ProbeFitOptionsFromFlags();
    input.session_start = span->first;
    input.session_end = span->second;
  }
  // The occupancy map as map.png has it, for the report's site plan.
  const absl::StatusOr<OccupancyImage> occupancy =
      state::RenderNodesOccupancy(saved->nodes, saved->options);
  if (!occupancy.ok()) return Fail(std::string(occupancy.status().message()));
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", occupancy->pixels, png)) {
    return Fail("monitor add: could not encode the occupancy map as PNG");
  }
  input.map = io::SiteSessionMapRow{
      0, occupancy->resolution, occupancy->origin.x(), occupancy->origin.y(),
      std::string(png.begin(), png.end())};

  absl::StatusOr<std::unique_ptr<io::SiteDatabase>> database =
      io::SiteDatabase::Open(FLAGS_site, /*create_if_missing=*/true);
  if (!database.ok()) return Fail(std::string(database.status().message()));
  const absl::StatusOr<monitor::AddSessionReport> report =
      monitor::AddSessionToSite(input, *options, database->get());
  if (!report.ok()) {
    return Fail(absl::StrCat("monitor add: ", report.status().message()));
  }
  const auto& r = report->registration;
  if (report->defines_site) {
    std::cout << absl::StrFormat(
        "session %d defines site '%s': %d map points, %d walls, %d "
        "measurement points (%d with a value)\n",
        report->session_id, input.metadata.site_name(), input.map_points.size(),
        report->new_walls, report->new_points, report->samples);
  } else {
    std::cout << absl::StrFormat(
        "session %d registered: site_from_session x %.3f m, y %.3f m, yaw "
        "%.2f deg; coarse score %.3f, fitness %.3f, RMS %.4f m (%d points, "
        "%d ICP iterations)\n"
        "  %d new walls, %d new measurement points; %d of %d points got a "
        "value\n",
        report->session_id, r.site_from_session.translation().x(),
        r.site_from_session.translation().y(),
        common::RadToDeg(r.site_from_session.normalized_angle()),
        r.coarse_score, r.fitness, r.rms, r.num_points, r.iterations,
        report->new_walls, report->new_points, report->samples,
        report->site_points);
  }
  if (report->temperature_correction.has_value()) {
    std::cout << thermal::TemperatureCorrectionSummary(
        *report->temperature_correction);
  }
  // A session whose hours since the pour contradict the others is worth
  // knowing now, not at the next report.
  const absl::StatusOr<curing::SiteSeries> series =
      monitor::LoadSiteSeries(**database);
  if (series.ok()) {
    const absl::StatusOr<curing::SitePourTimes> pours =
        curing::ResolvePourTimes(*series, options->curing().pour());
    if (pours.ok()) {
      for (const std::string& warning : pours->warnings) {
        std::cerr << "warning: " << warning << "\n";
      }
    }
  }
  return 0;
}

absl::StatusOr<curing::SiteSeries> LoadSeries() {
  absl::StatusOr<std::unique_ptr<io::SiteDatabase>> database =
      io::SiteDatabase::Open(FLAGS_site, /*create_if_missing=*/false);
  if (!database.ok()) return database.status();
  return monitor::LoadSiteSeries(**database);
}

int RunStatus() {
  const absl::StatusOr<proto::MonitorOptions> options =
      LoadMonitorOptionsFromFlags();
  if (!options.ok()) return Fail(std::string(options.status().message()));
  const absl::StatusOr<curing::SiteSeries> series = LoadSeries();
  if (!series.ok()) return Fail(std::string(series.status().message()));
  std::cout << absl::StrFormat(
      "site '%s' (%s): %d sessions, %d walls, %d measurement points\n",
      series->site_name, FLAGS_site, series->sessions.size(),
      series->walls.size(), series->points.size());
  for (const curing::Session& session : series->sessions) {
    std::cout << absl::StrFormat(
        "  session %d  %s  fitness %.3f  RMS %.4f m  %s\n", session.id,
        absl::FormatTime(
            absl::RFC3339_sec,
            absl::FromUnixNanos(common::ToNanoseconds(session.time)),
            absl::UTCTimeZone()),
        session.registration_fitness, session.registration_rms_m,
        session.state_path);
  }
  std::cout << curing::FormatStatusTable(*series, options->curing());
  return 0;
}

int RunReport() {
  if (FLAGS_output_dir.empty()) {
    return Fail("monitor report: --output_dir is required");
  }
  const absl::StatusOr<proto::MonitorOptions> options =
      LoadMonitorOptionsFromFlags();
  if (!options.ok()) return Fail(std::string(options.status().message()));
  const absl::StatusOr<curing::SiteSeries> series = LoadSeries();
  if (!series.ok()) return Fail(std::string(series.status().message()));
  const absl::Status status =
      curing::WriteCuringReport(*series, options->curing(), FLAGS_output_dir);
  if (!status.ok()) {
    return Fail(absl::StrCat("monitor report: ", status.message()));
  }
  if (FLAGS_pdf) {
    const absl::Status printed = curing::PrintReportToPdf(
        FLAGS_output_dir + "/report.html", FLAGS_output_dir + "/report.pdf");
    if (!printed.ok()) {
      return Fail(absl::StrCat("monitor report --pdf: ", printed.message()));
    }
  }
  std::cout << "wrote " << FLAGS_output_dir << "/report.html"
            << (FLAGS_pdf ? ", report.pdf" : "") << " and points.csv ("
            << series->points.size() << " points, " << series->sessions.size()
            << " sessions)\n";
  return 0;
}

}  // namespace

absl::StatusOr<proto::MonitorOptions> LoadMonitorOptionsFromFlags() {
  const std::string basename = FLAGS_configuration_basename.empty()
                                   ? kDefaultConfiguration
                                   : FLAGS_configuration_basename;
  const common::ConfigurationFileResolver resolver =
      common::MakeConfigurationFileResolver(FLAGS_configuration_directory);
  proto::MonitorOptions options;
  absl::Status status =
      common::LoadLuaConfiguration(resolver, basename, &options);
  if (!status.ok()) return status;
  if (!FLAGS_forecast_csv.empty()) {
    proto::CuringForecastOptions* forecast =
        options.mutable_curing()->mutable_forecast();
    forecast->set_temperature(proto::CuringForecastOptions::FORECAST_CSV);
    forecast->set_forecast_csv(FLAGS_forecast_csv);
  }
  status = monitor::ValidateMonitorOptions(options);
  if (!status.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(basename, ": ", status.message()));
  }
  return options;
}

int RunMonitorCommand(const std::vector<std::string>& arguments) {
  if (arguments.size() != 1 ||
      (arguments[0] != "add" && arguments[0] != "status" &&
       arguments[0] != "report")) {
    return Fail(
        "usage: thermal_slam monitor add|status|report --site=SITE_DB ... "
        "('thermal_slam help monitor' lists the flags)");
  }
  if (FLAGS_site.empty()) return Fail("monitor: --site is required");
  if (arguments[0] == "add") return RunAdd();
  if (arguments[0] == "status") return RunStatus();
  return RunReport();
}

}  // namespace app
}  // namespace thermal_slam
