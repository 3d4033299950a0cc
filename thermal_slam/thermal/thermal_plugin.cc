#include "thermal_slam/thermal/thermal_plugin.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/thread_pool.h"
#include "common/transform_proto.h"
#include "glog/logging.h"
#include "sensor/camera_model.h"
#include "sensor/thermal_decoding.h"
#include "thermal_slam/thermal/thermal_odometry.h"
#include "thermal_slam/thermal/thermal_options_validation.h"

namespace thermal_slam {
namespace thermal {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
      .count();
}

bool SameCalibration(const sensor::CameraCalibration& a,
                     const sensor::CameraCalibration& b) {
  return a.width == b.width && a.height == b.height && a.K == b.K &&
         a.distortion_model == b.distortion_model &&
         a.distortion_coefficients == b.distortion_coefficients;
}

common::Rigid2d ToRigid2(const double* pose) {
  return common::Rigid2d(Eigen::Vector2d(pose[0], pose[1]), pose[2]);
}

}  // namespace

absl::StatusOr<std::unique_ptr<ThermalPlugin>> ThermalPlugin::Create(
    const proto::ThermalSlamOptions& options) {
  const proto::ThermalOptions& thermal = options.thermal();
  if (absl::Status valid = ValidateThermalOptions(thermal); !valid.ok()) {
    return valid;
  }
  const proto::ThermalCameraOptions& camera =
      options.sensors().thermal_camera();
  if (camera.image_topic().empty()) {
    return absl::InvalidArgumentError(
        "thermal.enabled is true but sensors.thermal_camera.image_topic is "
        "empty: the thermal plugin needs a thermal camera");
  }
  absl::Status status = sensor::CheckThermalEncodingOptions(camera.encoding());
  if (!status.ok()) return status;
  if (!(thermal.extrusion().vertical_spacing() > 0.)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "thermal.extrusion.vertical_spacing must be positive, got ",
        thermal.extrusion().vertical_spacing()));
  }
  if (!(thermal.map().voxel_size() > 0.) ||
      !(thermal.map().reference_range() > 0.)) {
    return absl::InvalidArgumentError(
        "thermal.map.voxel_size and thermal.map.reference_range must be "
        "positive");
  }
  std::vector<float> heights = ExtrusionHeights(
      options.sensors().laser_height_above_floor(),
      options.sensors().floor_to_ceiling_height(), thermal.extrusion());
  if (heights.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "thermal plugin: no wall points between the floor and the ceiling "
        "(sensors.laser_height_above_floor = ",
        options.sensors().laser_height_above_floor(),
        ", sensors.floor_to_ceiling_height = ",
        options.sensors().floor_to_ceiling_height(),
        ", thermal.extrusion.floor_ceiling_margin = ",
        thermal.extrusion().floor_ceiling_margin(), ")"));
  }
  std::optional<CameraProjector> lua_projector;
  if (camera.has_intrinsics()) {
    absl::StatusOr<sensor::CameraCalibration> calibration =
        sensor::CameraCalibrationFromOptions(camera.intrinsics(),
                                             "thermal_camera");
    if (!calibration.ok()) return calibration.status();
    absl::StatusOr<CameraProjector> projector =
        CameraProjector::Create(*calibration);
    if (!projector.ok()) return projector.status();
    lua_projector = *projector;
  } else if (camera.camera_info_topic().empty()) {
    return absl::InvalidArgumentError(
        "thermal plugin: sensors.thermal_camera has neither a "
        "camera_info_topic nor intrinsics");
  }
  return std::unique_ptr<ThermalPlugin>(
      new ThermalPlugin(options, lua_projector, std::move(heights)));
}

ThermalPlugin::ThermalPlugin(const proto::ThermalSlamOptions& options,
                             std::optional<CameraProjector> lua_projector,
                             std::vector<float> heights)
    : options_(options.thermal()),
      sensors_(options.sensors()),
      laser_from_camera_(common::ToRigid3(
          options.sensors().thermal_camera().laser_from_camera())),
      image_time_offset_(common::FromSeconds(
          options.sensors().thermal_camera().time_offset())),
      lua_projector_(std::move(lua_projector)),
      heights_(std::make_shared<const std::vector<float>>(std::move(heights))),
      pair_cache_(
          options.thermal().residuals().correspondence_reuse_max_translation(),
          options.thermal().residuals().correspondence_reuse_max_rotation()) {
  if (options_.num_cloud_threads() > 0) {
    cloud_pool_ =
        std::make_unique<common::ThreadPool>(options_.num_cloud_threads());
  }
}

