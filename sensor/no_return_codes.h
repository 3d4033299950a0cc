#ifndef THERMAL_SLAM_SENSOR_NO_RETURN_CODES_H_
#define THERMAL_SLAM_SENSOR_NO_RETURN_CODES_H_

#include "proto/sensor_options.pb.h"

namespace thermal_slam {
namespace sensor {

// True when 'range' is within laser.no_return_code_tolerance() of one of
// laser.no_return_codes(): the scanner's way of saying "no distance" (see the
// proto), which a source drops like a NaN.
bool IsNoReturnCode(const proto::LaserOptions& laser, float range);

}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_NO_RETURN_CODES_H_
