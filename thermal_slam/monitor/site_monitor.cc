#include "thermal_slam/monitor/site_monitor.h"

#include <map>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/math.h"
#include "thermal_slam/monitor/point_sampler.h"
#include "thermal_slam/monitor/wall_detection.h"
#include "thermal_slam/registration/wall_cloud_index.h"

namespace thermal_slam {
namespace monitor {
namespace {

WallFace ToWallFace(const io::SiteWallRow& row) {
  WallFace wall;
  wall.start = Eigen::Vector2d(row.start_x, row.start_y);
  wall.end = Eigen::Vector2d(row.end_x, row.end_y);
  wall.normal = Eigen::Vector2d(row.normal_x, row.normal_y);
  wall.floor_z = row.floor_z;
  wall.height = row.height;
  return wall;
}

io::SiteWallRow ToWallRow(const WallFace& wall, const std::string& name) {
  io::SiteWallRow row;
  row.name = name;
  row.start_x = wall.start.x();
  row.start_y = wall.start.y();
  row.end_x = wall.end.x();
  row.end_y = wall.end.y();
  row.normal_x = wall.normal.x();
  row.normal_y = wall.normal.y();
  row.floor_z = wall.floor_z;
  row.height = wall.height;
  return row;
}

registration::WallCloud ToWallCloud(
    const std::vector<io::SiteReferencePointRow>& rows) {
  registration::WallCloud cloud;
  for (const io::SiteReferencePointRow& row : rows) {
    cloud.points.emplace_back(row.x, row.y);
    cloud.normals.emplace_back(row.normal_x, row.normal_y);
  }
  return cloud;
}

thermal::ThermalMapPoint ToThermalMapPoint(const SurfacePoint& point) {
  thermal::ThermalMapPoint result{};
  result.position = point.position.cast<float>();
  result.normal = point.normal.cast<float>();
  result.temperature = point.temperature;
  result.standard_deviation = point.standard_deviation;
  result.num_views = point.num_views;
  result.first_time = point.first_time;
  result.last_time = point.last_time;
  return result;
}

// Fits the session's points ('points', its map frame) to the probes of
// 'input' (the site's frame) and corrects them; the residuals keep the
// probes' site-frame positions.
absl::StatusOr<thermal::TemperatureCorrection> AnchorToSiteProbes(
    const SessionInput& input, const common::Rigid2d& site_from_session,
    std::vector<SurfacePoint>* session_points) {
  std::vector<thermal::ThermalMapPoint> points;
  points.reserve(session_points->size());
  for (const SurfacePoint& point : *session_points) {
    points.push_back(ToThermalMapPoint(point));
  }
  const common::Rigid2d session_from_site = site_from_session.inverse();
  thermal::ReferenceReadings in_session = *input.probes;
  for (thermal::ReferenceReading& reading : in_session.readings) {
    reading.position.head<2>() =
        session_from_site * Eigen::Vector2d(reading.position.head<2>());
  }
  absl::StatusOr<thermal::TemperatureCorrection> correction =
      thermal::FitReferenceTemperatures(in_session, points, input.session_start,
                                        input.session_end, input.probe_fit);
  if (!correction.ok()) {
    return absl::Status(
        correction.status().code(),
        absl::StrCat(correction.status().message(), "; nothing was changed"));
  }
  for (size_t i = 0; i < correction->probes.size(); ++i) {
    correction->probes[i].position = input.probes->readings[i].position;
  }
  thermal::ApplyTemperatureCorrection(*correction, &points);
  for (size_t i = 0; i < points.size(); ++i) {
    (*session_points)[i].temperature = points[i].temperature;
    (*session_points)[i].standard_deviation = points[i].standard_deviation;
  }
  return correction;
}

std::vector<io::SiteSessionProbeRow> ToProbeRows(
    const thermal::TemperatureCorrection& correction) {
  std::vector<io::SiteSessionProbeRow> rows;
  for (const thermal::ProbeResidual& probe : correction.probes) {
    rows.push_back(io::SiteSessionProbeRow{
        0, probe.line, probe.position.x(), probe.position.y(),
        probe.position.z(), probe.reference, probe.map, probe.corrected,
        probe.num_points});
  }
  return rows;
}

}  // namespace

absl::Status ValidateMonitorOptions(const proto::MonitorOptions& options) {
  for (const absl::Status& status :
       {registration::ValidateRegistrationOptions(options.registration()),
        ValidateMeasurementGridOptions(options.measurement_grid()),
        ValidateSamplingOptions(options.sampling())}) {
    if (!status.ok()) return status;
  }
  return absl::OkStatus();
}

absl::StatusOr<AddSessionReport> AddSessionToSite(
    const SessionInput& input, const proto::MonitorOptions& options,
    io::SiteDatabase* database) {
  absl::Status status = ValidateMonitorOptions(options);
  if (!status.ok()) return status;
  // One snapshot for everything the session is computed from; AddSession
  // later checks that no other add committed since (based_on_sessions).
  absl::StatusOr<std::optional<io::SiteSessionRow>> existing;
  absl::StatusOr<std::vector<io::SiteSessionRow>> sessions;
  absl::StatusOr<std::vector<io::SiteWallRow>> wall_rows;
  absl::StatusOr<std::vector<io::SitePointRow>> point_rows;
  absl::StatusOr<std::vector<io::SiteReferencePointRow>> reference_rows;
  status = database->ReadConsistently([&]() -> absl::Status {
    existing = database->FindSessionBySha256(input.state_sha256);
    if (!existing.ok()) return existing.status();
    sessions = database->Sessions();
    if (!sessions.ok()) return sessions.status();
    wall_rows = database->Walls();
    if (!wall_rows.ok()) return wall_rows.status();
    point_rows = database->Points();
    if (!point_rows.ok()) return point_rows.status();
    reference_rows = database->ReferencePoints();
    return reference_rows.status();
  });
  if (!status.ok()) return status;
  if (existing->has_value()) {
    return absl::AlreadyExistsError(absl::StrCat(
        "'", input.state_path, "' is already in site database '",
        database->path(), "' as session ", (*existing)->id, " (added from '",
        (*existing)->state_path, "', same SHA-256); nothing was changed"));
  }
  const common::Time time =
      input.time ? *input.time
                 : common::FromNanoseconds(input.metadata.start_time_ns());
  if (!input.time && input.metadata.start_time_ns() == 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "'", input.state_path,
        "' has no session start time; give the time of the session"));
  }
  if (input.map_points.empty()) {
    return absl::FailedPreconditionError(absl::StrCat(
        "'", input.state_path,
        "' has an empty thermal map: no wall was seen, nothing to add"));
  }
  for (const io::SiteSessionRow& row : *sessions) {
    if (row.time_ns == common::ToNanoseconds(time)) {
      return absl::FailedPreconditionError(absl::StrCat(
          "site database '", database->path(), "' already has session ", row.id,
          " ('", row.state_path, "') at ", common::ToString(time),
          "; one session per time (give the session's own time); nothing "
          "was changed"));
    }
  }
  AddSessionReport report;
  report.defines_site = sessions->empty();
  const registration::WallCloud reference = ToWallCloud(*reference_rows);
  if (report.defines_site) {
    report.registration.accepted = true;
    report.registration.fitness = 1.;
    report.registration.coarse_score = 1.;
  } else {
    report.registration = registration::RegisterSession(
        ToWallCloud(input.map_points), reference, options.registration());
    if (!report.registration.accepted) {
      return absl::FailedPreconditionError(absl::StrFormat(
          "'%s' does not register to site '%s' (database '%s'): %s "
          "(coarse score %.3f, fitness %.3f, RMS %.3f m); nothing was "
          "changed",
          input.state_path, (*sessions)[0].site_name, database->path(),
          report.registration.reason, report.registration.coarse_score,
          report.registration.fitness, report.registration.rms));
    }
  }
  const common::Rigid2d& site_from_session =
      report.registration.site_from_session;
  // The session's points, anchored to the probes if there are any (a copy
  // only then).
  const std::vector<SurfacePoint>* session_points = &input.map_points;
  std::vector<SurfacePoint> anchored_points;
  if (input.probes.has_value()) {
    anchored_points = input.map_points;
    absl::StatusOr<thermal::TemperatureCorrection> correction =
        AnchorToSiteProbes(input, site_from_session, &anchored_points);
    if (!correction.ok()) return correction.status();
    report.temperature_correction = std::move(*correction);
    session_points = &anchored_points;
  }
  const std::vector<SurfacePoint> site_points =
      TransformSurfacePoints(*session_points, site_from_session);