ThermalPlugin::TrajectoryState& ThermalPlugin::GetTrajectory(
    const int trajectory_id) {
  auto it = trajectories_.find(trajectory_id);
  if (it == trajectories_.end()) {
    // Keep node poses long enough to bracket any frame a pending node uses.
    const common::Duration keep = common::FromSeconds(
        10. * options_.projection().max_image_time_offset_s() + 10.);
    it = trajectories_.emplace(trajectory_id, TrajectoryState(keep)).first;
    it->second.projector = lua_projector_;
  }
  return it->second;
}

void ThermalPlugin::OnSensorData(const int trajectory_id,
                                 const sensor::SensorMessage& message) {
  const proto::ThermalCameraOptions& camera = sensors_.thermal_camera();
  if (message.sensor_id == camera.image_topic()) {
    const auto* image = std::get_if<sensor::ThermalImage>(&message.data);
    if (image == nullptr) return;
    TrajectoryState& trajectory = GetTrajectory(trajectory_id);
    const common::Time exposure = image->time + image_time_offset_;
    trajectory.images.push_back(Image{*image, exposure, cv::Mat(), false});
    {
      absl::MutexLock lock(&mutex_);
      ++statistics_.num_images;
    }
    // Frames older than every pending node's window are not needed.
    const common::Duration window =
        common::FromSeconds(options_.projection().max_image_time_offset_s());
    common::Time oldest_needed =
        trajectory.pending.empty()
            ? exposure - window
            : std::min(trajectory.pending.front().time, exposure) - window;
    // Thermal odometry uses the frames up to each scan: keep those of the
    // scans still to come when the camera runs ahead of the laser (before
    // the first scan, at most 10 s of them).
    if (options_.odometry().enabled()) {
      oldest_needed =
          std::min(oldest_needed, trajectory.newest_scan.has_value()
                                      ? *trajectory.newest_scan - window
                                      : exposure - common::FromSeconds(10.));
    }
    while (trajectory.images.size() > 1 &&
           trajectory.images.front().exposure < oldest_needed) {
      trajectory.images.pop_front();
    }
  } else if (!camera.camera_info_topic().empty() &&
             message.sensor_id == camera.camera_info_topic()) {
    const auto* calibration =
        std::get_if<sensor::CameraCalibration>(&message.data);
    if (calibration == nullptr) return;
    TrajectoryState& trajectory = GetTrajectory(trajectory_id);
    if (trajectory.projector.has_value() &&
        SameCalibration(trajectory.projector->calibration(), *calibration)) {
      return;
    }
    absl::StatusOr<CameraProjector> projector =
        CameraProjector::Create(*calibration);
    if (!projector.ok()) {
      absl::MutexLock lock(&mutex_);
      if (statistics_.first_error.ok()) {
        statistics_.first_error = absl::InvalidArgumentError(
            absl::StrCat("camera info on ", camera.camera_info_topic(), " at ",
                         common::ToString(calibration->time), ": ",
                         projector.status().message()));
        LOG(WARNING) << statistics_.first_error;
      }
      return;
    }
    trajectory.projector = *projector;
  }
}

void ThermalPlugin::OnNode(const mapping::NodeId& node_id,
                           const mapping::TrajectoryNode::Data& data) {
  ++current_event_;
  {
    absl::MutexLock lock(&mutex_);
    node_events_[node_id] = current_event_;
  }
  TrajectoryState& trajectory = GetTrajectory(node_id.trajectory_id);
  const NodePoseHistory::Pose pose{data.local_pose, data.gravity_alignment};
  trajectory.history.Add(data.time, pose);
  trajectory.pending.push_back(
      PendingNode{node_id, data.time, pose, data.gravity_aligned_returns});
  ProcessPending(&trajectory, /*flush=*/false);
}

void ThermalPlugin::Flush() {
  ++current_event_;
  for (auto& [id, trajectory] : trajectories_) {
    ProcessPending(&trajectory, /*flush=*/true);
  }
  absl::MutexLock lock(&mutex_);
  WaitForClouds(kAllEvents);
}

void ThermalPlugin::ProcessPending(TrajectoryState* trajectory,
                                   const bool flush) {
  // Every frame exposed within the window has arrived and a later node
  // brackets it once the newest node is a window ahead (and, for stamps that
  // lag the exposures, that lag).
  const common::Duration wait =
      common::FromSeconds(options_.projection().max_image_time_offset_s()) +
      std::max(common::Duration::zero(), -image_time_offset_);
  while (!trajectory->pending.empty()) {
    const PendingNode& node = trajectory->pending.front();
    if (!flush && *trajectory->history.newest_time() < node.time + wait) {
      return;
    }
    ProcessNode(trajectory, node);
    trajectory->pending.pop_front();
  }
}

