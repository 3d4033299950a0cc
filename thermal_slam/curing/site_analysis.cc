#include "thermal_slam/curing/site_analysis.h"

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "absl/strings/str_cat.h"
#include "thermal_slam/curing/forecast.h"
#include "thermal_slam/curing/pour_time.h"
#include "thermal_slam/curing/strength.h"

namespace thermal_slam {
namespace curing {
namespace {

absl::Status RequirePositive(double value, const std::string& key) {
  if (!std::isfinite(value) || !(value > 0.)) {
    return absl::InvalidArgumentError(
        absl::StrCat(key, " = ", value, ": expected a finite positive number"));
  }
  return absl::OkStatus();
}

absl::Status RequireFinite(double value, const std::string& key) {
  if (!std::isfinite(value)) {
    return absl::InvalidArgumentError(
        absl::StrCat(key, " = ", value, ": expected a finite number"));
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status CheckCuringOptions(const proto::CuringOptions& options) {
  const auto& interpolation = options.interpolation();
  const auto& maturity = options.maturity();
  const auto& alerts = options.alerts();
  const auto& report = options.report();
  for (const absl::Status& status : {
           RequirePositive(interpolation.max_gap_hours(),
                           "interpolation.max_gap_hours"),
           RequirePositive(interpolation.integration_step_hours(),
                           "interpolation.integration_step_hours"),
           RequireFinite(interpolation.placement_temperature(),
                         "interpolation.placement_temperature"),
           RequireFinite(maturity.datum_temperature(),
                         "maturity.datum_temperature"),
           RequireFinite(maturity.reference_temperature(),
                         "maturity.reference_temperature"),
           RequirePositive(maturity.activation_energy(),
                           "maturity.activation_energy"),
           RequireFinite(maturity.fhp_threshold_temperature(),
                         "maturity.fhp_threshold_temperature"),
           RequireFinite(maturity.fhp_slope(), "maturity.fhp_slope"),
           CheckStrengthCalibration(options.strength()),
           RequireFinite(alerts.minimum_temperature(),
                         "alerts.minimum_temperature"),
           RequirePositive(alerts.max_cooling_rate(),
                           "alerts.max_cooling_rate"),
           RequireFinite(alerts.min_cooling_interval_hours(),
                         "alerts.min_cooling_interval_hours"),
           RequirePositive(alerts.max_differential(),
                           "alerts.max_differential"),
           RequirePositive(report.image_pixels_per_metre(),
                           "report.image_pixels_per_metre"),
           RequirePositive(report.max_image_size(), "report.max_image_size"),
           CheckForecastOptions(options.forecast()),
       }) {
    if (!status.ok()) return status;
  }
  if (maturity.reference_temperature() <= -kZeroCelsiusInKelvin) {
    return absl::InvalidArgumentError(
        "maturity.reference_temperature: must be above -273.15 degC");
  }
  if (report.view3d_max_points() < 1) {
    return absl::InvalidArgumentError(
        "report.view3d_max_points: expected >= 1");
  }
  if (report.max_alert_plots_per_wall() < 0 ||
      report.max_alerts_listed_per_wall() < 0) {
    return absl::InvalidArgumentError(
        "report.max_alert_plots_per_wall / max_alerts_listed_per_wall: "
        "expected >= 0");
  }
  if (report.has_temperature_scale_min() !=
          report.has_temperature_scale_max() ||
      (report.has_temperature_scale_min() &&
       !(report.temperature_scale_min() < report.temperature_scale_max()))) {
    return absl::InvalidArgumentError(
        "report.temperature_scale_min/max: give both, min < max");
  }
  if (report.has_maturity_scale_min() != report.has_maturity_scale_max() ||
      (report.has_maturity_scale_min() &&
       !(report.maturity_scale_min() < report.maturity_scale_max()))) {
    return absl::InvalidArgumentError(
        "report.maturity_scale_min/max: give both, min < max");
  }
  return absl::OkStatus();
}

absl::StatusOr<SiteAnalysis> AnalyseSite(const SiteSeries& site,
                                         const proto::CuringOptions& options) {
  absl::Status status = CheckCuringOptions(options);
  if (!status.ok()) return status;
  status = CheckPourTimeWallNames(options.pour(), site);
  if (!status.ok()) return status;

  std::set<int64_t> wall_ids;
  for (const Wall& wall : site.walls) {
    if (!wall_ids.insert(wall.id).second) {
      return absl::InvalidArgumentError(absl::StrCat(
          "site '", site.site_name, "': wall id ", wall.id, " appears twice"));
    }
  }
  for (size_t i = 1; i < site.sessions.size(); ++i) {
    if (site.sessions[i].time < site.sessions[i - 1].time) {
      return absl::InvalidArgumentError(absl::StrCat(
          "site '", site.site_name, "': session ", site.sessions[i].id,
          " is earlier than session ", site.sessions[i - 1].id,
          " (sessions must be in time order)"));
    }
  }

  SiteAnalysis analysis;
  absl::StatusOr<SitePourTimes> pour_times =
      ResolvePourTimes(site, options.pour());
  if (!pour_times.ok()) return pour_times.status();
  analysis.pour_times = std::move(*pour_times);
  std::map<int64_t, const WallPourTime*> pour_of_wall;
  for (const WallPourTime& wall : analysis.pour_times.walls) {
    pour_of_wall[wall.wall_id] = &wall;
  }
  analysis.evaluation_time = common::Time();
  if (!site.sessions.empty()) {
    analysis.evaluation_time = site.sessions.back().time;
  }
  for (const MeasurementPoint& point : site.points) {
    for (const Sample& sample : point.samples) {
      analysis.evaluation_time =
          std::max(analysis.evaluation_time, sample.time);
    }
  }
  // Only compared when there is a session.
  const int64_t latest_session =
      site.sessions.empty() ? -1 : site.sessions.back().id;

  analysis.points.reserve(site.points.size());
  for (const MeasurementPoint& point : site.points) {
    const auto wall = pour_of_wall.find(point.wall_id);
    if (wall == pour_of_wall.end()) {
      return absl::InvalidArgumentError(
          absl::StrCat("site '", site.site_name, "': point ", point.id,
                       " is on wall ", point.wall_id,
                       ", which is not a wall "
                       "of the site"));
    }
    PointAnalysis result;
    result.point_id = point.id;
    result.wall_id = point.wall_id;
    result.pour_time = wall->second->time;
    absl::StatusOr<TemperatureHistory> history = BuildTemperatureHistory(
        point.samples, result.pour_time, options.interpolation(),
        absl::StrCat("point ", point.id));
    if (!history.ok()) return history.status();
    result.history = std::move(history).value();
    if (!point.samples.empty()) {
      result.maturity_curve =
          IntegrateMaturity(result.history, result.history.end(),
                            options.interpolation(), options.maturity());
      for (const Sample& sample : point.samples) {
        const MaturitySample m = MaturityAt(result.maturity_curve, sample.time);
        result.maturity_at_samples.push_back(m);
        result.strength_at_samples.push_back(
            EstimateStrength(m, options.strength()));
      }
      const Sample& last = point.samples.back();
      result.latest_temperature = last.temperature;
      result.latest_sample_time = last.time;
      result.latest_maturity = result.maturity_at_samples.back();
      result.latest_strength = result.strength_at_samples.back();
      result.seen_in_latest_session =
          !site.sessions.empty() && last.session_id == latest_session;
      result.required_strength_time =
          TimeAtRequiredStrength(result.maturity_curve, options.strength());
      result.longest_gap_hours =
          LongestGapHours(result.history, analysis.evaluation_time);
      result.long_gaps = FindLongGaps(result.history, analysis.evaluation_time,
                                      options.interpolation());
    }
    analysis.points.push_back(std::move(result));
  }
  analysis.alerts = FindAlerts(site, options.alerts());
  return analysis;
}

absl::StatusOr<MaturitySample> PointMaturityAt(
    const MeasurementPoint& point, const std::string& wall_name,
    const proto::CuringOptions& options, common::Time time) {
  absl::Status status = CheckCuringOptions(options);
  if (!status.ok()) return status;
  absl::StatusOr<std::optional<common::Time>> pour =
      PourTimeOfWall(options.pour(), wall_name);
  if (!pour.ok()) return pour.status();
  std::vector<Sample> samples;
  for (const Sample& sample : point.samples) {
    if (sample.time <= time) samples.push_back(sample);
  }
  absl::StatusOr<TemperatureHistory> history =
      BuildTemperatureHistory(samples, *pour, options.interpolation(),
                              absl::StrCat("point ", point.id));
  if (!history.ok()) return history.status();
  const std::vector<MaturitySample> curve = IntegrateMaturity(
      *history, time, options.interpolation(), options.maturity());
  return MaturityAt(curve, time);
}

}  // namespace curing
}  // namespace thermal_slam