  io::NewSessionRecord record;
  record.based_on_sessions = static_cast<int64_t>(sessions->size());
  record.session.time_ns = common::ToNanoseconds(time);
  record.session.state_path = input.state_path;
  record.session.state_sha256 = input.state_sha256;
  record.session.site_name = input.metadata.site_name();
  if (input.metadata.has_hours_since_pour()) {
    record.session.hours_since_pour = input.metadata.hours_since_pour();
  }
  record.session.site_from_session_x = site_from_session.translation().x();
  record.session.site_from_session_y = site_from_session.translation().y();
  record.session.site_from_session_yaw = site_from_session.normalized_angle();
  record.session.registration_rms = report.registration.rms;
  record.session.registration_fitness = report.registration.fitness;
  record.session.registration_coarse_score = report.registration.coarse_score;
  record.map = input.map;
  if (report.temperature_correction.has_value()) {
    record.probes = ToProbeRows(*report.temperature_correction);
  }

  // New walls on surface that no wall covers yet.
  std::vector<WallFace> walls;
  for (const io::SiteWallRow& row : *wall_rows)
    walls.push_back(ToWallFace(row));
  std::vector<SurfacePoint> uncovered;
  for (const SurfacePoint& p : site_points) {
    if (!IsCovered(p, walls, options.measurement_grid()))
      uncovered.push_back(p);
  }
  const std::vector<WallFace> new_walls =
      DetectWalls(uncovered, options.measurement_grid());
  report.new_walls = static_cast<int>(new_walls.size());