ThermalPlugin::Image* ThermalPlugin::NearestImage(TrajectoryState* trajectory,
                                                  const common::Time time,
                                                  const bool not_after) {
  const common::Duration window =
      common::FromSeconds(options_.projection().max_image_time_offset_s());
  const auto distance = [time](const Image& image) {
    return image.exposure > time ? image.exposure - time
                                 : time - image.exposure;
  };
  Image* nearest = nullptr;
  for (Image& image : trajectory->images) {
    if (distance(image) > window || image.decode_failed ||
        (not_after && image.raw.time > time)) {
      continue;
    }
    if (nearest == nullptr || distance(image) < distance(*nearest)) {
      nearest = &image;
    }
  }
  return nearest;
}

bool ThermalPlugin::Decode(const CameraProjector& projector, Image* image) {
  if (!image->celsius.empty()) return true;
  absl::StatusOr<cv::Mat> celsius = sensor::DecodeThermalImage(
      image->raw, sensors_.thermal_camera().encoding(),
      sensors_.thermal_camera().image_topic());
  if (celsius.ok() && (celsius->cols != projector.width() ||
                       celsius->rows != projector.height())) {
    celsius = absl::InvalidArgumentError(absl::StrCat(
        "image on ", sensors_.thermal_camera().image_topic(), " is ",
        celsius->cols, "x", celsius->rows, " but the calibration is ",
        projector.width(), "x", projector.height()));
  }
  if (!celsius.ok()) {
    image->decode_failed = true;
    ++statistics_.num_decode_errors;
    if (statistics_.first_error.ok()) {
      statistics_.first_error = absl::InvalidArgumentError(
          absl::StrCat("thermal image at ", common::ToString(image->raw.time),
                       ": ", celsius.status().message()));
      LOG(WARNING) << statistics_.first_error;
    }
    return false;
  }
  image->celsius = *celsius;
  ++statistics_.num_images_decoded;
  return true;
}

void ThermalPlugin::ProcessNode(TrajectoryState* trajectory,
                                const PendingNode& node) {
  const auto start = std::chrono::steady_clock::now();
  const common::Duration window =
      common::FromSeconds(options_.projection().max_image_time_offset_s());
  absl::MutexLock lock(&mutex_);
  ++statistics_.num_nodes;
  Image* const nearest = NearestImage(trajectory, node.time);
  if (nearest == nullptr) {
    ++statistics_.num_nodes_without_image;
    return;
  }
  if (!trajectory->projector.has_value()) {
    ++statistics_.num_nodes_without_calibration;
    return;
  }
  const CameraProjector& projector = *trajectory->projector;
  if (!Decode(projector, nearest)) {
    ++statistics_.num_nodes_without_image;
    return;
  }
  const std::optional<NodePoseHistory::Pose> at_image =
      trajectory->history.Interpolate(nearest->exposure, window);
  if (!at_image.has_value()) {
    ++statistics_.num_nodes_without_image;
    return;
  }
  const common::Rigid3d local_from_camera =
      NodePoseHistory::LocalFromLaser(*at_image) * laser_from_camera_;
  const common::Rigid3d camera_from_node =
      local_from_camera.inverse() * node.pose.local_pose;
  statistics_.cloud_seconds += SecondsSince(start);
  if (cloud_pool_ == nullptr) {
    StoreCloud(node.id, current_event_,
               MakeCloud(node.time, nearest->exposure, node.returns,
                         camera_from_node, projector, nearest->celsius));
    return;
  }
  ++unfinished_clouds_[current_event_];
  // The cv::Mat shares the decoded frame, which stays as it is.
  cloud_pool_->Schedule([this, id = node.id, event = current_event_,
                         node_time = node.time, image_time = nearest->exposure,
                         returns = node.returns, camera_from_node, projector,
                         celsius = nearest->celsius] {
    MadeCloud cloud = MakeCloud(node_time, image_time, returns,
                                camera_from_node, projector, celsius);
    absl::MutexLock lock(&mutex_);
    StoreCloud(id, event, std::move(cloud));
    const auto it = unfinished_clouds_.find(event);
    if (--it->second == 0) unfinished_clouds_.erase(it);
  });
}

ThermalPlugin::MadeCloud ThermalPlugin::MakeCloud(
    const common::Time node_time, const common::Time image_time,
    const sensor::PointCloud& returns, const common::Rigid3d& camera_from_node,
    const CameraProjector& projector, const cv::Mat& celsius) const {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<WallColumn> columns =
      ComputeWallColumns(returns, options_.extrusion(), options_.projection());
  ThermalCloud cloud =
      ComputeThermalCloud(columns, *heights_, camera_from_node, projector,
                          celsius, options_.projection());
  cloud.node_time = node_time;
  cloud.image_time = image_time;
  MadeCloud result;
  result.cloud =
      std::make_shared<const CompactThermalCloud>(CompactThermalCloud::Create(
          cloud, columns, heights_, camera_from_node, projector.fx()));
  result.seconds = SecondsSince(start);
  return result;
}

