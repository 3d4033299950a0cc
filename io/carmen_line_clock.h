#ifndef THERMAL_SLAM_IO_CARMEN_LINE_CLOCK_H_
#define THERMAL_SLAM_IO_CARMEN_LINE_CLOCK_H_

#include <cstdint>
#include <optional>

#include "common/time.h"

namespace thermal_slam {
namespace io {

// Stamps for messages delivered in line order
// (CarmenSourceOptions.order_by_line), strictly increasing even where the log's
// stamps are coarse, repeated, going backwards or garbage (as in several Radish
// logs).
//
// The clock keeps an anchor: the raw stamp last trusted in the current file and
// the time it was given. A raw stamp r is trusted if it is present, r >= 0,
// r > anchor and r - anchor <= max_jump; it is then given anchor_time + (r -
// anchor), i.e. the log's own time differences are kept to the nanosecond (if
// that is not after the previous stamp, previous + step), and becomes the
// anchor. Every other stamp is replaced by previous + step: equal stamps are
// spread 'step' apart, stamps going backwards do not move the clock back. A
// forward jump larger than max_jump also gets previous + step but becomes the
// new anchor, so a coarse clock that ticks rarely (1e4 s) restarts there
// instead of jumping. The first message of a file keeps its raw stamp if it is
// after every stamp given so far (so a log split into several files keeps its
// clock); otherwise it gets previous + step (0 for the very first message if
// its stamp is unusable). The first usable stamp after unusable ones of the
// same file is kept only if it is also at most max_jump after them (the
// infinite-corridor log: four negative stamps, then 4294967295 s).
class CarmenLineClock {
 public:
  CarmenLineClock(common::Duration step, common::Duration max_jump);

  // The next file begins: its stamps are compared with each other only.
  void StartFile();

  // The stamp for the next message with raw stamp 'raw_nanoseconds' (nullopt if
  // the raw stamp did not fit into 64 bits). 'trusted' tells whether the raw
  // stamp was kept (up to the file's offset).
  common::Time Stamp(std::optional<int64_t> raw_nanoseconds, bool* trusted);

 private:
  const int64_t step_;
  const int64_t max_jump_;
  std::optional<int64_t> previous_;    // last stamp given
  std::optional<int64_t> anchor_raw_;  // last trusted raw stamp in this file
  int64_t anchor_time_ = 0;            // the stamp it was given
  bool file_has_stamps_ = false;       // a stamp given since StartFile()
};

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_CARMEN_LINE_CLOCK_H_
