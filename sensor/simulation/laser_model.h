#ifndef THERMAL_SLAM_SENSOR_SIMULATION_LASER_MODEL_H_
#define THERMAL_SLAM_SENSOR_SIMULATION_LASER_MODEL_H_

#include <random>
#include <string>
#include <vector>

#include "common/thread_pool.h"
#include "common/time.h"
#include "proto/simulation_options.pb.h"
#include "sensor/laser_scan.h"
#include "sensor/simulation/scene.h"
#include "sensor/simulation/trajectory.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {

// A scan as a ROS sensor_msgs/LaserScan carries it: evenly spaced beams, every
// beam present. ranges[i] is NaN for a dropout, +inf for no return within
// range_max and -inf for a return closer than range_min (REP 117).
struct SimulatedLaserScan {
  common::Time time;  // time of the first beam
  std::string frame_id;
  float angle_min = 0.f;
  float angle_max = 0.f;
  float angle_increment = 0.f;
  float time_increment = 0.f;  // seconds between beams
  float scan_time = 0.f;       // seconds between scans
  float range_min = 0.f;
  float range_max = 0.f;
  std::vector<float> ranges;
};

// The valid beams (finite, inside [range_min, range_max]) as a
// sensor::LaserScan.
LaserScan ToLaserScan(const SimulatedLaserScan& scan);

// A rotating 2D scanner: beam i is measured time_increment * i after the first,
// from the pose the robot has at that moment, along the (tilted) laser plane.
class LaserModel {
 public:
  LaserModel(const proto::SimLaserOptions& options, const Scene* scene,
             const Trajectory* trajectory);

  // The scan whose first beam is measured at 'time' = 'run_start' + 'elapsed'
  // seconds; draws noise from 'random'. Beams are cast on 'pool' (inline when
  // null); the scan does not depend on it.
  SimulatedLaserScan Scan(common::Time run_start, double elapsed,
                          std::mt19937_64* random,
                          common::ThreadPool* pool = nullptr) const;

  double time_increment() const { return time_increment_; }

 private:
  const proto::SimLaserOptions& options_;
  const Scene* scene_;
  const Trajectory* trajectory_;
  double angle_increment_;
  double time_increment_;
};

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_SIMULATION_LASER_MODEL_H_
