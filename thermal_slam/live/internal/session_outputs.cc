#include "thermal_slam/live/internal/session_outputs.h"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <thread>
#include <utility>
#include <vector>

#include "common/thread_pool.h"
#include "glog/logging.h"
#include "io/tum_trajectory.h"
#include "mapping/pose_graph_state.h"
#include "thermal_slam/map_rendering.h"
#include "thermal_slam/state/state_builder.h"
#include "thermal_slam/state/state_file.h"
#include "thermal_slam/state/state_outputs.h"
#include "thermal_slam/thermal/thermal_map.h"
#include "thermal_slam/thermal/thermal_map_builder.h"
#include "thermal_slam/thermal/thermal_state.h"

namespace thermal_slam {
namespace live {
namespace {

// The session's thermal clouds are decoded and converted for the state on
// this many threads (nothing else runs then).
constexpr int kConversionThreads = 2;

}  // namespace

absl::Status WriteSessionOutputs(
    const proto::ThermalSlamOptions& options,
    const proto::SessionMetadata& session, const int trajectory_id,
    const std::vector<proto::ThermalCloudState>& loaded_clouds,
    std::unique_ptr<mapping::MapBuilder> map_builder,
    thermal::ThermalPlugin* thermal_plugin, const std::string& output_dir,
    const thermal::ReferenceReadings* references,
    const thermal::ProbeFitOptions& reference_fit,
    SessionResult* result_pointer) {
  SessionResult& result = *result_pointer;
  result.trajectory_id = trajectory_id;
  std::error_code error;
  if (const mapping::LocalTrajectoryBuilder2D* builder =
          map_builder->local_trajectory_builder(trajectory_id)) {
    result.local_slam = builder->statistics();
  }
  result.global_slam = map_builder->pose_graph()->statistics();

  mapping::PoseGraphState pose_graph = map_builder->SaveState();
  for (const proto::TrajectoryState& trajectory : pose_graph.trajectories) {
    if (trajectory.trajectory_id() == trajectory_id) {
      result.num_scans = trajectory.scans().time_ns_size();
    }
  }
  for (const proto::NodeState& node : pose_graph.nodes) {
    if (node.id().trajectory_id() == trajectory_id) ++result.num_nodes;
  }
  for (const mapping::Constraint& constraint :
       map_builder->pose_graph()->constraints()) {
    ++result.num_constraints;
    if (constraint.tag == mapping::Constraint::INTER_SUBMAP)
      ++result.num_loop_closures;
  }

  // Peak memory: from here on the map builder's data lives on in 'pose_graph'
  // (and then in the state), the thermal clouds in their compact form.
  map_builder.reset();
  // The run's threads (pose graph, searches, clouds) each had a glibc arena:
  // give their free pages back before the state is assembled on this one.
  malloc_trim(0);

  // The thermal map of this session's clouds: temperatures change between
  // sessions (curing), so fusing them with the loaded ones would mix ages
  // (and the non-wall filter would drop the disagreeing voxels). The loaded
  // clouds stay in the state.
  std::map<mapping::NodeId, std::shared_ptr<const thermal::CompactThermalCloud>>
      new_clouds;
  std::vector<thermal::ThermalMapPoint> thermal_map;
  // The occupancy map.png shows, made once for the thermal map's free-space
  // test and the outputs, on a thread of its own while the clouds are fused.
  std::optional<OccupancyImage> occupancy;
  if (thermal_plugin != nullptr) {
    absl::StatusOr<std::optional<OccupancyImage>> free_space =
        std::optional<OccupancyImage>();
    std::thread renderer([&pose_graph, &options, &free_space] {
      free_space = state::FreeSpaceForThermalMap(pose_graph.nodes, options);
    });
    new_clouds = thermal_plugin->TakeCompactClouds();
    const std::map<mapping::NodeId, common::Rigid3d> node_poses =
        state::NodeGlobalPoses(pose_graph.nodes);
    const thermal::ThermalMap fused = thermal::FuseThermalClouds(
        new_clouds, node_poses, options.thermal().map());
    renderer.join();
    if (!free_space.ok()) return free_space.status();
    occupancy = std::move(*free_space);
    const OccupancyImage* const free_space_or_null =
        occupancy.has_value() ? &*occupancy : nullptr;
    thermal::ThermalMapBuildResult built =
        thermal::FinishThermalMap(fused, options.thermal(), free_space_or_null);
    // Fused again with the frames' offsets, from the walls of the first map
    // (thermal_map_builder.h).
    thermal::FrameOffsetStatistics offsets;
    if (options.thermal().map().equalize_frame_offsets()) {
      const thermal::FrameOffsets frame_offsets = thermal::EstimateFrameOffsets(
          new_clouds, node_poses, options.thermal().map(), built.points,
          &offsets);
      built = thermal::FinishThermalMap(
          thermal::FuseThermalClouds(new_clouds, node_poses,
                                     options.thermal().map(), &frame_offsets),
          options.thermal(), free_space_or_null);
    }
    thermal_map = std::move(built.points);
    const thermal::ThermalPlugin::Statistics stats =
        thermal_plugin->statistics();
    result.thermal = stats;
    LOG(INFO) << "thermal plugin: " << stats.num_images << " images ("
              << stats.num_images_decoded << " decoded, "
              << stats.num_decode_errors << " bad), " << stats.num_nodes
              << " nodes (" << stats.num_nodes_without_image
              << " without a frame), " << stats.num_points << " wall points ("
              << stats.cloud_bytes / 1e6 << " MB in memory, "
              << stats.num_verbatim_points << " verbatim) in "
              << stats.cloud_seconds
              << " s; residuals: " << stats.num_residual_pairs << " pairs, "
              << stats.num_correspondences << " correspondences (last), "
              << stats.num_pair_searches << " pair searches, "
              << stats.num_pair_reuses << " reuses, " << stats.residual_seconds
              << " s; thermal map: " << thermal_map.size() << " points from "
              << new_clouds.size() << " clouds (" << built.num_fused
              << " fused, " << built.num_dropped_in_free_space
              << " in free space, "
              << built.filter.num_dropped_by_consistency +
                     built.filter.num_dropped_by_segment
              << " by the non-wall filter)";
    if (options.thermal().map().equalize_frame_offsets()) {
      LOG(INFO) << "thermal map: frame offsets of " << offsets.num_frames
                << " frames (" << offsets.num_linked_frames
                << " overlapping others): largest " << offsets.max_abs_offset
                << " degC, largest step " << offsets.max_step
                << " degC; the views of a wall cell disagree by "
                << offsets.rms_before << " degC RMS before, "
                << offsets.rms_after << " after (" << offsets.num_samples
                << " samples)";
    }
  }
  state::SavedState saved =
      state::CollectState(options, session, pose_graph, loaded_clouds,
                          /*new_clouds=*/{}, thermal_map);
  pose_graph = mapping::PoseGraphState();
  thermal_map = {};
  // This session's clouds, as CollectState would add them (nodes of the pose
  // graph that have no loaded cloud). Converted to protos only as the state
  // file is written, a batch at a time, each compact cloud freed once
  // converted, so that the decoded clouds never exist all at once; unless the
  // outputs need them too (the ground-truth thermal map), or they must be
  // sorted among the loaded ones: then converted here, on kConversionThreads
  // threads.
  std::set<mapping::NodeId> nodes;
  for (const proto::NodeState& node : saved.nodes) {
    nodes.insert(mapping::FromProto(node.id()));
  }
  std::set<mapping::NodeId> have_cloud;
  for (const proto::ThermalCloudState& cloud : saved.thermal_clouds) {
    have_cloud.insert(mapping::FromProto(cloud.node_id()));
  }
  std::vector<std::pair<mapping::NodeId,
                        std::shared_ptr<const thermal::CompactThermalCloud>>>
      to_convert;
  for (auto it = new_clouds.begin(); it != new_clouds.end();
       it = new_clouds.erase(it)) {
    if (nodes.count(it->first) == 0 || have_cloud.count(it->first) != 0) {
      continue;
    }
    to_convert.emplace_back(it->first, std::move(it->second));
  }
  const auto convert = [&to_convert](const size_t i) {
    proto::ThermalCloudState cloud = thermal::ThermalCloudToProto(
        to_convert[i].first, to_convert[i].second->Decode());
    to_convert[i].second.reset();
    return cloud;
  };
  const bool after_loaded_clouds =
      have_cloud.empty() || to_convert.empty() ||
      *have_cloud.rbegin() < to_convert.front().first;
  state::DeferredThermalClouds deferred;
  if (after_loaded_clouds &&
      !options.thermal().output().has_ground_truth_trajectory()) {
    deferred.size = to_convert.size();
    deferred.make = convert;
  } else {
    const size_t first_new = saved.thermal_clouds.size();
    saved.thermal_clouds.resize(first_new + to_convert.size());
    common::ParallelForStrided(
        kConversionThreads, to_convert.size(),
        [&saved, &convert, first_new](const size_t i, int) {
          saved.thermal_clouds[first_new + i] = convert(i);
        });
    std::sort(saved.thermal_clouds.begin(), saved.thermal_clouds.end(),
              [](const proto::ThermalCloudState& a,
                 const proto::ThermalCloudState& b) {
                return mapping::FromProto(a.node_id()) <
                       mapping::FromProto(b.node_id());
              });
  }
  // Return the freed pages of the run (glibc keeps them otherwise) before
  // the state file is written.
  malloc_trim(0);

  // The probes before any file: a bad one leaves the output folder as it was.
  if (references != nullptr) {
    absl::StatusOr<thermal::TemperatureCorrection> correction =
        state::AnchorThermalMap(saved, *references, reference_fit);
    if (!correction.ok()) return correction.status();
    result.temperature_correction = std::move(*correction);
  }

  const std::filesystem::path out(output_dir);
  const std::string state_path = (out / "state.pbstream").string();
  // The state file (compression, ~2 s for site_floor with the plugin) and the
  // other outputs both only read 'saved': write them side by side.
  absl::Status state_status;
  std::thread state_writer(
      [&saved, &state_path, &deferred, &state_status, &result] {
        const auto save_start = std::chrono::steady_clock::now();
        state_status = state::WriteStateFile(saved, state_path, deferred);
        result.state_save_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                          save_start)
                .count();
      });
  absl::StatusOr<std::vector<io::TimedPose>> poses =
      state::ScanPosesInMap(saved, trajectory_id);
  absl::Status status = poses.ok()
                            ? state::WriteStateOutputs(
                                  saved, output_dir,
                                  occupancy.has_value() ? &*occupancy : nullptr,
                                  result.temperature_correction.has_value()
                                      ? &*result.temperature_correction
                                      : nullptr)
                            : poses.status();
  state_writer.join();
  if (!state_status.ok()) return state_status;
  if (!status.ok()) return status;
  result.state_file_bytes = std::filesystem::file_size(state_path, error);
  result.trajectory = std::move(*poses);
  return absl::OkStatus();
}

}  // namespace live
}  // namespace thermal_slam
