#ifndef THERMAL_SLAM_SENSOR_SIMULATION_SIMULATOR_H_
#define THERMAL_SLAM_SENSOR_SIMULATION_SIMULATOR_H_

#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include "Eigen/Core"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/rigid_transform.h"
#include "common/thread_pool.h"
#include "common/time.h"
#include "proto/simulation_options.pb.h"
#include "sensor/camera_calibration.h"
#include "sensor/imu_data.h"
#include "sensor/simulation/imu_model.h"
#include "sensor/simulation/laser_model.h"
#include "sensor/simulation/scene.h"
#include "sensor/simulation/temperature_field.h"
#include "sensor/simulation/thermal_camera_model.h"
#include "sensor/simulation/trajectory.h"
#include "sensor/thermal_image.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {

// Receives a simulated run in stamp order. Returning an error stops the run.
class SimulationSink {
 public:
  virtual ~SimulationSink() = default;
  virtual absl::Status OnLaserScan(const SimulatedLaserScan& scan) = 0;
  virtual absl::Status OnImu(const ImuData& imu) = 0;
  virtual absl::Status OnThermalImage(const ThermalImage& image,
                                      const CameraCalibration& calibration) = 0;
  // The true pose of the laser frame in the world.
  virtual absl::Status OnGroundTruth(
      common::Time time, const common::Rigid3d& world_from_laser) = 0;
};

// A true surface temperature sample on a wall or column face.
struct WallTruthPoint {
  Eigen::Vector3f position;
  float temperature;  // degrees Celsius
  float age_hours;    // of its concrete (TemperatureField::AgeHours)
};

struct SimulationCounts {
  int64_t laser_scans = 0;
  int64_t imu_readings = 0;
  int64_t thermal_images = 0;
  int64_t ground_truth_poses = 0;
};

// A whole simulated run of one scenario: site, trajectory and sensor models,
// deterministic for a seed (each sensor draws from its own std::mt19937_64
// seeded from the seed and the sensor's name, so one sensor's draws never shift
// another's).
class Simulator {
 public:
  // Ray casting runs on 'num_threads' worker threads (0: on the calling
  // thread); the data do not depend on the number.
  static absl::StatusOr<std::unique_ptr<Simulator>> Create(
      const proto::SimulationOptions& options, uint64_t seed,
      int num_threads = 0);

  // Generates every message of the run and hands it to 'sink'.
  absl::Status Run(SimulationSink* sink);

  // Start of the run: start_time_unix_s + hours_since_pour hours.
  common::Time start_time() const { return start_time_; }
  double duration() const { return options_.duration_s(); }
  common::Rigid3d WorldFromLaser(common::Time time) const;
  const SimulationCounts& counts() const { return counts_; }

  // Wall and column faces that at least min_pixels_for_seen_face pixels of the
  // run's thermal images looked at (after Run()).
  std::vector<FaceId> SeenConcreteFaces() const;
  // True temperatures on a grid of 'spacing' over each face, skipping parts
  // hidden inside other solids, below the floor or above the ceiling.
  std::vector<WallTruthPoint> SampleFaces(const std::vector<FaceId>& faces,
                                          double spacing) const;

  const proto::SimulationOptions& options() const { return options_; }
  const Scene& scene() const { return *scene_; }
  const TemperatureField& temperature_field() const { return *field_; }
  const Trajectory& trajectory() const { return *trajectory_; }
  const LaserModel& laser() const { return *laser_; }
  const ImuModel& imu() const { return *imu_; }
  const ThermalCameraModel& camera() const { return *camera_; }

 private:
  Simulator(const proto::SimulationOptions& options, uint64_t seed,
            int num_threads);

  proto::SimulationOptions options_;
  uint64_t seed_;
  common::Time start_time_;
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<TemperatureField> field_;
  std::unique_ptr<Trajectory> trajectory_;
  std::unique_ptr<LaserModel> laser_;
  std::unique_ptr<ImuModel> imu_;
  std::unique_ptr<ThermalCameraModel> camera_;
  std::unique_ptr<common::ThreadPool> pool_;
  std::mt19937_64 laser_random_;
  std::mt19937_64 imu_random_;
  std::mt19937_64 camera_random_;
  // Pixel counts per face (box * 6 + face).
  std::map<int64_t, int64_t> face_pixels_;
  SimulationCounts counts_;
};

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_SIMULATION_SIMULATOR_H_
