#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_PLUGIN_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_PLUGIN_H_

#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "common/thread_pool.h"
#include "mapping/local_pose_refiner.h"
#include "mapping/map_builder.h"
#include "mapping/pose_graph/residual_provider.h"
#include "proto/thermal_slam_options.pb.h"
#include "thermal_slam/thermal/camera_projector.h"
#include "thermal_slam/thermal/compact_thermal_cloud.h"
#include "thermal_slam/thermal/node_pose_history.h"
#include "thermal_slam/thermal/thermal_cloud.h"
#include "thermal_slam/thermal/thermal_pair_cache.h"
#include "thermal_slam/thermal/thermal_residual.h"
#include "thermal_slam/thermal/wall_texture_map.h"

namespace thermal_slam {
namespace thermal {

// The thermal plugin: observes the map builder's data flow (thermal images,
// camera calibrations, new nodes) and gives every node a thermal cloud
// (extruded wall points coloured from the thermal frame nearest in time, the
// camera placed with the local pose interpolated to that frame's stamp); as a
// residual provider it adds thermal + geometric point-pair residuals between
// overlapping nodes of one trajectory to the pose graph optimisations.
//
// Thread safety: OnSensorData/OnNode/Flush come from the thread that feeds the
// map builder; AddResiduals may come from the optimisation thread, also while
// the feeding thread goes on. A periodic optimisation uses the clouds made
// before OnNode of the node that scheduled it (ResidualProviderContext::
// scheduled_by), whenever it runs, so its result does not depend on timing.
// As a local pose refiner (thermal.odometry) it registers each new frame along
// the direction a scan left unconstrained against the walls' texture seen so
// far (thermal_odometry.h); RefineAlong/AddScan come from the feeding thread.
class ThermalPlugin : public mapping::MapBuilderObserver,
                      public mapping::PoseGraphResidualProvider,
                      public mapping::LocalPoseRefiner {
 public:
  struct Statistics {
    int num_images = 0;
    int num_images_decoded = 0;
    int num_decode_errors = 0;
    int num_nodes = 0;
    int num_nodes_without_image = 0;  // no frame within the time offset
    int num_nodes_without_calibration = 0;
    int64_t num_points = 0;
    int64_t cloud_bytes = 0;          // held by the compact clouds
    int64_t num_verbatim_points = 0;  // kept verbatim (see CompactThermalCloud)
    double cloud_seconds = 0.;        // extrusion, projection, sampling
    double residual_seconds = 0.;     // building residuals
    int num_residual_pairs = 0;       // in the last optimisation
    int num_correspondences = 0;      // in the last optimisation
    // Over all optimisations: pairs whose correspondences were searched, and
    // pairs that reused an earlier optimisation's
    // (ThermalResidualOptions.correspondence_reuse_*).
    int64_t num_pair_searches = 0;
    int64_t num_pair_reuses = 0;
    absl::Status first_error;  // first bad image / calibration
    // Thermal odometry: scans it was asked to fix, and of these the ones it
    // fixed, those with no new frame, and those whose frame had too little
    // texture along the direction (or too little overlap with the map).
    int num_odometry_requests = 0;
    int num_odometry_fixed = 0;
    int num_odometry_without_frame = 0;
    int num_odometry_flat = 0;
    int64_t num_texture_voxels = 0;  // in the wall texture maps now
    double odometry_seconds = 0.;
  };

  // InvalidArgument if the options cannot work (no image topic, bad
  // encoding, non-positive spacing or heights, bad Lua intrinsics).
  static absl::StatusOr<std::unique_ptr<ThermalPlugin>> Create(
      const proto::ThermalSlamOptions& options);

  void OnSensorData(int trajectory_id,
                    const sensor::SensorMessage& message) override;
  void OnNode(const mapping::NodeId& node_id,
              const mapping::TrajectoryNode::Data& data) override;
  void AddResiduals(const mapping::ResidualProviderContext& context,
                    ceres::Problem* problem) override;
  std::optional<double> RefineAlong(const Scan& scan,
                                    const Eigen::Vector2d& direction) override;
  void AddScan(const Scan& scan) override;

  // Colours the nodes still waiting for a later node (the end of the data);
  // call before the final optimisation.
  // Returns once every cloud is made.
  void Flush();

  // Every thermal cloud so far (node frame), decoded (sizeof(ThermalPoint)
  // bytes per point for all of them at once: prefer compact_clouds()).
  std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>> clouds() const;
  // The clouds as the plugin holds them (CompactThermalCloud::Decode() gives
  // each one's ThermalCloud).
  std::map<mapping::NodeId, std::shared_ptr<const CompactThermalCloud>>
  compact_clouds() const;
  // Hands the clouds over and forgets them (to free them one by one after the
  // run); clouds() is empty afterwards.
  std::map<mapping::NodeId, std::shared_ptr<const CompactThermalCloud>>
  TakeCompactClouds();
  Statistics statistics() const;
  const proto::ThermalOptions& options() const { return options_; }

 private:
  struct Image {
    sensor::ThermalImage raw;
    // raw.time + sensors.thermal_camera.time_offset: the time the camera is
    // placed at. raw.time stays the stamp (the order the frames arrive in).
    common::Time exposure;
    cv::Mat celsius;  // decoded on first use
    bool decode_failed = false;
  };
  struct PendingNode {
    mapping::NodeId id;
    common::Time time;
    NodePoseHistory::Pose pose;
    sensor::PointCloud returns;
  };
  // A frame's wall points for odometry, in the frame of the scan at 'time'.
  struct OdometryFrame {
    common::Time time;
    common::Time image_time;
    std::vector<TexturePoint> points;
    std::vector<Eigen::Vector2f> normals;
  };
  struct TrajectoryState {
    explicit TrajectoryState(common::Duration keep) : history(keep) {}
    NodePoseHistory history;
    std::deque<Image> images;
    std::deque<PendingNode> pending;
    std::optional<CameraProjector> projector;
    // Thermal odometry: the walls' texture, the newest frame in it, and the
    // frame RefineAlong made for AddScan of the same scan.
    std::optional<WallTextureMap> texture;
    std::optional<common::Time> newest_texture_image;
    // The newest scan the odometry saw: its frames are kept until then.
    std::optional<common::Time> newest_scan;
    std::optional<OdometryFrame> refined_frame;
    // The texture holds nothing seen before this (Scan::local_map_since).
    common::Time texture_since = common::Time::min();
  };

  ThermalPlugin(const proto::ThermalSlamOptions& options,
                std::optional<CameraProjector> lua_projector,
                std::vector<float> heights);

  // A cloud and the time it took.
  struct MadeCloud {
    std::shared_ptr<const CompactThermalCloud> cloud;
    double seconds = 0.;
  };
  struct CloudWait {
    const ThermalPlugin* plugin;
    int64_t before_event;
  };
  static constexpr int64_t kAllEvents = std::numeric_limits<int64_t>::max();

  TrajectoryState& GetTrajectory(int trajectory_id);
  // Extrusion, projection and colouring: any thread.
  MadeCloud MakeCloud(common::Time node_time, common::Time image_time,
                      const sensor::PointCloud& returns,
                      const common::Rigid3d& camera_from_node,
                      const CameraProjector& projector,
                      const cv::Mat& celsius) const;
  void StoreCloud(const mapping::NodeId& id, int64_t event, MadeCloud made)
      ABSL_EXCLUSIVE_LOCKS_REQUIRED(mutex_);
  // Until no cloud of an OnNode/Flush event before 'before_event' is still
  // being made.
  void WaitForClouds(int64_t before_event) const
      ABSL_EXCLUSIVE_LOCKS_REQUIRED(mutex_);
  static bool CloudsDone(const CloudWait* wait) ABSL_NO_THREAD_SAFETY_ANALYSIS;
  // The clouds made before OnNode(node_id) (all of them for no node).
  std::map<mapping::NodeId, std::shared_ptr<const CompactThermalCloud>>
  CloudsBefore(const std::optional<mapping::NodeId>& node_id) const;
  // The frame whose exposure is nearest to 'time' within
  // max_image_time_offset_s (not stamped after it if 'not_after'), null if
  // there is none.
  Image* NearestImage(TrajectoryState* trajectory, common::Time time,
                      bool not_after = false)
      ABSL_EXCLUSIVE_LOCKS_REQUIRED(mutex_);
  // Decodes 'image' once; false (and counted) if it does not decode.
  bool Decode(const CameraProjector& projector, Image* image)
      ABSL_EXCLUSIVE_LOCKS_REQUIRED(mutex_);
  // The newest frame near the scan that is not in the texture map yet, as
  // wall points (scan frame) within odometry.max_range.
  std::optional<OdometryFrame> MakeOdometryFrame(TrajectoryState* trajectory,
                                                 const Scan& scan);
  void ProcessPending(TrajectoryState* trajectory, bool flush);
  void ProcessNode(TrajectoryState* trajectory, const PendingNode& node);

  const proto::ThermalOptions options_;
  const proto::SensorSetupOptions sensors_;
  const common::Rigid3d laser_from_camera_;
  const common::Duration image_time_offset_;
  const std::optional<CameraProjector> lua_projector_;
  const std::shared_ptr<const std::vector<float>> heights_;

  // Feeding thread only.
  std::map<int, TrajectoryState> trajectories_;
  // The OnNode or Flush call in progress (or the last one), numbered in call
  // order from 0.
  int64_t current_event_ = -1;

  mutable absl::Mutex mutex_;
  std::map<mapping::NodeId, std::shared_ptr<const CompactThermalCloud>> clouds_
      ABSL_GUARDED_BY(mutex_);
  Statistics statistics_ ABSL_GUARDED_BY(mutex_);
  // The event of OnNode per node, and the event that made each cloud.
  std::map<mapping::NodeId, int64_t> node_events_ ABSL_GUARDED_BY(mutex_);
  std::map<mapping::NodeId, int64_t> cloud_events_ ABSL_GUARDED_BY(mutex_);
  // Clouds scheduled on cloud_pool_ and not stored yet, by event.
  std::map<int64_t, int> unfinished_clouds_ ABSL_GUARDED_BY(mutex_);

  // Optimisation thread; one optimisation at a time.
  absl::Mutex residual_mutex_;
  ThermalPairCache pair_cache_ ABSL_GUARDED_BY(residual_mutex_);

  // Makes the clouds if options.num_cloud_threads() > 0. Declared last, so
  // destroyed first: it finishes the clouds still being made while the
  // members they use exist.
  std::unique_ptr<common::ThreadPool> cloud_pool_;
};

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_PLUGIN_H_
