#include "sensor/simulation/scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {
namespace {

class Checker {
 public:
  explicit Checker(const std::string& scenario) : scenario_(scenario) {}

  // Records an error for 'key' unless 'ok'.
  void Expect(bool ok, const std::string& key, const std::string& expected,
              double value) {
    if (ok || !status_.ok()) return;
    status_ = absl::InvalidArgumentError(
        absl::StrFormat("scenario '%s': '%s' must be %s (got %g)", scenario_,
                        key, expected, value));
  }
  void Positive(double value, const std::string& key) {
    Expect(std::isfinite(value) && value > 0., key, "> 0", value);
  }
  void NonNegative(double value, const std::string& key) {
    Expect(std::isfinite(value) && value >= 0., key, ">= 0", value);
  }
  void Probability(double value, const std::string& key) {
    Expect(std::isfinite(value) && value >= 0. && value <= 1., key, "in [0, 1]",
           value);
  }
  void Finite(double value, const std::string& key) {
    Expect(std::isfinite(value), key, "finite", value);
  }
  const absl::Status& status() const { return status_; }

 private:
  std::string scenario_;
  absl::Status status_;
};

}  // namespace

absl::StatusOr<std::string> ResolveScenarioPath(
    const common::ConfigurationFileResolver& resolver,
    const std::string& name_or_path) {
  if (name_or_path.empty()) {
    return absl::InvalidArgumentError(
        "no scenario given (e.g. --scenario=site_floor)");
  }
  const bool is_path = absl::StrContains(name_or_path, "/") ||
                       absl::EndsWith(name_or_path, ".lua");
  if (is_path && std::filesystem::exists(name_or_path)) return name_or_path;
  const std::string basename =
      is_path ? name_or_path : absl::StrCat("scenarios/", name_or_path, ".lua");
  return resolver.Resolve(basename);
}

absl::StatusOr<proto::SimulationOptions> LoadScenario(
    const common::ConfigurationFileResolver& resolver,
    const std::string& name_or_path) {
  const absl::StatusOr<std::string> path =
      ResolveScenarioPath(resolver, name_or_path);
  if (!path.ok()) return path.status();
  // The file's own directory comes first so a user's scenario can include its
  // neighbours; "scenarios/scenario_defaults.lua" resolves in the shipped
  // directory.
  const std::filesystem::path file(*path);
  std::vector<std::string> directories = {file.parent_path().string()};
  for (const std::string& directory : resolver.directories()) {
    directories.push_back(directory);
  }
  const common::ConfigurationFileResolver file_resolver(directories);
  proto::SimulationOptions options;
  const absl::Status status = common::LoadLuaConfiguration(
      file_resolver, file.filename().string(), &options);
  if (!status.ok()) return status;
  const absl::Status valid = ValidateScenario(options);
  if (!valid.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(path.value(), ": ", valid.message()));
  }
  return options;
}