  std::map<int64_t, Eigen::Vector2d> normal_of_wall;
  for (const io::SiteWallRow& row : *wall_rows) {
    normal_of_wall[row.id] = Eigen::Vector2d(row.normal_x, row.normal_y);
  }
  const PointSampler sampler(site_points, options.sampling());
  for (const io::SitePointRow& point : *point_rows) {
    const std::optional<PointSample> sample =
        sampler.Sample(Eigen::Vector3d(point.x, point.y, point.z),
                       normal_of_wall[point.wall_id]);
    if (!sample) continue;
    io::NewSessionRecord::Sample row;
    row.row.point_id = point.id;
    row.row.temperature = sample->temperature;
    row.row.standard_deviation = sample->standard_deviation;
    row.row.num_views = sample->num_views;
    record.samples.push_back(row);
  }
  for (size_t w = 0; w < new_walls.size(); ++w) {
    record.walls.push_back(ToWallRow(
        new_walls[w], absl::StrCat("wall ", wall_rows->size() + w + 1)));
    for (const GridPoint& grid_point : LayMeasurementGrid(
             new_walls[w], options.measurement_grid().spacing())) {
      io::NewSessionRecord::Point point;
      point.row.x = grid_point.position.x();
      point.row.y = grid_point.position.y();
      point.row.z = grid_point.position.z();
      point.row.u = grid_point.u;
      point.row.v = grid_point.v;
      point.new_wall_index = static_cast<int64_t>(w);
      record.points.push_back(point);
      const std::optional<PointSample> sample =
          sampler.Sample(grid_point.position, new_walls[w].normal);
      if (!sample) continue;
      io::NewSessionRecord::Sample row;
      row.new_point_index = static_cast<int64_t>(record.points.size()) - 1;
      row.row.temperature = sample->temperature;
      row.row.standard_deviation = sample->standard_deviation;
      row.row.num_views = sample->num_views;
      record.samples.push_back(row);
    }
  }
  report.new_points = static_cast<int>(record.points.size());
  report.samples = static_cast<int>(record.samples.size());
  report.site_points = static_cast<int>(point_rows->size()) + report.new_points;

  // The site's geometry grows by the session's surface not yet in it.
  const registration::WallCloud thinned = registration::ThinWallCloud(
      ToWallCloud(site_points), options.registration().icp_voxel_size());
  const registration::WallCloudIndex index(&reference);
  const double min_cosine = std::cos(
      common::DegToRad(options.registration().max_normal_angle_degrees()));
  for (size_t i = 0; i < thinned.size(); ++i) {
    if (index.FindCompatible(thinned.points[i], thinned.normals[i],
                             options.registration().icp_voxel_size(),
                             min_cosine)) {
      continue;
    }
    record.reference_points.push_back(io::SiteReferencePointRow{
        thinned.points[i].x(), thinned.points[i].y(), thinned.normals[i].x(),
        thinned.normals[i].y()});
  }

  const absl::StatusOr<int64_t> id = database->AddSession(record);
  if (!id.ok()) return id.status();
  report.session_id = *id;
  return report;
}

