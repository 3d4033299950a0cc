#include "mapping/map_builder.h"

#include "glog/logging.h"

namespace thermal_slam {
namespace mapping {

MapBuilder::MapBuilder(const proto::ThermalSlamOptions& options)
    : options_(options),
      thread_pool_(std::make_unique<common::ThreadPool>(
          options.pose_graph().num_background_threads())),
      pose_graph_(std::make_unique<PoseGraph2D>(options.pose_graph(),
                                                thread_pool_.get())) {}

MapBuilder::~MapBuilder() {
  // The pose graph's background work runs on the pool: finish it first.
  thread_pool_->WaitUntilIdle();
}

int MapBuilder::AddTrajectoryBuilder(const proto::SensorSetupOptions& sensors,
                                     LocalSlamResultCallback callback) {
  const int trajectory_id = static_cast<int>(trajectories_.size());
  Trajectory& trajectory = trajectories_[trajectory_id];
  trajectory.sensors = sensors;
  trajectory.builder = std::make_unique<LocalTrajectoryBuilder2D>(
      options_.trajectory_builder(), sensors);
  trajectory.callback = std::move(callback);
  return trajectory_id;
}

void MapBuilder::AddObserver(MapBuilderObserver* observer) {
  observers_.push_back(observer);
}

const LocalTrajectoryBuilder2D* MapBuilder::local_trajectory_builder(
    const int trajectory_id) const {
  const auto it = trajectories_.find(trajectory_id);
  return it == trajectories_.end() ? nullptr : it->second.builder.get();
}

void MapBuilder::AddSensorData(const int trajectory_id,
                               const sensor::SensorMessage& message) {
  const auto it = trajectories_.find(trajectory_id);
  CHECK(it != trajectories_.end()) << "no trajectory " << trajectory_id;
  Trajectory& trajectory = it->second;
  CHECK(!trajectory.finished)
      << "trajectory " << trajectory_id << " is finished";
  for (MapBuilderObserver* observer : observers_) {
    observer->OnSensorData(trajectory_id, message);
  }
  if (const auto* scan = std::get_if<sensor::LaserScan>(&message.data)) {
    if (message.sensor_id == trajectory.sensors.laser().topic()) {
      AddLaserScan(trajectory_id, &trajectory, *scan);
    }
  } else if (const auto* imu = std::get_if<sensor::ImuData>(&message.data)) {
    if (message.sensor_id == trajectory.sensors.imu().topic()) {
      trajectory.builder->AddImuData(*imu);
    }
  } else if (const auto* odometry =
                 std::get_if<sensor::OdometryData>(&message.data)) {
    if (message.sensor_id == trajectory.sensors.odometry().topic()) {
      trajectory.builder->AddOdometryData(*odometry);
    }
  }
}

void MapBuilder::AddLaserScan(const int trajectory_id, Trajectory* trajectory,
                              const sensor::LaserScan& scan) {
  const std::unique_ptr<LocalTrajectoryBuilder2D::MatchingResult> result =
      trajectory->builder->AddLaserScan(scan);
  if (result == nullptr) return;
  std::optional<NodeId> node_id;
  if (result->insertion_result != nullptr) {
    node_id = pose_graph_->AddNode(result->insertion_result->constant_data,
                                   trajectory_id,
                                   result->insertion_result->insertion_submaps);
    for (MapBuilderObserver* observer : observers_) {
      observer->OnNode(*node_id, *result->insertion_result->constant_data);
    }
  }
  if (trajectory->callback)
    trajectory->callback(trajectory_id, *result, node_id);
}

void MapBuilder::FinishTrajectory(const int trajectory_id) {
  const auto it = trajectories_.find(trajectory_id);
  CHECK(it != trajectories_.end()) << "no trajectory " << trajectory_id;
  it->second.finished = true;
}

void MapBuilder::RunFinalOptimization() { pose_graph_->RunFinalOptimization(); }

}  // namespace mapping
}  // namespace thermal_slam
