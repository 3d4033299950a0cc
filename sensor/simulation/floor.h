#ifndef THERMAL_SLAM_SENSOR_SIMULATION_FLOOR_H_
#define THERMAL_SLAM_SENSOR_SIMULATION_FLOOR_H_

#include <optional>
#include <vector>

#include "Eigen/Core"
#include "proto/simulation_options.pb.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {

// The floor as a smooth height field: a nominal height plus sinusoidal
// undulations (SimFloorUndulationOptions), which give the robot roll and pitch
// of a few degrees.
class Floor {
 public:
  explicit Floor(const proto::SimFloorOptions& options);

  double Height(const Eigen::Vector2d& xy) const;
  // Unit normal (pointing up) at 'xy'.
  Eigen::Vector3d Normal(const Eigen::Vector2d& xy) const;
  double min_height() const { return min_height_; }
  double max_height() const { return max_height_; }
  double nominal_height() const { return nominal_height_; }

  // First t in (0, max_distance] where origin + t * direction goes below the
  // floor; the ray must start above it.
  std::optional<double> Intersect(const Eigen::Vector3d& origin,
                                  const Eigen::Vector3d& direction,
                                  double max_distance) const;

 private:
  struct Undulation {
    double amplitude;
    double wavenumber;  // 2 pi / wavelength
    Eigen::Vector2d direction;
    double phase;
  };
  double nominal_height_;
  std::vector<Undulation> undulations_;
  double min_height_;
  double max_height_;
};

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_SIMULATION_FLOOR_H_
