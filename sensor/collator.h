#ifndef THERMAL_SLAM_SENSOR_COLLATOR_H_
#define THERMAL_SLAM_SENSOR_COLLATOR_H_

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/time.h"
#include "proto/collator_options.pb.h"
#include "sensor/sensor_message.h"

namespace thermal_slam {
namespace sensor {

// Merges the message streams of several sensors into one stream ordered by
// time, with bounded buffering (the idea of Cartographer's OrderedMultiQueue).
//
// Each sensor's messages are queued. The oldest queued message is dispatched
// when
//  - every expected sensor has a message queued or its newest message is at
//    or after the oldest's stamp (then nothing older can come from any of
//    them, since each sensor's own messages arrive in order), or
//  - some sensor's queue holds more than max_queue_size messages, or
//  - the newest message added is more than max_lag_seconds newer than it,
// so one silent or slow sensor can neither stall the stream nor make the queues
// grow without bound. A message older than one already dispatched is dropped
// and counted (the stream is never reordered silently), as is a message older
// than the previous one of its own sensor. Sensors that are not expected are
// merged in the same way but never waited for.
//
// Messages of different sensors with equal stamps go out in a fixed order,
// whatever order they arrived in (so a ROS 1 bag, an MCAP file and a live
// stream of one recording give the same stream): IMU, odometry, laser scans,
// camera calibrations, thermal images, and by sensor id within a kind. Motion
// measured at t is then known when the scan of t is matched, and the node of t
// exists when the image of t arrives. One sensor's messages keep their order.
//
// Not thread-safe; the callback must not call back into the collator.
class Collator {
 public:
  using Callback = std::function<void(SensorMessage)>;

  struct SensorCounts {
    int64_t added = 0;       // messages accepted into the queue
    int64_t dispatched = 0;  // messages handed to the callback
    // Dropped: older than a message already dispatched (of any sensor).
    int64_t dropped_older_than_dispatched = 0;
    // Dropped: older than the previous message of the same sensor.
    int64_t dropped_out_of_order = 0;
    // Dispatched while this sensor was expected and had not caught up
    // (nothing queued, and its newest message older than the dispatched).
    int64_t dispatched_without_waiting = 0;
  };

  // InvalidArgument for options out of range (naming the key).
  static absl::StatusOr<std::unique_ptr<Collator>> Create(
      const proto::CollatorOptions& options,
      const std::vector<std::string>& expected_sensor_ids, Callback callback);

  // Queues 'message' and dispatches what may be dispatched.
  void AddMessage(SensorMessage message);

  // Dispatches everything queued, in time order (at the end of the input).
  void Flush();

  // Per sensor id (every sensor that was expected or sent something).
  const std::map<std::string, SensorCounts>& counts() const { return counts_; }
  // Messages queued now, over all sensors.
  int64_t queued() const { return queued_; }
  // The stamp of the last dispatched message.
  std::optional<common::Time> last_dispatched_time() const {
    return last_dispatched_;
  }

 private:
  struct Entry {
    common::Time time;
    int kind_rank;  // breaks ties of equal stamps, see the class comment
    SensorMessage message;
  };
  struct Queue {
    bool expected = false;
    std::optional<common::Time> newest;  // of the messages added
    std::deque<Entry> entries;
  };

  Collator(const proto::CollatorOptions& options,
           const std::vector<std::string>& expected_sensor_ids,
           Callback callback);
  // Dispatches the oldest queued message while 'force' or the rules allow it.
  void Dispatch(bool force);

  const size_t max_queue_size_;
  const common::Duration max_lag_;
  const Callback callback_;
  std::map<std::string, Queue> queues_;
  std::map<std::string, SensorCounts> counts_;
  std::optional<common::Time> last_dispatched_;
  std::optional<common::Time> newest_added_;
  int64_t queued_ = 0;
};

}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_COLLATOR_H_
