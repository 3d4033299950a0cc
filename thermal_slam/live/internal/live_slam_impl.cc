#include "thermal_slam/live/internal/live_slam_impl.h"

#include <filesystem>
#include <utility>

#include "absl/strings/str_cat.h"
#include "mapping/map_frame.h"
#include "thermal_slam/app/options_validation.h"
#include "thermal_slam/live/internal/session_outputs.h"
#include "thermal_slam/state/state_builder.h"
#include "thermal_slam/state/state_file.h"

namespace thermal_slam {
namespace live {
namespace {

double SecondsSince(const std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

absl::StatusOr<std::unique_ptr<LiveSlam>> LiveSlamImpl::Create(
    const proto::ThermalSlamOptions& options, LiveSlamOptions live_options) {
  // Before anything is built: a bad value is an error naming its key.
  if (absl::Status status = app::ValidateThermalSlamOptions(options);
      !status.ok()) {
    return status;
  }
  std::unique_ptr<LiveSlamImpl> slam(
      new LiveSlamImpl(options, std::move(live_options)));
  if (absl::Status status = slam->Start(); !status.ok()) return status;
  return std::unique_ptr<LiveSlam>(std::move(slam));
}

LiveSlamImpl::LiveSlamImpl(const proto::ThermalSlamOptions& options,
                           LiveSlamOptions live_options)
    : options_(options),
      live_options_(std::move(live_options)),
      checker_(options.sensors()) {}

absl::Status LiveSlamImpl::Start() {
  proto::CollatorOptions collator_options;
  collator_options.set_max_queue_size(live_options_.max_queue_size);
  collator_options.set_max_lag_seconds(live_options_.max_lag_seconds);
  // Local SLAM's sensors are waited for; the camera is not.
  const proto::SensorSetupOptions& sensors = options_.sensors();
  std::vector<std::string> expected;
  for (const std::string& topic :
       {sensors.laser().topic(), sensors.imu().topic(),
        sensors.odometry().topic()}) {
    if (!topic.empty()) expected.push_back(topic);
  }
  absl::StatusOr<std::unique_ptr<sensor::Collator>> collator =
      sensor::Collator::Create(collator_options, expected,
                               [this](sensor::SensorMessage message) {
                                 Dispatch(std::move(message));
                               });
  if (!collator.ok()) return collator.status();
  collator_ = std::move(*collator);

  if (options_.thermal().enabled()) {
    absl::StatusOr<std::unique_ptr<thermal::ThermalPlugin>> plugin =
        thermal::ThermalPlugin::Create(options_);
    if (!plugin.ok()) return plugin.status();
    thermal_plugin_ = std::move(*plugin);
  }
  map_builder_ = std::make_unique<mapping::MapBuilder>(options_);
  if (!live_options_.load_state.empty()) {
    const auto load_start = Clock::now();
    absl::StatusOr<state::SavedState> read =
        state::ReadStateFile(live_options_.load_state);
    if (!read.ok()) return read.status();
    absl::Status status =
        state::LoadIntoMapBuilder(*read, /*freeze=*/true, map_builder_.get());
    if (!status.ok()) {
      return absl::InvalidArgumentError(absl::StrCat(
          live_options_.load_state, ": cannot load: ", status.message()));
    }
    loaded_clouds_ = std::move(read->thermal_clouds);
    loaded_site_name_ = read->session.site_name();
    state_load_seconds_ = SecondsSince(load_start);
  } else if (live_options_.localize_only) {
    return absl::InvalidArgumentError(
        "--localize_only needs a map to localise in (--load_state=FILE)");
  }
  if (thermal_plugin_ != nullptr) {
    map_builder_->AddObserver(thermal_plugin_.get());
    map_builder_->pose_graph()->AddResidualProvider(thermal_plugin_.get());
    if (options_.thermal().odometry().enabled()) {
      map_builder_->SetLocalPoseRefiner(thermal_plugin_.get());
    }
  }
  trajectory_id_ = map_builder_->AddTrajectoryBuilder(
      options_.sensors(),
      [this](const int trajectory_id,
             const mapping::LocalTrajectoryBuilder2D::MatchingResult& result,
             const std::optional<mapping::NodeId> node_id) {
        OnMatchedScan(trajectory_id, result, node_id);
      },
      live_options_.localize_only);
  start_ = Clock::now();
  return absl::OkStatus();
}

absl::Status LiveSlamImpl::Push(sensor::SensorMessage message) {
  const Clock::time_point pushed = Clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) {
    ++num_rejected_;
    return absl::FailedPreconditionError(
        "LiveSlam::Push after Finish: the session is over");
  }
  absl::Status status = checker_.Check(message);
  const common::Time time = sensor::GetTime(message);
  if (status.ok()) {
    const std::optional<common::Time> processed =
        collator_->last_dispatched_time();
    const auto previous = last_time_.find(message.sensor_id);
    if (processed.has_value() && time < *processed) {
      status = absl::OutOfRangeError(absl::StrCat(
          "message on '", message.sensor_id, "' at ", common::ToString(time),
          " is ", common::ToSeconds(*processed - time),
          " s older than a message already processed (",
          common::ToString(*processed),
          "): it arrived later than the collator waits (max_lag_seconds ",
          live_options_.max_lag_seconds, "); dropped"));
    } else if (previous != last_time_.end() && time < previous->second) {
      status = absl::OutOfRangeError(absl::StrCat(
          "message on '", message.sensor_id, "' at ", common::ToString(time),
          " is older than the previous message of that sensor (",
          common::ToString(previous->second),
          "): each sensor's messages must arrive in order; dropped"));
    }
  }
  if (!status.ok()) {
    ++num_rejected_;
    return status;
  }
  ++num_messages_;
  if (!first_time_.has_value()) first_time_ = time;
  newest_time_ = std::max(newest_time_, time);
  last_time_[message.sensor_id] = time;
  if (message.sensor_id == options_.sensors().laser().topic()) {
    scan_push_times_.push_back(pushed);
  }
  collator_->AddMessage(std::move(message));
  return absl::OkStatus();
}

void LiveSlamImpl::Dispatch(sensor::SensorMessage message) {
  const bool scan = message.sensor_id == options_.sensors().laser().topic();
  if (scan) {
    dispatched_scan_push_time_ = scan_push_times_.front();
    scan_push_times_.pop_front();
  }
  map_builder_->AddSensorData(trajectory_id_, message);
  if (scan) dispatched_scan_push_time_.reset();
}

void LiveSlamImpl::OnMatchedScan(
    const int trajectory_id,
    const mapping::LocalTrajectoryBuilder2D::MatchingResult& result,
    const std::optional<mapping::NodeId> node_id) {
  if (!live_options_.pose_callback) return;
  LivePose pose;
  pose.trajectory_id = trajectory_id;
  pose.time = result.time;
  pose.local_pose = common::Rigid3d::FromRigid2(result.local_pose);
  pose.global_pose = mapping::LaserPlaneToMapFrame(
      map_builder_->pose_graph()->GetLocalToGlobalTransform(trajectory_id) *
          pose.local_pose,
      options_.sensors());
  pose.node_id = node_id;
  if (dispatched_scan_push_time_.has_value()) {
    pose.latency_s = SecondsSince(*dispatched_scan_push_time_);
  }
  live_options_.pose_callback(pose);
}

int64_t LiveSlamImpl::num_queued() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return collator_->queued();
}

proto::SessionMetadata LiveSlamImpl::MakeSession() const {
  proto::SessionMetadata session;
  std::string site_name = live_options_.site_name;
  if (site_name.empty()) site_name = loaded_site_name_;
  if (site_name.empty() && !live_options_.inputs.empty()) {
    site_name = std::filesystem::path(live_options_.inputs.front()).stem();
  }
  session.set_site_name(site_name);
  if (first_time_.has_value()) {
    session.set_start_time_ns(common::ToNanoseconds(*first_time_));
    session.set_end_time_ns(common::ToNanoseconds(newest_time_));
  }
  if (live_options_.hours_since_pour.has_value()) {
    session.set_hours_since_pour(*live_options_.hours_since_pour);
  }
  session.set_robot_name(options_.robot_name());
  *session.mutable_sensors() = options_.sensors();
  for (const std::string& input : live_options_.inputs) {
    session.add_inputs(input);
  }
  return session;
}

absl::StatusOr<SessionResult> LiveSlamImpl::Finish(
    const std::string& output_dir) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) {
    return absl::FailedPreconditionError("LiveSlam::Finish called twice");
  }
  finished_ = true;
  std::error_code error;
  std::filesystem::create_directories(output_dir, error);
  if (error) {
    return absl::UnavailableError(absl::StrCat(
        "cannot create output folder ", output_dir, ": ", error.message()));
  }
  collator_->Flush();
  map_builder_->FinishTrajectory(trajectory_id_);
  if (thermal_plugin_ != nullptr) thermal_plugin_->Flush();
  map_builder_->RunFinalOptimization();
  SessionResult result;
  result.wall_time_s = SecondsSince(start_);
  if (first_time_.has_value()) {
    result.data_duration_s = common::ToSeconds(newest_time_ - *first_time_);
  }
  result.num_messages = num_messages_;
  result.num_rejected_messages = num_rejected_;
  result.state_load_seconds = state_load_seconds_;
  absl::Status status = WriteSessionOutputs(
      options_, MakeSession(), trajectory_id_, loaded_clouds_,
      std::move(map_builder_), thermal_plugin_.get(), output_dir,
      live_options_.reference_temperatures.has_value()
          ? &*live_options_.reference_temperatures
          : nullptr,
      live_options_.reference_fit, &result);
  if (!status.ok()) return status;
  return result;
}

}  // namespace live

absl::StatusOr<std::unique_ptr<LiveSlam>> LiveSlam::Create(
    const proto::ThermalSlamOptions& options, LiveSlamOptions live_options) {
  return live::LiveSlamImpl::Create(options, std::move(live_options));
}

}  // namespace thermal_slam