void ThermalPlugin::StoreCloud(const mapping::NodeId& id, const int64_t event,
                               MadeCloud made) {
  const CompactThermalCloud& compact = *made.cloud;
  statistics_.num_points += static_cast<int64_t>(compact.size());
  statistics_.cloud_bytes += static_cast<int64_t>(compact.MemoryBytes());
  statistics_.num_verbatim_points +=
      static_cast<int64_t>(compact.num_verbatim());
  statistics_.cloud_seconds += made.seconds;
  clouds_[id] = std::move(made.cloud);
  cloud_events_[id] = event;
}

bool ThermalPlugin::CloudsDone(const CloudWait* wait) {
  const auto& unfinished = wait->plugin->unfinished_clouds_;
  return unfinished.empty() || unfinished.begin()->first >= wait->before_event;
}

void ThermalPlugin::WaitForClouds(const int64_t before_event) const {
  if (cloud_pool_ == nullptr) return;
  const CloudWait wait{this, before_event};
  mutex_.Await(absl::Condition(&ThermalPlugin::CloudsDone, &wait));
}

std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>>
ThermalPlugin::clouds() const {
  std::map<mapping::NodeId, std::shared_ptr<const ThermalCloud>> result;
  for (const auto& [id, cloud] : compact_clouds()) {
    result[id] = std::make_shared<const ThermalCloud>(cloud->Decode());
  }
  return result;
}

std::map<mapping::NodeId, std::shared_ptr<const CompactThermalCloud>>
ThermalPlugin::compact_clouds() const {
  absl::MutexLock lock(&mutex_);
  WaitForClouds(kAllEvents);
  return clouds_;
}

std::map<mapping::NodeId, std::shared_ptr<const CompactThermalCloud>>
ThermalPlugin::TakeCompactClouds() {
  absl::MutexLock lock(&mutex_);
  WaitForClouds(kAllEvents);
  cloud_events_.clear();
  return std::move(clouds_);
}

std::map<mapping::NodeId, std::shared_ptr<const CompactThermalCloud>>
ThermalPlugin::CloudsBefore(
    const std::optional<mapping::NodeId>& node_id) const {
  absl::MutexLock lock(&mutex_);
  if (!node_id.has_value()) {
    WaitForClouds(kAllEvents);
    return clouds_;
  }
  const auto event_of_node =
      [this, &node_id]() ABSL_EXCLUSIVE_LOCKS_REQUIRED(mutex_) {
        const auto it = node_events_.find(*node_id);
        return it == node_events_.end() ? kAllEvents : it->second;
      };
  // Until OnNode sees the node, every cloud scheduled came before it; the
  // feeding thread may get there while this waits.
  int64_t before_event = event_of_node();
  WaitForClouds(before_event);
  before_event = event_of_node();
  std::map<mapping::NodeId, std::shared_ptr<const CompactThermalCloud>> result;
  for (const auto& [id, cloud] : clouds_) {
    if (cloud_events_.at(id) < before_event) {
      result.emplace_hint(result.end(), id, cloud);
    }
  }
  return result;
}

ThermalPlugin::Statistics ThermalPlugin::statistics() const {
  absl::MutexLock lock(&mutex_);
  return statistics_;
}

