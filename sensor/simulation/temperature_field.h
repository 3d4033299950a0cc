#ifndef THERMAL_SLAM_SENSOR_SIMULATION_TEMPERATURE_FIELD_H_
#define THERMAL_SLAM_SENSOR_SIMULATION_TEMPERATURE_FIELD_H_

#include <vector>

#include "Eigen/Core"
#include "proto/simulation_options.pb.h"
#include "sensor/simulation/scene.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {

// The true surface temperature of every surface of a site at one moment
// ('hours_since_pour'); the model is documented at SimTemperatureOptions. It
// depends on the site and the time only, never on the seed.
class TemperatureField {
 public:
  TemperatureField(const proto::SimulationOptions& options, const Scene* scene,
                   double hours_since_pour);

  // Temperature (degrees Celsius) of the surface point 'point' on the face
  // 'face' of material 'material' (as returned in a RayHit).
  double Temperature(const Eigen::Vector3d& point, Material material,
                     const FaceId& face) const;
  double Temperature(const RayHit& hit) const {
    return Temperature(hit.point, hit.material, hit.face);
  }

  // The concrete's rise above ambient from the heat of hydration at an age
  // in hours (zero before the pour).
  double HydrationRise(double age_hours) const;

  // The age (h) of the concrete of 'face': hours_since_pour plus its wall's or
  // column's pour_offset_hours. With HydrationRise it gives the truth at other
  // ages: only the hydration term changes with time.
  double AgeHours(const FaceId& face) const;

 private:
  double ConcreteTemperature(const Eigen::Vector3d& point,
                             const Box& box) const;
  // Smooth noise in [-1, 1] (value noise on a cubic lattice, smoothstep
  // interpolation, two octaves).
  double Texture(const Eigen::Vector3d& point) const;
  bool InWindowFrame(const Eigen::Vector3d& point, int wall_index) const;
  double PourOffsetHours(const Box& box) const;

  const proto::SimulationOptions& options_;
  const Scene* scene_;
  double hours_since_pour_;
  Eigen::Vector2d towards_sun_;
};

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_SIMULATION_TEMPERATURE_FIELD_H_
