#ifndef THERMAL_SLAM_SENSOR_LASER_SCAN_H_
#define THERMAL_SLAM_SENSOR_LASER_SCAN_H_

#include <string>
#include <vector>

#include "common/time.h"

namespace thermal_slam {
namespace sensor {

// One beam of a planar laser scan, in the laser frame (x forward, y left, z
// up).
struct LaserBeam {
  float angle;      // radians, counter-clockwise from x
  float range;      // metres; only finite ranges inside the sensor's limits
  float intensity;  // sensor units; 0 when the sensor gives none
  float
      time_offset;  // seconds after LaserScan::time when this beam was measured
};

// A timed 2D laser scan. Sources drop invalid beams (NaN, inf, outside
// [range_min, range_max]) before building one and count them in their report.
struct LaserScan {
  common::Time time;  // time of the first beam
  std::string frame_id;
  std::vector<LaserBeam> beams;
  // Beams the scanner measured, valid or not (a ROS message's ranges.size());
  // 0: unknown, beams.size() stands in.
  int num_beams = 0;
  bool has_intensities = false;
};

// The smallest angle (rad) between two beams adjacent in 'scan.beams': the
// scanner's angular step, since the sources keep the beams in order and drop
// only invalid ones. 0 for fewer than two beams.
float BeamAngleStep(const LaserScan& scan);

}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_LASER_SCAN_H_
