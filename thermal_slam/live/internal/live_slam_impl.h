#ifndef THERMAL_SLAM_THERMAL_SLAM_LIVE_INTERNAL_LIVE_SLAM_IMPL_H_
#define THERMAL_SLAM_THERMAL_SLAM_LIVE_INTERNAL_LIVE_SLAM_IMPL_H_

#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "mapping/map_builder.h"
#include "proto/state.pb.h"
#include "sensor/collator.h"
#include "thermal_slam/live/internal/message_checks.h"
#include "thermal_slam/live/live_slam.h"
#include "thermal_slam/thermal/thermal_plugin.h"

namespace thermal_slam {
namespace live {

// LiveSlam (thermal_slam/live/live_slam.h): Push checks a message
// (MessageChecker, the stamp rules of the collator) under the mutex and hands
// it to the collator, whose callback feeds the map builder on the same
// thread; the map builder's local SLAM callback turns each matched scan into
// a LivePose. Finish flushes the collator and ends the session as `run` does
// (WriteSessionOutputs).
class LiveSlamImpl : public LiveSlam {
 public:
  static absl::StatusOr<std::unique_ptr<LiveSlam>> Create(
      const proto::ThermalSlamOptions& options, LiveSlamOptions live_options);

  absl::Status Push(sensor::SensorMessage message) override;
  absl::StatusOr<SessionResult> Finish(const std::string& output_dir) override;
  int trajectory_id() const override { return trajectory_id_; }
  int64_t num_queued() const override;

 private:
  using Clock = std::chrono::steady_clock;

  LiveSlamImpl(const proto::ThermalSlamOptions& options,
               LiveSlamOptions live_options);
  // Everything of Create after construction.
  absl::Status Start();
  // The collator's callback.
  void Dispatch(sensor::SensorMessage message);
  // The map builder's local SLAM callback.
  void OnMatchedScan(
      int trajectory_id,
      const mapping::LocalTrajectoryBuilder2D::MatchingResult& result,
      std::optional<mapping::NodeId> node_id);
  proto::SessionMetadata MakeSession() const;

  const proto::ThermalSlamOptions options_;
  const LiveSlamOptions live_options_;
  mutable std::mutex mutex_;
  // Declared before the map builder: it must outlive it.
  std::unique_ptr<thermal::ThermalPlugin> thermal_plugin_;
  std::unique_ptr<mapping::MapBuilder> map_builder_;
  // Of the loaded state: kept as they were in the new state.
  std::vector<proto::ThermalCloudState> loaded_clouds_;
  std::string loaded_site_name_;
  double state_load_seconds_ = 0.;
  int trajectory_id_ = 0;
  MessageChecker checker_;
  std::unique_ptr<sensor::Collator> collator_;
  // The newest accepted stamp of each sensor.
  std::map<std::string, common::Time> last_time_;
  // When each accepted laser scan not yet dispatched was pushed, in order;
  // the one being dispatched.
  std::deque<Clock::time_point> scan_push_times_;
  std::optional<Clock::time_point> dispatched_scan_push_time_;
  std::optional<common::Time> first_time_;
  common::Time newest_time_;
  Clock::time_point start_;
  int64_t num_messages_ = 0;
  int64_t num_rejected_ = 0;
  bool finished_ = false;
};

}  // namespace live
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_LIVE_INTERNAL_LIVE_SLAM_IMPL_H_
