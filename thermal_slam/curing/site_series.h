#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_SITE_SERIES_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_SITE_SERIES_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "common/time.h"

namespace thermal_slam {
namespace curing {

// What the curing monitor knows about one site: its walls, the fixed
// measurement points on them (site frame) and every session's temperature at
// each point. The site database (io/ + thermal_slam/monitor) fills it; the
// analytics and the report (thermal_slam/curing) read it.

// A planar wall face in the site frame: the segment from 'start' to 'end' at
// floor level, 'height' tall, seen from the side 'normal' points to.
struct Wall {
  int64_t id = 0;
  std::string name;  // e.g. "wall 3"
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d end = Eigen::Vector2d::Zero();
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();
  double floor_z = 0.;  // z of the bottom edge in the site frame
  double height = 0.;
};

// One registered session (one run of the robot, one state file).
struct Session {
  int64_t id = 0;
  common::Time time;  // when it was measured (the run's start, or --time)
  std::string state_path;
  std::string state_sha256;
  // What the session's state file says (`run --hours_since_pour=H`): H hours
  // after the pour at 'time'. The monitor derives pour times from it.
  std::optional<double> hours_since_pour;
  // Registration to the site frame: the session's map frame in the site
  // frame, the residual RMS (m) and the inlier fraction.
  Eigen::Vector2d site_from_session_translation = Eigen::Vector2d::Zero();
  double site_from_session_yaw = 0.;  // rad
  double registration_rms_m = 0.;
  double registration_fitness = 0.;
  // Contact probes that anchored the session's temperatures (monitor add
  // --reference_temperatures), in CSV line order; empty without.
  struct Probe {
    int csv_line = 0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  // site frame
    double reference = 0.;                               // the probe's degC
    double measured = 0.;   // the session's map there, as measured
    double corrected = 0.;  // after the correction the probes fitted
  };
  std::vector<Probe> probes;
};

// A session's occupancy map as the monitor stored it: a greyscale PNG in ROS
// map_server's convention (254 free, 0 occupied, 205 unknown, row 0 at the
// top) in the session's map frame.
struct SessionMap {
  int64_t session_id = 0;
  double resolution = 0.;  // m per pixel
  // The lower-left corner of the lower-left pixel (session map frame, m).
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  std::string png;
};

// One session's reading of one measurement point.
struct Sample {
  int64_t session_id = 0;
  common::Time time;
  float temperature = 0.f;         // degC
  float standard_deviation = 0.f;  // degC, of the map points used
  int32_t num_views = 0;
};

// A fixed point on a wall (regular grid on the wall surface).
struct MeasurementPoint {
  int64_t id = 0;
  int64_t wall_id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // site frame
  // Along the wall from its start (m) and above its bottom edge (m).
  double u = 0.;
  double v = 0.;
  // Time order; sessions that saw nothing there have no sample.
  std::vector<Sample> samples;
};

struct SiteSeries {
  std::string site_name;
  std::vector<Wall> walls;
  std::vector<Session> sessions;  // time order
  std::vector<MeasurementPoint> points;
  std::vector<SessionMap> maps;  // session order; not every session has one
};

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_SITE_SERIES_H_