absl::Status ValidateScenario(const proto::SimulationOptions& options) {
  Checker check(options.name());
  check.Finite(options.start_time_unix_s(), "start_time_unix_s");
  check.Expect(options.start_time_unix_s() >= 0., "start_time_unix_s",
               ">= 0 (ROS time starts in 1970)", options.start_time_unix_s());
  check.Finite(options.hours_since_pour(), "hours_since_pour");
  check.Positive(options.duration_s(), "duration_s");
  check.Positive(options.ground_truth_rate_hz(), "ground_truth_rate_hz");
  check.Positive(options.wall_truth_spacing(), "wall_truth_spacing");

  const proto::SimSiteOptions& site = options.site();
  check.Positive(site.grid_cell_size(), "site.grid_cell_size");
  if (site.ceiling().present()) {
    check.Positive(site.ceiling().height(), "site.ceiling.height");
  }
  for (int i = 0; i < site.floor().undulations_size(); ++i) {
    const auto& undulation = site.floor().undulations(i);
    check.Positive(
        undulation.wavelength(),
        absl::StrFormat("site.floor.undulations[%d].wavelength", i + 1));
  }
  for (int i = 0; i < site.walls_size(); ++i) {
    const proto::SimWallOptions& wall = site.walls(i);
    const std::string key = absl::StrFormat("site.walls[%d]", i + 1);
    const double length = std::hypot(wall.to().x() - wall.from().x(),
                                     wall.to().y() - wall.from().y());
    check.Positive(length, key + " length (from -> to)");
    check.Positive(wall.thickness(), key + ".thickness");
    check.Positive(wall.height(), key + ".height");
    check.Probability(wall.sun_exposure(), key + ".sun_exposure");
    std::vector<std::pair<double, double>> spans;
    for (int j = 0; j < wall.openings_size(); ++j) {
      const proto::SimOpeningOptions& opening = wall.openings(j);
      const std::string okey = absl::StrFormat("%s.openings[%d]", key, j + 1);
      check.NonNegative(opening.offset(), okey + ".offset");
      check.Positive(opening.width(), okey + ".width");
      check.Expect(opening.offset() + opening.width() <= length + 1e-9,
                   okey + ".offset + width", "<= the wall's length",
                   opening.offset() + opening.width());
      check.NonNegative(opening.sill_height(), okey + ".sill_height");
      check.Expect(opening.head_height() > opening.sill_height(),
                   okey + ".head_height", "> sill_height",
                   opening.head_height());
      check.Expect(opening.head_height() <= wall.height(),
                   okey + ".head_height", "<= the wall's height",
                   opening.head_height());
      spans.push_back({opening.offset(), opening.offset() + opening.width()});
    }
    std::sort(spans.begin(), spans.end());
    for (size_t j = 1; j < spans.size(); ++j) {
      check.Expect(spans[j].first >= spans[j - 1].second, key + ".openings",
                   "apart from each other (openings overlap at offset)",
                   spans[j].first);
    }
  }
  for (int i = 0; i < site.columns_size(); ++i) {
    const auto& column = site.columns(i);
    const std::string key = absl::StrFormat("site.columns[%d]", i + 1);
    check.Positive(column.size_x(), key + ".size_x");
    check.Positive(column.size_y(), key + ".size_y");
    check.Positive(column.height(), key + ".height");
  }
  for (int i = 0; i < site.obstacles_size(); ++i) {
    const auto& obstacle = site.obstacles(i);
    const std::string key = absl::StrFormat("site.obstacles[%d]", i + 1);
    check.Positive(std::hypot(obstacle.to().x() - obstacle.from().x(),
                              obstacle.to().y() - obstacle.from().y()),
                   key + " length (from -> to)");
    check.Positive(obstacle.thickness(), key + ".thickness");
    check.Expect(obstacle.top_height() > obstacle.bottom_height(),
                 key + ".top_height", "> bottom_height", obstacle.top_height());
  }

  const proto::SimTrajectoryOptions& trajectory = options.trajectory();
  check.Expect(trajectory.waypoints_size() >= 2, "trajectory.waypoints",
               "a list of at least 2 points; count",
               trajectory.waypoints_size());
  check.NonNegative(trajectory.corner_radius(), "trajectory.corner_radius");
  check.Positive(trajectory.min_speed(), "trajectory.min_speed");
  check.Expect(trajectory.max_speed() >= trajectory.min_speed(),
               "trajectory.max_speed", ">= min_speed", trajectory.max_speed());
  check.Positive(trajectory.max_lateral_acceleration(),
                 "trajectory.max_lateral_acceleration");
  check.Positive(trajectory.max_acceleration(), "trajectory.max_acceleration");
  check.NonNegative(trajectory.initial_standstill_s(),
                    "trajectory.initial_standstill_s");
  check.Expect(
      trajectory.start_waypoint() >= 0 &&
          trajectory.start_waypoint() + 2 <= trajectory.waypoints_size(),
      "trajectory.start_waypoint", "0 to (number of waypoints - 2)",
      trajectory.start_waypoint());

  const proto::SimLaserOptions& laser = options.laser();
  check.Expect(laser.num_beams() >= 2, "laser.num_beams", ">= 2",
               laser.num_beams());
  check.Expect(laser.angle_max_degrees() > laser.angle_min_degrees(),
               "laser.angle_max_degrees", "> angle_min_degrees",
               laser.angle_max_degrees());
  check.Expect(laser.angle_max_degrees() - laser.angle_min_degrees() <= 360.,
               "laser.angle_max_degrees - angle_min_degrees", "<= 360",
               laser.angle_max_degrees() - laser.angle_min_degrees());
  check.Positive(laser.rate_hz(), "laser.rate_hz");
  check.NonNegative(laser.min_range(), "laser.min_range");
  check.Expect(laser.max_range() > laser.min_range(), "laser.max_range",
               "> min_range", laser.max_range());
  check.NonNegative(laser.range_noise_stddev(), "laser.range_noise_stddev");
  check.Probability(laser.dropout_probability(), "laser.dropout_probability");
  check.Probability(laser.glass_return_probability(),
                    "laser.glass_return_probability");
  check.Positive(laser.height_above_floor(), "laser.height_above_floor");

  const proto::SimImuOptions& imu = options.imu();
  check.Positive(imu.rate_hz(), "imu.rate_hz");
  check.NonNegative(imu.accelerometer_noise_stddev(),
                    "imu.accelerometer_noise_stddev");
  check.NonNegative(imu.gyroscope_noise_stddev(), "imu.gyroscope_noise_stddev");
  check.NonNegative(imu.accelerometer_bias_stddev(),
                    "imu.accelerometer_bias_stddev");
  check.NonNegative(imu.gyroscope_bias_stddev(), "imu.gyroscope_bias_stddev");

  const proto::SimThermalCameraOptions& camera = options.thermal_camera();
  check.Expect(camera.width() > 0, "thermal_camera.width", "> 0",
               camera.width());
  check.Expect(camera.height() > 0, "thermal_camera.height", "> 0",
               camera.height());
  check.Expect(camera.horizontal_fov_degrees() > 0. &&
                   camera.horizontal_fov_degrees() < 180.,
               "thermal_camera.horizontal_fov_degrees", "in (0, 180)",
               camera.horizontal_fov_degrees());
  check.Expect(camera.distortion_coefficients_size() == 5,
               "thermal_camera.distortion_coefficients",
               "5 numbers (plumb_bob k1 k2 p1 p2 k3); count",
               camera.distortion_coefficients_size());
  check.Positive(camera.rate_hz(), "thermal_camera.rate_hz");
  check.NonNegative(camera.netd_kelvin(), "thermal_camera.netd_kelvin");
  check.Expect(camera.min_pixels_for_seen_face() >= 1,
               "thermal_camera.min_pixels_for_seen_face", ">= 1",
               camera.min_pixels_for_seen_face());

  if (camera.has_realism()) {
    const proto::SimCameraRealismOptions& realism = camera.realism();
    const std::string key = "thermal_camera.realism.";
    check.Finite(realism.offset_celsius(), key + "offset_celsius");
    check.Positive(realism.gain(), key + "gain");
    check.Finite(realism.drift_celsius_per_10_min(),
                 key + "drift_celsius_per_10_min");
    check.NonNegative(realism.flat_field_interval_s(),
                      key + "flat_field_interval_s");
    check.NonNegative(realism.flat_field_max_step_celsius(),
                      key + "flat_field_max_step_celsius");
    check.Finite(realism.vignetting_corner_celsius(),
                 key + "vignetting_corner_celsius");
    const proto::SimEmissivityOptions& e = realism.emissivity();
    for (const auto& [value, name] :
         {std::pair<double, const char*>{e.concrete(), "concrete"},
          {e.glass(), "glass"},
          {e.obstacle(), "obstacle"},
          {e.floor(), "floor"},
          {e.ceiling(), "ceiling"}}) {
      check.Expect(value > 0. && value <= 1., key + "emissivity." + name,
                   "in (0, 1]", value);
    }
    check.Expect(std::isfinite(realism.reflected_temperature_celsius()) &&
                     realism.reflected_temperature_celsius() > -273.15,
                 key + "reflected_temperature_celsius", "above -273.15 degC",
                 realism.reflected_temperature_celsius());
    check.Expect(std::isfinite(realism.time_offset_s()) &&
                     std::abs(realism.time_offset_s()) <= 1.,
                 key + "time_offset_s", "within [-1, 1] s",
                 realism.time_offset_s());
    for (const auto& [v, name] :
         {std::pair<proto::Vector3d, const char*>{
              realism.mounting_error_translation(),
              "mounting_error_translation"},
          {realism.mounting_error_degrees(), "mounting_error_degrees"}}) {
      check.Finite(v.x(), key + name + ".x");
      check.Finite(v.y(), key + name + ".y");
      check.Finite(v.z(), key + name + ".z");
    }
  }

  const proto::SimTemperatureOptions& temperature = options.temperature();
  check.Positive(temperature.hydration_peak_hours(),
                 "temperature.hydration_peak_hours");
  check.Positive(temperature.texture_cell_size(),
                 "temperature.texture_cell_size");
  check.NonNegative(temperature.window_frame_width(),
                    "temperature.window_frame_width");
  for (int i = 0; i < temperature.patches_size(); ++i) {
    check.Positive(temperature.patches(i).radius(),
                   absl::StrFormat("temperature.patches[%d].radius", i + 1));
  }
  const auto& topics = options.topics();
  check.Expect(!topics.laser().empty() && !topics.imu().empty() &&
                   !topics.thermal_image().empty() &&
                   !topics.thermal_camera_info().empty(),
               "topics", "four non-empty topic names; empty ones", 0);
  return check.status();
}

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam
