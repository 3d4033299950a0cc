#include "io/carmen_line_clock.h"

#include "glog/logging.h"

namespace thermal_slam {
namespace io {

CarmenLineClock::CarmenLineClock(const common::Duration step,
                                 const common::Duration max_jump)
    : step_(step.count()), max_jump_(max_jump.count()) {
  CHECK_GT(step_, 0);
  CHECK_GT(max_jump_, 0);
}

void CarmenLineClock::StartFile() {
  anchor_raw_.reset();
  file_has_stamps_ = false;
}

common::Time CarmenLineClock::Stamp(
    const std::optional<int64_t> raw_nanoseconds, bool* const trusted) {
  const bool usable = raw_nanoseconds.has_value() && *raw_nanoseconds >= 0;
  const int64_t next = previous_.has_value() ? *previous_ + step_ : 0;
  int64_t time = next;
  *trusted = false;
  if (usable) {
    const int64_t raw = *raw_nanoseconds;
    if (!anchor_raw_.has_value()) {
      // First usable stamp of a file. After substitute stamps of this file it
      // must also be a plausible step from them.
      if (!previous_.has_value() ||
          (raw > *previous_ &&
           (!file_has_stamps_ || raw - *previous_ <= max_jump_))) {
        time = raw;
        *trusted = true;
      }
      anchor_raw_ = raw;
      anchor_time_ = time;
    } else if (raw > *anchor_raw_) {
      const int64_t delta = raw - *anchor_raw_;
      if (delta <= max_jump_) {
        time = anchor_time_ + delta;
        if (previous_.has_value() && time <= *previous_) time = next;
        *trusted = true;
      }
      anchor_raw_ = raw;
      anchor_time_ = time;
    }
  }
  previous_ = time;
  file_has_stamps_ = true;
  return common::FromNanoseconds(time);
}

}  // namespace io
}  // namespace thermal_slam
