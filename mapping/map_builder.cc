#include "mapping/map_builder.h"

#include <algorithm>
#include <set>

#include "absl/strings/str_cat.h"
#include "common/transform_proto.h"
#include "glog/logging.h"
#include "mapping/map_frame.h"
#include "mapping/options_validation.h"

namespace thermal_slam {
namespace mapping {

absl::StatusOr<std::unique_ptr<MapBuilder>> MapBuilder::Create(
    const proto::ThermalSlamOptions& options) {
  const absl::Status status = ValidateMapBuilderOptions(options);
  if (!status.ok()) return status;
  return std::make_unique<MapBuilder>(options);
}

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
                                     LocalSlamResultCallback callback,
                                     const bool localization_only) {
  const int trajectory_id =
      trajectories_.empty() ? 0 : trajectories_.rbegin()->first + 1;
  Trajectory& trajectory = trajectories_[trajectory_id];
  trajectory.localization_only = localization_only;
  trajectory.sensors = sensors;
  trajectory.builder = std::make_unique<LocalTrajectoryBuilder2D>(
      options_.trajectory_builder(), sensors);
  trajectory.builder->SetPoseRefiner(pose_refiner_, trajectory_id);
  trajectory.callback = std::move(callback);
  return trajectory_id;
}

void MapBuilder::AddObserver(MapBuilderObserver* observer) {
  observers_.push_back(observer);
}

void MapBuilder::SetLocalPoseRefiner(LocalPoseRefiner* const refiner) {
  pose_refiner_ = refiner;
  for (auto& [id, trajectory] : trajectories_) {
    // Loaded trajectories have no local SLAM.
    if (trajectory.builder != nullptr) {
      trajectory.builder->SetPoseRefiner(refiner, id);
    }
  }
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
  ScanPose& scan_pose = trajectory->scans.emplace_back();
  scan_pose.time = result->time;
  scan_pose.local_pose = common::Rigid3d::FromRigid2(result->local_pose);
  if (result->insertion_result != nullptr) {
    node_id = pose_graph_->AddNode(result->insertion_result->constant_data,
                                   trajectory_id,
                                   result->insertion_result->insertion_submaps);
    scan_pose.node_index = node_id->node_index;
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

std::vector<MapBuilder::ScanPose> MapBuilder::scan_poses(
    const int trajectory_id) const {
  const auto it = trajectories_.find(trajectory_id);
  return it == trajectories_.end() ? std::vector<ScanPose>() : it->second.scans;
}

absl::Status MapBuilder::LoadState(const PoseGraphState& state,
                                   const bool freeze) {
  if (!trajectories_.empty()) {
    return absl::FailedPreconditionError(
        "LoadState must come before the first trajectory is added");
  }
  // Scan poses first: they are checked before the graph changes.
  std::map<int, Trajectory> loaded;
  for (const proto::TrajectoryState& saved : state.trajectories) {
    const int id = saved.trajectory_id();
    if (id < 0 || loaded.count(id) != 0) {
      return absl::InvalidArgumentError(absl::StrCat(
          "trajectory ", id, ": negative or duplicate trajectory id"));
    }
    Trajectory& trajectory = loaded[id];
    trajectory.sensors = saved.sensors();
    trajectory.finished = true;
    const proto::ScanPosesState& scans = saved.scans();
    const int n = scans.time_ns_size();
    if (scans.local_pose_size() != 7 * n || scans.node_index_size() != n) {
      return absl::InvalidArgumentError(absl::StrCat(
          "trajectory ", id, " scans: packed arrays of ", n, " stamps, ",
          scans.local_pose_size(), " pose values and ", scans.node_index_size(),
          " node indices (expected 7 and 1 per scan)"));
    }
    for (int i = 0; i < n; ++i) {
      absl::StatusOr<common::Rigid3d> local_pose = ScanLocalPoseFromStateProto(
          scans, i, absl::StrCat("trajectory ", id, " scan ", i));
      if (!local_pose.ok()) return local_pose.status();
      ScanPose& scan = trajectory.scans.emplace_back();
      scan.time = common::FromNanoseconds(scans.time_ns(i));
      scan.local_pose = *local_pose;
      if (scans.node_index(i) >= 0) scan.node_index = scans.node_index(i);
    }
  }
  absl::Status status = RestorePoseGraphState(state, freeze, pose_graph_.get());
  if (!status.ok()) return status;
  trajectories_ = std::move(loaded);
  for (const proto::NodeState& node : state.nodes) {
    loaded_node_poses_[FromProto(node.id())] = node.global_pose();
  }
  for (const proto::SubmapState& submap : state.submaps) {
    loaded_submap_poses_[FromProto(submap.id())] = submap.global_pose();
  }
  return absl::OkStatus();
}

PoseGraphState MapBuilder::SaveState() const {
  std::vector<int> ids;
  for (const auto& [id, trajectory] : trajectories_) ids.push_back(id);
  PoseGraphState state = ExtractPoseGraphState(*pose_graph_, ids);
  // A loaded pose that the pose graph kept (it stores planar poses in the
  // laser plane: compare after the same conversion) is written back as it was
  // read, any other global pose moved into the map frame.
  const auto unchanged = [](const proto::Rigid3d& loaded,
                            const proto::Rigid3d& current) {
    const common::Rigid3d kept = common::Rigid3d::FromRigid2(
        common::Rigid3d(
            common::ToEigen(loaded.translation()),
            Eigen::Quaterniond(loaded.rotation().w(), loaded.rotation().x(),
                               loaded.rotation().y(), loaded.rotation().z()))
            .ToRigid2());
    return common::ToProto(kept).SerializeAsString() ==
           current.SerializeAsString();
  };
  const auto to_map_frame = [this](const int trajectory_id,
                                   proto::Rigid3d* pose) {
    const auto trajectory = trajectories_.find(trajectory_id);
    *pose = LaserPlaneToMapFrame(
        *pose, trajectory != trajectories_.end()
                   ? trajectory->second.sensors
                   : proto::SensorSetupOptions::default_instance());
  };
  for (proto::NodeState& node : state.nodes) {
    const auto it = loaded_node_poses_.find(FromProto(node.id()));
    if (it != loaded_node_poses_.end() &&
        unchanged(it->second, node.global_pose())) {
      *node.mutable_global_pose() = it->second;
    } else {
      to_map_frame(node.id().trajectory_id(), node.mutable_global_pose());
    }
  }
  for (proto::SubmapState& submap : state.submaps) {
    const auto it = loaded_submap_poses_.find(FromProto(submap.id()));
    if (it != loaded_submap_poses_.end() &&
        unchanged(it->second, submap.global_pose())) {
      *submap.mutable_global_pose() = it->second;
    } else {
      to_map_frame(submap.id().trajectory_id(), submap.mutable_global_pose());
    }
  }
  // Localisation-only trajectories keep their nodes, not their submaps.
  std::set<int> without_submaps;
  for (const auto& [id, trajectory] : trajectories_) {
    if (trajectory.localization_only) without_submaps.insert(id);
  }
  if (!without_submaps.empty()) {
    const auto dropped = [&without_submaps](const proto::SubmapIdProto& id) {
      return without_submaps.count(id.trajectory_id()) != 0;
    };
    state.submaps.erase(
        std::remove_if(state.submaps.begin(), state.submaps.end(),
                       [&](const proto::SubmapState& submap) {
                         return dropped(submap.id());
                       }),
        state.submaps.end());
    state.constraints.erase(
        std::remove_if(state.constraints.begin(), state.constraints.end(),
                       [&](const proto::ConstraintState& constraint) {
                         return dropped(constraint.submap_id());
                       }),
        state.constraints.end());
  }
  for (proto::TrajectoryState& saved : state.trajectories) {
    const auto it = trajectories_.find(saved.trajectory_id());
    if (it == trajectories_.end()) continue;
    *saved.mutable_sensors() = it->second.sensors;
    proto::ScanPosesState& scans = *saved.mutable_scans();
    for (const ScanPose& scan : it->second.scans) {
      scans.add_time_ns(common::ToNanoseconds(scan.time));
      const Eigen::Vector3d& t = scan.local_pose.translation();
      const Eigen::Quaterniond& q = scan.local_pose.rotation();
      for (const double v : {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()}) {
        scans.add_local_pose(v);
      }
      scans.add_node_index(scan.node_index.value_or(-1));
    }
  }
  return state;
}

}  // namespace mapping
}  // namespace thermal_slam
