#include "common/time.h"

#include <cmath>

#include "absl/strings/str_format.h"
#include "glog/logging.h"

namespace thermal_slam {
namespace common {

Duration FromSeconds(const double seconds) {
  return Duration(static_cast<int64_t>(std::llround(seconds * 1e9)));
}

double ToSeconds(const Duration duration) {
  return static_cast<double>(duration.count()) * 1e-9;
}

double ToSeconds(const Time time) { return ToSeconds(time.time_since_epoch()); }

Time TimeFromSeconds(const double seconds_since_epoch) {
  return Time(FromSeconds(seconds_since_epoch));
}

Time FromRos(const uint32_t sec, const uint32_t nsec) {
  return Time(Duration(static_cast<int64_t>(sec) * 1000000000 +
                       static_cast<int64_t>(nsec)));
}

void ToRos(const Time time, uint32_t* sec, uint32_t* nsec) {
  const int64_t ns = time.time_since_epoch().count();
  CHECK_GE(ns, 0) << "ROS time cannot represent times before 1970";
  *sec = static_cast<uint32_t>(ns / 1000000000);
  *nsec = static_cast<uint32_t>(ns % 1000000000);
}

int64_t ToNanoseconds(const Time time) {
  return time.time_since_epoch().count();
}

Time FromNanoseconds(const int64_t nanoseconds_since_epoch) {
  return Time(Duration(nanoseconds_since_epoch));
}

std::string ToString(const Time time) {
  const int64_t ns = time.time_since_epoch().count();
  const int64_t sec =
      ns >= 0 ? ns / 1000000000 : -((-ns + 999999999) / 1000000000);
  const int64_t rem = ns - sec * 1000000000;
  return absl::StrFormat("%d.%09d", sec, rem);
}

std::ostream& operator<<(std::ostream& os, const Time time) {
  return os << ToString(time);
}

std::ostream& operator<<(std::ostream& os, const Duration duration) {
  return os << ToSeconds(duration) << " s";
}

}  // namespace common
}  // namespace thermal_slam
