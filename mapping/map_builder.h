#ifndef THERMAL_SLAM_MAPPING_MAP_BUILDER_H_
#define THERMAL_SLAM_MAPPING_MAP_BUILDER_H_

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/rigid_transform.h"
#include "common/thread_pool.h"
#include "common/time.h"
#include "mapping/id.h"
#include "mapping/local_pose_refiner.h"
#include "mapping/local_trajectory_builder_2d.h"
#include "mapping/pose_graph_2d.h"
#include "mapping/pose_graph_state.h"
#include "proto/thermal_slam_options.pb.h"
#include "sensor/sensor_message.h"

namespace thermal_slam {
namespace mapping {

// Plugins (the thermal plugin) observe the data flow through this interface.
class MapBuilderObserver {
 public:
  virtual ~MapBuilderObserver() = default;
  // Every sensor message of a trajectory, in the order it was added, before
  // SLAM uses it (thermal images and camera calibrations reach plugins this
  // way).
  virtual void OnSensorData(int trajectory_id,
                            const sensor::SensorMessage& message) {
    (void)trajectory_id;
    (void)message;
  }
  // A scan became a trajectory node.
  virtual void OnNode(const NodeId& node_id, const TrajectoryNode::Data& data) {
    (void)node_id;
    (void)data;
  }
};

// The one class a host program uses: local SLAM per trajectory feeding one
// global pose graph. Create from options, add trajectories, push sensor data,
// run the final optimisation, read the results.
class MapBuilder {
 public:
  // Called for every matched scan (nodes and scans the motion filter dropped);
  // 'node_id' is set when the scan became a node.
  using LocalSlamResultCallback = std::function<void(
      int trajectory_id, const LocalTrajectoryBuilder2D::MatchingResult& result,
      std::optional<NodeId> node_id)>;

  // Every matched scan of a trajectory (what trajectory.tum is made of).
  struct ScanPose {
    common::Time time;
    common::Rigid3d local_pose;
    std::optional<int> node_index;  // set when the scan became a node
  };

  // Validates 'options' (ValidateMapBuilderOptions in
  // mapping/options_validation.h: an InvalidArgument error naming the Lua key
  // path, the value and what is allowed) before constructing anything.
  // Integrators should create map builders this way.
  static absl::StatusOr<std::unique_ptr<MapBuilder>> Create(
      const proto::ThermalSlamOptions& options);

  // 'options' must be valid (see Create): invalid ones may CHECK-fail.
  explicit MapBuilder(const proto::ThermalSlamOptions& options);
  ~MapBuilder();

  MapBuilder(const MapBuilder&) = delete;
  MapBuilder& operator=(const MapBuilder&) = delete;

  // Starts a trajectory whose sensors are described by 'sensors' (topics map
  // sensor ids to laser, IMU and odometry). Returns its id (one more than
  // the largest id so far, loaded trajectories included). A
  // 'localization_only' trajectory is mapped as any other (local SLAM needs
  // its submaps) but SaveState leaves out its submaps and the constraints to
  // them: the saved map stays the old one, with the new trajectory's nodes
  // and poses localised in it.
  int AddTrajectoryBuilder(const proto::SensorSetupOptions& sensors,
                           LocalSlamResultCallback callback,
                           bool localization_only = false);

  // Restores a saved pose graph (before any AddTrajectoryBuilder): its
  // trajectories become finished trajectories of this map builder (frozen if
  // 'freeze' or marked frozen) with their sensor setups and scan poses. Errors
  // name the record that is wrong. The global poses are taken as SaveState
  // gives them (map frame); the pose graph keeps their x, y and yaw only, in
  // the laser plane.
  absl::Status LoadState(const PoseGraphState& state, bool freeze);

  // The pose graph after RunFinalOptimization, every trajectory with its
  // sensors and scan poses. Node and submap global poses are in the map frame
  // (mapping/map_frame.h: the floor at z = 0, each trajectory's laser at z =
  // its sensors.laser_height_above_floor), not in the laser plane of
  // pose_graph(); local poses stay in the trajectory's local frame. Records of
  // loaded submaps and nodes whose poses did not change are returned exactly
  // as loaded, so loading and saving gives the same records.
  PoseGraphState SaveState() const;

  // The matched scans of a trajectory so far (empty for an unknown id).
  std::vector<ScanPose> scan_poses(int trajectory_id) const;

  // Routes one message by its sensor id (the topics in the trajectory's sensor
  // setup); messages of other sensors only reach the observers.
  void AddSensorData(int trajectory_id, const sensor::SensorMessage& message);

  // No more data for this trajectory.
  void FinishTrajectory(int trajectory_id);

  // Waits for background work and optimises the whole graph.
  void RunFinalOptimization();

  // Plugins; not owned, must outlive the map builder.
  void AddObserver(MapBuilderObserver* observer);
  // Fixes every trajectory's prediction-only scans where it can (null: none);
  // not owned, must outlive the map builder.
  void SetLocalPoseRefiner(LocalPoseRefiner* refiner);

  // Global SLAM; its global poses are planar, in the laser plane (z = 0 at
  // the laser): LaserPlaneToMapFrame (mapping/map_frame.h) gives the map
  // frame's.
  PoseGraph2D* pose_graph() { return pose_graph_.get(); }
  const PoseGraph2D* pose_graph() const { return pose_graph_.get(); }
  const LocalTrajectoryBuilder2D* local_trajectory_builder(
      int trajectory_id) const;
  const proto::ThermalSlamOptions& options() const { return options_; }
  int num_trajectories() const {
    return static_cast<int>(trajectories_.size());
  }

 private:
  struct Trajectory {
    proto::SensorSetupOptions sensors;
    std::unique_ptr<LocalTrajectoryBuilder2D> builder;
    LocalSlamResultCallback callback;
    bool finished = false;
    bool localization_only = false;
    std::vector<ScanPose> scans;
  };

  void AddLaserScan(int trajectory_id, Trajectory* trajectory,
                    const sensor::LaserScan& scan);

  const proto::ThermalSlamOptions options_;
  std::unique_ptr<common::ThreadPool> thread_pool_;
  std::unique_ptr<PoseGraph2D> pose_graph_;
  std::map<int, Trajectory> trajectories_;
  std::vector<MapBuilderObserver*> observers_;
  LocalPoseRefiner* pose_refiner_ = nullptr;
  // Poses of loaded nodes and submaps as they were in the file.
  std::map<NodeId, proto::Rigid3d> loaded_node_poses_;
  std::map<SubmapId, proto::Rigid3d> loaded_submap_poses_;
};

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_MAP_BUILDER_H_