absl::StatusOr<curing::SiteSeries> LoadSiteSeries(
    const io::SiteDatabase& database) {
  curing::SiteSeries series;
  // One snapshot: a session added meanwhile is wholly in it or not at all
  // (separate reads could see its samples but not its session row).
  absl::StatusOr<std::vector<io::SiteSessionRow>> sessions;
  absl::StatusOr<std::vector<io::SiteWallRow>> walls;
  absl::StatusOr<std::vector<io::SitePointRow>> points;
  absl::StatusOr<std::vector<io::SiteSampleRow>> samples;
  absl::StatusOr<std::vector<io::SiteSessionMapRow>> maps;
  absl::StatusOr<std::vector<io::SiteSessionProbeRow>> probes;
  const absl::Status status = database.ReadConsistently([&]() -> absl::Status {
    sessions = database.Sessions();
    if (!sessions.ok()) return sessions.status();
    walls = database.Walls();
    if (!walls.ok()) return walls.status();
    points = database.Points();
    if (!points.ok()) return points.status();
    samples = database.Samples();
    if (!samples.ok()) return samples.status();
    maps = database.SessionMaps();
    if (!maps.ok()) return maps.status();
    probes = database.SessionProbes();
    return probes.status();
  });
  if (!status.ok()) return status;
  if (!sessions->empty()) series.site_name = (*sessions)[0].site_name;
  std::map<int64_t, common::Time> time_of_session;
  for (const io::SiteSessionRow& row : *sessions) {
    curing::Session session;
    session.id = row.id;
    session.time = common::FromNanoseconds(row.time_ns);
    session.state_path = row.state_path;
    session.state_sha256 = row.state_sha256;
    session.hours_since_pour = row.hours_since_pour;
    session.site_from_session_translation =
        Eigen::Vector2d(row.site_from_session_x, row.site_from_session_y);
    session.site_from_session_yaw = row.site_from_session_yaw;
    session.registration_rms_m = row.registration_rms;
    session.registration_fitness = row.registration_fitness;
    for (const io::SiteSessionProbeRow& probe : *probes) {
      if (probe.session_id != row.id) continue;
      session.probes.push_back(curing::Session::Probe{
          static_cast<int>(probe.csv_line),
          Eigen::Vector3d(probe.x, probe.y, probe.z), probe.reference,
          probe.measured, probe.corrected});
    }
    series.sessions.push_back(session);
    time_of_session[row.id] = session.time;
  }
  for (const io::SiteWallRow& row : *walls) {
    curing::Wall wall;
    wall.id = row.id;
    wall.name = row.name;
    wall.start = Eigen::Vector2d(row.start_x, row.start_y);
    wall.end = Eigen::Vector2d(row.end_x, row.end_y);
    wall.normal = Eigen::Vector2d(row.normal_x, row.normal_y);
    wall.floor_z = row.floor_z;
    wall.height = row.height;
    series.walls.push_back(wall);
  }
  std::map<int64_t, size_t> index_of_point;
  for (const io::SitePointRow& row : *points) {
    curing::MeasurementPoint point;
    point.id = row.id;
    point.wall_id = row.wall_id;
    point.position = Eigen::Vector3d(row.x, row.y, row.z);
    point.u = row.u;
    point.v = row.v;
    index_of_point[row.id] = series.points.size();
    series.points.push_back(point);
  }
  for (const io::SiteSessionMapRow& row : *maps) {
    series.maps.push_back(curing::SessionMap{
        row.session_id, row.resolution,
        Eigen::Vector2d(row.origin_x, row.origin_y), row.png});
  }
  // Samples() is ordered by point, then session time.
  for (const io::SiteSampleRow& row : *samples) {
    const auto point = index_of_point.find(row.point_id);
    const auto time = time_of_session.find(row.session_id);
    if (point == index_of_point.end() || time == time_of_session.end()) {
      return absl::DataLossError(absl::StrCat(
          "site database '", database.path(), "': a sample names point ",
          row.point_id, " or session ", row.session_id, " which do not exist"));
    }
    curing::Sample sample;
    sample.session_id = row.session_id;
    sample.time = time->second;
    sample.temperature = row.temperature;
    sample.standard_deviation = row.standard_deviation;
    sample.num_views = row.num_views;
    series.points[point->second].samples.push_back(sample);
  }
  return series;
}

}  // namespace monitor
}  // namespace thermal_slam
