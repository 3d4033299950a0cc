#ifndef THERMAL_SLAM_COMMON_TIME_H_
#define THERMAL_SLAM_COMMON_TIME_H_

#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace thermal_slam {
namespace common {

// The clock of every timestamp in ThermalSLAM: a signed 64-bit count of
// nanoseconds since the Unix epoch 1970-01-01T00:00:00Z, which is also the
// epoch of ROS time. Simulated data uses the same epoch (its scenario gives the
// start time).
struct UnixClock {
  using rep = int64_t;
  using period = std::nano;
  using duration = std::chrono::duration<rep, period>;
  using time_point = std::chrono::time_point<UnixClock>;
  static constexpr bool is_steady = false;
};

using Duration = UnixClock::duration;
using Time = UnixClock::time_point;

// Conversions to and from seconds (double).
Duration FromSeconds(double seconds);
double ToSeconds(Duration duration);
double ToSeconds(Time time);  // seconds since the epoch
Time TimeFromSeconds(double seconds_since_epoch);

// ROS time: (sec, nsec) since the Unix epoch.
Time FromRos(uint32_t sec, uint32_t nsec);
void ToRos(Time time, uint32_t* sec, uint32_t* nsec);

// Nanoseconds since the epoch, for serialization.
int64_t ToNanoseconds(Time time);
Time FromNanoseconds(int64_t nanoseconds_since_epoch);

// "1699999999.123456789" (seconds since the epoch, nanosecond precision).
std::string ToString(Time time);

std::ostream& operator<<(std::ostream& os, Time time);
std::ostream& operator<<(std::ostream& os, Duration duration);

}  // namespace common
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_COMMON_TIME_H_