void ThermalPlugin::AddResiduals(
    const mapping::ResidualProviderContext& context, ceres::Problem* problem) {
  const proto::ThermalResidualOptions& options = options_.residuals();
  if (context.is_final_optimization()
          ? !options.use_in_final_optimization()
          : !options.use_in_periodic_optimization()) {
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  const auto clouds = CloudsBefore(context.scheduled_by());
  struct Node {
    mapping::NodeId id;
    double* pose;
    std::shared_ptr<const CompactThermalCloud> cloud;
    // Zero if the node's scan constrained every direction.
    Eigen::Vector2d unconstrained_direction;
  };
  // Nodes with a cloud and a pose block, per trajectory (within one session
  // only: concrete temperatures change between sessions).
  std::map<int, std::vector<Node>> by_trajectory;
  for (const auto& [id, cloud] : clouds) {
    if (cloud->empty()) continue;
    if (context.IsTrajectoryFrozen(id.trajectory_id)) continue;
    double* pose = context.node_pose(id);
    if (pose == nullptr) continue;
    const auto spec = context.nodes().find(id);
    by_trajectory[id.trajectory_id].push_back(Node{
        id, pose, cloud,
        spec == context.nodes().end() ? Eigen::Vector2d::Zero()
                                      : spec->second.unconstrained_direction});
  }
  // The pairs (i, j) in the order their residuals go into the problem: per
  // node i the nearest later nodes j far enough apart in the sequence.
  // Each pair's residuals are created as soon as its correspondences are
  // known (a correspondence lives on only inside its cost function) and go
  // into the problem in this order afterwards; one Huber loss per pair (the
  // problem deletes a shared loss once).
  struct Pair {
    const Node* i;
    const Node* j;
    // j follows i and one of them has an unconstrained direction: j's cloud
    // is first searched for along it.
    bool along_unconstrained = false;
    bool used = false;  // enough correspondences
    // Searched: the pair's relative pose and correspondences.
    common::Rigid2d j_from_i;
    std::vector<ThermalCorrespondence> correspondences;
    std::vector<ceres::CostFunction*> costs;
    ceres::LossFunction* loss = nullptr;
  };
  std::vector<Pair> pairs;
  const bool search_along_unconstrained =
      options.unconstrained_search_window() > 0.;
  const auto unconstrained = [&](const Node& node) {
    return search_along_unconstrained && !node.unconstrained_direction.isZero();
  };
  for (const auto& [trajectory_id, nodes] : by_trajectory) {
    for (size_t i = 0; i < nodes.size(); ++i) {
      const Node& node_i = nodes[i];
      const common::Rigid2d pose_i = ToRigid2(node_i.pose);
      if (i + 1 < nodes.size() &&
          (unconstrained(node_i) || unconstrained(nodes[i + 1]))) {
        Pair& pair = pairs.emplace_back();
        pair.i = &node_i;
        pair.j = &nodes[i + 1];
        pair.along_unconstrained = true;
      }
      if (unconstrained(node_i)) continue;
      std::vector<std::pair<double, size_t>> partners;
      for (size_t j = i + 1; j < nodes.size(); ++j) {
        if (nodes[j].id.node_index - node_i.id.node_index <
                options.min_node_index_separation() ||
            unconstrained(nodes[j])) {
          continue;
        }
        const double distance =
            (ToRigid2(nodes[j].pose).translation() - pose_i.translation())
                .norm();
        if (distance <= options.max_node_distance()) {
          partners.emplace_back(distance, j);
        }
      }
      std::sort(partners.begin(), partners.end());
      if (static_cast<int>(partners.size()) > options.max_pairs_per_node()) {
        partners.resize(options.max_pairs_per_node());
      }
      for (const auto& [distance, j] : partners) {
        Pair& pair = pairs.emplace_back();
        pair.i = &node_i;
        pair.j = &nodes[j];
      }
    }
  }
  // Pairs whose relative pose has barely moved since the last periodic
  // optimisation keep their correspondences (ThermalPairCache); the others
  // are searched again, grouped by node j: its cloud is decoded and indexed
  // once per optimisation and freed after its pairs (an index of every cloud
  // at once would need ~50 bytes per wall point).
  absl::MutexLock cache_lock(&residual_mutex_);
  // Kept for the next periodic optimisation; nothing after the final one.
  const bool keep_correspondences =
      !context.is_final_optimization() && pair_cache_.reuse_enabled();
  const auto create_costs =
      [&options](Pair* pair,
                 const std::vector<ThermalCorrespondence>& correspondences) {
        pair->used = static_cast<int>(correspondences.size()) >=
                     options.min_correspondences();
        if (!pair->used || correspondences.empty()) return;
        // A pair weighs like one constraint, whatever its number of points.
        const double scale = 1. / std::sqrt(correspondences.size());
        pair->costs.reserve(correspondences.size());
        for (const ThermalCorrespondence& c : correspondences) {
          pair->costs.push_back(
              ThermalPairCost::Create(c, scale * options.normal_weight(),
                                      scale * options.tangential_weight(),
                                      scale * options.temperature_weight()));
        }
        // An along pair's correspondences come from the 1-D search over the
        // whole window, metres from the current poses: quadratic, so that
        // the solver is pulled in proportion rather than at a Huber loss's
        // constant rate.
        pair->loss = pair->along_unconstrained
                         ? nullptr
                         : new ceres::HuberLoss(scale * options.huber_scale());
      };
  std::map<const Node*, std::vector<Pair*>> by_j;
  int num_reused_pairs = 0;
  for (Pair& pair : pairs) {
    const ThermalPairCache::Key key(pair.i->id, pair.j->id);
    if (keep_correspondences &&
        pair_cache_.Reuse(
            key, ToRigid2(pair.j->pose).inverse() * ToRigid2(pair.i->pose))) {
      create_costs(&pair, pair_cache_.Get(key));
      ++num_reused_pairs;
    } else {
      by_j[pair.j].push_back(&pair);
    }
  }
  // Whole partner clouds per thread; each pair's results stay in the pair, so
  // the residuals go into the problem in the same order whatever the number
  // of threads.
  const float max_point_range = static_cast<float>(options.max_point_range());
  const auto within_point_range = [max_point_range](
                                      const Eigen::Vector3f& position,
                                      const Eigen::Vector3f& camera) {
    return max_point_range <= 0. ||
           (position - camera).norm() <= max_point_range;
  };
  const std::vector<std::pair<const Node*, std::vector<Pair*>>> groups(
      by_j.begin(), by_j.end());
  // The points of each node i that query its partners: every
  // max_correspondences_per_pair-th one within range of i's camera. They
  // depend only on i, so they are chosen once, not for each of i's pairs.
  // Along pairs draw their own sample below.
  std::map<const Node*, std::vector<size_t>> queries;
  for (const auto& [node_j, pairs_of_j] : groups) {
    for (const Pair* pair : pairs_of_j) {
      if (!pair->along_unconstrained) queries[pair->i];
    }
  }
  std::vector<decltype(queries)::value_type*> query_slots;
  query_slots.reserve(queries.size());
  for (auto& slot : queries) query_slots.push_back(&slot);
  common::ParallelForStrided(
      options.num_search_threads(), query_slots.size(),
      [&](const size_t q, int) {
        const CompactThermalCloud& cloud_i = *query_slots[q]->first->cloud;
        std::vector<size_t> eligible;
        eligible.reserve(cloud_i.size());
        for (size_t k = 0; k < cloud_i.size(); ++k) {
          if (within_point_range(cloud_i.position(k),
                                 cloud_i.camera_position())) {
            eligible.push_back(k);
          }
        }
        const size_t stride = std::max<size_t>(
            1, eligible.size() /
                   std::max(1, options.max_correspondences_per_pair()));
        std::vector<size_t>& sampled = query_slots[q]->second;
        for (size_t e = stride / 2; e < eligible.size(); e += stride) {
          sampled.push_back(eligible[e]);
        }
      });
  const auto search_group = [&](const size_t g, int) {
    const Node* node_j = groups[g].first;
    ThermalCloud cloud_j = node_j->cloud->DecodeForMatching();
    const Eigen::Vector3f camera_j = cloud_j.camera_position;
    cloud_j.points.erase(
        std::remove_if(cloud_j.points.begin(), cloud_j.points.end(),
                       [&](const ThermalPoint& p) {
                         return !within_point_range(p.position, camera_j);
                       }),
        cloud_j.points.end());
    const ThermalCloudIndex index(
        std::make_shared<const ThermalCloud>(std::move(cloud_j)),
        options.temperature_scale(), options.gradient_neighbours());
    const common::Rigid2d pose_j = ToRigid2(node_j->pose);
    for (Pair* pair : groups[g].second) {
      const CompactThermalCloud& cloud_i = *pair->i->cloud;
      pair->j_from_i = pose_j.inverse() * ToRigid2(pair->i->pose);
      // The points of i that query j: the pair's own sample, when j is first
      // searched for along an unconstrained direction.
      const std::vector<size_t>* pair_queries = nullptr;
      std::vector<size_t> along_points;
      if (!pair->along_unconstrained) {
        pair_queries = &queries.at(pair->i);
      } else {
        const Eigen::Vector2d direction =
            pair->i->unconstrained_direction.isZero()
                ? Eigen::Vector2d(node_j->unconstrained_direction)
                : Eigen::Vector2d(pair->j_from_i.rotation() *
                                  pair->i->unconstrained_direction);
        const size_t stride = std::max<size_t>(
            1, cloud_i.size() /
                   std::max(1, options.unconstrained_search_points()));
        std::vector<ThermalPoint> search_points;
        for (size_t k = stride / 2; k < cloud_i.size(); k += stride) {
          if (within_point_range(cloud_i.position(k),
                                 cloud_i.camera_position())) {
            along_points.push_back(k);
            ThermalPoint& point = search_points.emplace_back();
            point.position = cloud_i.position(k);
            point.temperature = cloud_i.temperature(k);
          }
        }
        const double offset = FindOffsetAlong(
            search_points, pair->j_from_i, direction, index,
            OffsetSearchOptions{options.unconstrained_search_window(),
                                options.unconstrained_search_step(),
                                options.unconstrained_search_radius(),
                                options.min_correspondences()});
        pair->j_from_i =
            common::Rigid2d(offset * direction, 0.) * pair->j_from_i;
        pair_queries = &along_points;
      }
      std::vector<ThermalCorrespondence>& correspondences =
          pair->correspondences;
      for (const size_t k : *pair_queries) {
        const Eigen::Vector3f a_position = cloud_i.position(k);
        const float a_temperature = cloud_i.temperature(k);
        const Eigen::Vector2d a_in_j =
            pair->j_from_i * a_position.head<2>().cast<double>();
        const Eigen::Vector3d query(a_in_j.x(), a_in_j.y(), a_position.z());
        const std::optional<int> b = index.FindNearest(
            query, a_temperature, options.max_correspondence_distance());
        if (!b.has_value()) continue;
        const ThermalPoint& pb = index.cloud().points[*b];
        // Opposite faces of a thin wall are not the same surface.
        const Eigen::Vector2d normal_a_in_j =
            pair->j_from_i.rotation() * cloud_i.normal(k).cast<double>();
        if (normal_a_in_j.dot(pb.normal.cast<double>()) <= 0.) continue;
        correspondences.push_back(ThermalCorrespondence{
            a_position.cast<double>(), a_temperature,
            pb.position.cast<double>(), pb.normal.cast<double>(),
            index.gradient(*b), pb.temperature});
      }
      // An along pair keeps max_correspondences_per_pair of what it found,
      // drawn evenly.
      const size_t max_kept = static_cast<size_t>(
          std::max(1, options.max_correspondences_per_pair()));
      if (pair->along_unconstrained && correspondences.size() > max_kept) {
        std::vector<ThermalCorrespondence> kept;
        kept.reserve(max_kept);
        for (size_t n = 0; n < max_kept; ++n) {
          kept.push_back(
              correspondences[n * correspondences.size() / max_kept]);
        }
        correspondences = std::move(kept);
      }
    }
  };
  common::ParallelForStrided(options.num_search_threads(), groups.size(),
                             search_group);
  for (const auto& [node_j, pairs_of_j] : groups) {
    for (Pair* pair : pairs_of_j) {
      if (keep_correspondences) {
        pair_cache_.Store({pair->i->id, pair->j->id}, pair->j_from_i,
                          pair->correspondences);
      }
      create_costs(pair, pair->correspondences);
      pair->correspondences = {};
    }
  }
  if (keep_correspondences) {
    pair_cache_.Commit();
  } else {
    pair_cache_.Clear();
  }
  int num_pairs = 0;
  int num_correspondences = 0;
  for (Pair& pair : pairs) {
    if (!pair.used) continue;
    for (ceres::CostFunction* cost : pair.costs) {
      problem->AddResidualBlock(cost, pair.loss, pair.i->pose, pair.j->pose);
    }
    ++num_pairs;
    num_correspondences += static_cast<int>(pair.costs.size());
    pair.costs = {};
  }
  absl::MutexLock lock(&mutex_);
  statistics_.num_residual_pairs = num_pairs;
  statistics_.num_correspondences = num_correspondences;
  statistics_.num_pair_reuses += num_reused_pairs;
  statistics_.num_pair_searches +=
      static_cast<int64_t>(pairs.size()) - num_reused_pairs;
  statistics_.residual_seconds += SecondsSince(start);
}

std::optional<ThermalPlugin::OdometryFrame> ThermalPlugin::MakeOdometryFrame(
    TrajectoryState* trajectory, const Scan& scan) {
  if (!trajectory->projector.has_value() || scan.returns == nullptr) {
    return std::nullopt;
  }
  const CameraProjector& projector = *trajectory->projector;
  cv::Mat celsius;
  common::Time image_time;
  {
    absl::MutexLock lock(&mutex_);
    // Frames up to the scan only: what has arrived by then in stamp order,
    // so a camera whose messages run ahead of the laser changes nothing.
    Image* const nearest =
        NearestImage(trajectory, scan.time, /*not_after=*/true);
    if (nearest == nullptr ||
        (trajectory->newest_texture_image.has_value() &&
         nearest->exposure <= *trajectory->newest_texture_image) ||
        !Decode(projector, nearest)) {
      return std::nullopt;
    }
    celsius = nearest->celsius;
    image_time = nearest->exposure;
  }
  // The camera where the motion prediction puts it at the frame's stamp.
  const common::Rigid3d scan_pose =
      common::Rigid3d::FromRigid2(scan.local_pose);
  const NodePoseHistory::Pose at_image{
      common::Rigid3d::FromRigid2(scan.local_pose_at(image_time)),
      scan.gravity_alignment};
  const common::Rigid3d camera_from_scan =
      (NodePoseHistory::LocalFromLaser(at_image) * laser_from_camera_)
          .inverse() *
      scan_pose;
  proto::ThermalProjectionOptions projection = options_.projection();
  projection.set_max_viewing_range(std::min(projection.max_viewing_range(),
                                            options_.odometry().max_range()));
  const ThermalCloud cloud = ComputeThermalCloud(
      ComputeWallColumns(*scan.returns, options_.extrusion(), projection),
      *heights_, camera_from_scan, projector, celsius, projection);
  OdometryFrame frame;
  frame.time = scan.time;
  frame.image_time = image_time;
  frame.points.reserve(cloud.points.size());
  frame.normals.reserve(cloud.points.size());
  for (const ThermalPoint& point : cloud.points) {
    frame.points.push_back(TexturePoint{point.position, point.temperature});
    frame.normals.push_back(point.normal);
  }
  return frame;
}

namespace {

// 'frame' (scan frame) placed with 'local_pose' (laser plane).
std::vector<TexturePoint> InLocalFrame(const std::vector<TexturePoint>& frame,
                                       const common::Rigid2d& local_pose) {
  const common::Rigid3f pose =
      common::Rigid3d::FromRigid2(local_pose).cast<float>();
  std::vector<TexturePoint> points = frame;
  for (TexturePoint& point : points) point.position = pose * point.position;
  return points;
}

std::vector<Eigen::Vector2f> RotatedNormals(
    const std::vector<Eigen::Vector2f>& normals,
    const common::Rigid2d& local_pose) {
  const Eigen::Matrix2f rotation =
      local_pose.rotation().toRotationMatrix().cast<float>();
  std::vector<Eigen::Vector2f> rotated;
  rotated.reserve(normals.size());
  for (const Eigen::Vector2f& normal : normals) {
    rotated.push_back(rotation * normal);
  }
  return rotated;
}

}  // namespace

std::optional<double> ThermalPlugin::RefineAlong(
    const Scan& scan, const Eigen::Vector2d& direction) {
  const proto::ThermalOdometryOptions& odometry = options_.odometry();
  if (!odometry.enabled()) return std::nullopt;
  const auto start = std::chrono::steady_clock::now();
  TrajectoryState& trajectory = GetTrajectory(scan.trajectory_id);
  trajectory.refined_frame.reset();
  std::optional<OdometryFrame> frame = MakeOdometryFrame(&trajectory, scan);
  std::optional<AlongRegistration> registration;
  if (frame.has_value() && trajectory.texture.has_value()) {
    registration =
        RegisterAlong(InLocalFrame(frame->points, scan.local_pose),
                      RotatedNormals(frame->normals, scan.local_pose),
                      *trajectory.texture, direction, odometry);
  }
  const bool fixed = registration.has_value() &&
                     registration->shift_stddev <= odometry.max_shift_stddev();

  VLOG(2) << "thermal odometry at " << common::ToString(scan.time) << ": "
          << (!frame.has_value()          ? "no new frame"
              : !registration.has_value() ? "no registration"
                                          : "shift ")
          << (registration.has_value() ? registration->shift : 0.) << " +- "
          << (registration.has_value() ? registration->shift_stddev : 0.)
          << " variance "
          << (registration.has_value() ? registration->residual_variance : 0.)
          << " of "
          << (registration.has_value() ? registration->mean_variance : 0.);
  if (frame.has_value()) trajectory.refined_frame = std::move(frame);
  absl::MutexLock lock(&mutex_);
  ++statistics_.num_odometry_requests;
  if (!trajectory.refined_frame.has_value()) {
    ++statistics_.num_odometry_without_frame;
  } else if (!fixed) {
    ++statistics_.num_odometry_flat;
  } else {
    ++statistics_.num_odometry_fixed;
  }
  statistics_.odometry_seconds += SecondsSince(start);
  if (!fixed) return std::nullopt;
  return registration->shift;
}

void ThermalPlugin::AddScan(const Scan& scan) {
  const proto::ThermalOdometryOptions& odometry = options_.odometry();
  if (!odometry.enabled()) return;
  const auto start = std::chrono::steady_clock::now();
  TrajectoryState& trajectory = GetTrajectory(scan.trajectory_id);
  trajectory.newest_scan = scan.time;
  std::optional<OdometryFrame> frame;
  if (trajectory.refined_frame.has_value() &&
      trajectory.refined_frame->time == scan.time) {
    frame = std::move(trajectory.refined_frame);
  } else {
    frame = MakeOdometryFrame(&trajectory, scan);
  }
  trajectory.refined_frame.reset();
  if (!frame.has_value()) return;
  if (!trajectory.texture.has_value()) {
    trajectory.texture.emplace(odometry.voxel_size(), odometry.max_voxels());
  }
  // Like local SLAM's own matching, the frames register only against what
  // the active submaps hold: older texture lies where the local frame was
  // before it drifted, and registering against it would pull the pose there
  // (a wall passed again after a loop).
  if (scan.local_map_since > trajectory.texture_since) {
    trajectory.texture->ForgetSeenBefore(
        common::ToSeconds(scan.local_map_since));
    trajectory.texture_since = scan.local_map_since;
  }
  const int64_t before = trajectory.texture->num_voxels();
  trajectory.texture->Insert(InLocalFrame(frame->points, scan.local_pose),
                             common::ToSeconds(scan.time));
  trajectory.newest_texture_image = frame->image_time;
  absl::MutexLock lock(&mutex_);
  statistics_.num_texture_voxels += trajectory.texture->num_voxels() - before;
  statistics_.odometry_seconds += SecondsSince(start);
}

}  // namespace thermal
}  // namespace thermal_slam
