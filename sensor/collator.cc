#include "sensor/collator.h"

#include <utility>
#include <variant>

#include "absl/strings/str_cat.h"

namespace thermal_slam {
namespace sensor {
namespace {

// The dispatch order of equal stamps by kind of data (see collator.h).
int KindRank(const SensorData& data) {
  struct Rank {
    int operator()(const ImuData&) const { return 0; }
    int operator()(const OdometryData&) const { return 1; }
    int operator()(const LaserScan&) const { return 2; }
    int operator()(const CameraCalibration&) const { return 3; }
    int operator()(const ThermalImage&) const { return 4; }
  };
  return std::visit(Rank{}, data);
}

}  // namespace

absl::StatusOr<std::unique_ptr<Collator>> Collator::Create(
    const proto::CollatorOptions& options,
    const std::vector<std::string>& expected_sensor_ids, Callback callback) {
  if (options.max_queue_size() < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("collator.max_queue_size is ", options.max_queue_size(),
                     ", expected at least 1"));
  }
  if (!(options.max_lag_seconds() > 0.)) {
    return absl::InvalidArgumentError(
        absl::StrCat("collator.max_lag_seconds is ", options.max_lag_seconds(),
                     ", expected a positive number"));
  }
  if (!callback) {
    return absl::InvalidArgumentError("the collator needs a callback");
  }
  return std::unique_ptr<Collator>(
      new Collator(options, expected_sensor_ids, std::move(callback)));
}

Collator::Collator(const proto::CollatorOptions& options,
                   const std::vector<std::string>& expected_sensor_ids,
                   Callback callback)
    : max_queue_size_(static_cast<size_t>(options.max_queue_size())),
      max_lag_(common::FromSeconds(options.max_lag_seconds())),
      callback_(std::move(callback)) {
  for (const std::string& id : expected_sensor_ids) {
    queues_[id].expected = true;
    counts_[id];
  }
}

void Collator::AddMessage(SensorMessage message) {
  const common::Time time = GetTime(message);
  Queue& queue = queues_[message.sensor_id];
  SensorCounts& counts = counts_[message.sensor_id];
  if (last_dispatched_.has_value() && time < *last_dispatched_) {
    ++counts.dropped_older_than_dispatched;
    return;
  }
  if (!queue.entries.empty() && time < queue.entries.back().time) {
    ++counts.dropped_out_of_order;
    return;
  }
  ++counts.added;
  queue.newest = time;
  if (!newest_added_.has_value() || time > *newest_added_) newest_added_ = time;
  const int kind_rank = KindRank(message.data);
  queue.entries.push_back(Entry{time, kind_rank, std::move(message)});
  ++queued_;
  Dispatch(/*force=*/false);
}

void Collator::Flush() { Dispatch(/*force=*/true); }

void Collator::Dispatch(const bool force) {
  while (queued_ > 0) {
    Queue* oldest = nullptr;
    bool overflow = false;
    for (auto& [id, queue] : queues_) {
      if (queue.entries.empty()) continue;
      if (queue.entries.size() > max_queue_size_) overflow = true;
      const Entry& head = queue.entries.front();
      if (oldest == nullptr) {
        oldest = &queue;
        continue;
      }
      // Strictly less: of equal stamps and kinds the first in the map, the
      // smallest sensor id, goes first.
      const Entry& other = oldest->entries.front();
      if (head.time < other.time ||
          (head.time == other.time && head.kind_rank < other.kind_rank)) {
        oldest = &queue;
      }
    }
    const common::Time oldest_time = oldest->entries.front().time;
    // An expected sensor with nothing queued has caught up if its newest
    // message is at or after the oldest (its next one cannot be older).
    const auto behind = [oldest_time](const Queue& queue) {
      return queue.expected && queue.entries.empty() &&
             !(queue.newest.has_value() && *queue.newest >= oldest_time);
    };
    bool all_expected_caught_up = true;
    for (const auto& [id, queue] : queues_) {
      if (behind(queue)) all_expected_caught_up = false;
    }
    const bool lagging = *newest_added_ - oldest_time > max_lag_;
    if (!(force || all_expected_caught_up || overflow || lagging)) return;
    if (!all_expected_caught_up) {
      for (const auto& [id, queue] : queues_) {
        if (behind(queue)) ++counts_[id].dispatched_without_waiting;
      }
    }
    Entry entry = std::move(oldest->entries.front());
    oldest->entries.pop_front();
    --queued_;
    last_dispatched_ = entry.time;
    ++counts_[entry.message.sensor_id].dispatched;
    callback_(std::move(entry.message));
  }
}

}  // namespace sensor
}  // namespace thermal_slam
