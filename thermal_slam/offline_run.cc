#include "thermal_slam/offline_run.h"

#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/thread_pool.h"
#include "glog/logging.h"
#include "io/builtin_sources.h"
#include "io/tum_trajectory.h"
#include "mapping/map_builder.h"
#include "mapping/pose_graph_state.h"
#include "sensor/sensor_source.h"
#include "thermal_slam/app/options_validation.h"
#include "thermal_slam/map_rendering.h"
#include "thermal_slam/state/state_builder.h"
#include "thermal_slam/state/state_file.h"
#include "thermal_slam/state/state_outputs.h"
#include "thermal_slam/thermal/thermal_map.h"
#include "thermal_slam/thermal/thermal_map_builder.h"
#include "thermal_slam/thermal/thermal_plugin.h"
#include "thermal_slam/thermal/thermal_state.h"

namespace thermal_slam {
namespace {

// The session's thermal clouds are decoded and converted for the state on
// this many threads (nothing else runs then).
constexpr int kConversionThreads = 2;

// Prints "42.0 %  RTF 3.1x  ETA 12 s" lines: in place on a terminal, else every
// tenth of the input.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool enabled)
      : enabled_(enabled), on_terminal_(::isatty(STDERR_FILENO) != 0) {}

  void Update(double fraction, double data_seconds, double wall_seconds) {
    if (!enabled_) return;
    const int tenth = static_cast<int>(fraction * 10.);
    const bool due = on_terminal_
                         ? wall_seconds - last_print_s_ >= kTerminalPeriodS
                         : tenth > last_tenth_;
    if (!due) return;
    last_print_s_ = wall_seconds;
    last_tenth_ = tenth;
    const double rtf = wall_seconds > 0. ? data_seconds / wall_seconds : 0.;
    // Extrapolated from the first messages, the ETA would be hours.
    const std::string eta =
        fraction >= kMinFractionForEta
            ? absl::StrFormat("%.0f s",
                              wall_seconds * (1. - fraction) / fraction)
            : std::string("-");
    std::fprintf(stderr, "%s%5.1f %%  real-time factor %.1fx  ETA %s%s",
                 on_terminal_ ? "\r" : "", 100. * fraction, rtf, eta.c_str(),
                 on_terminal_ ? "   " : "\n");
    std::fflush(stderr);
  }

  void Finish() {
    if (enabled_ && on_terminal_) std::fprintf(stderr, "\n");
  }

 private:
  static constexpr double kTerminalPeriodS = 0.5;
  static constexpr double kMinFractionForEta = 0.01;
  const bool enabled_;
  const bool on_terminal_;
  double last_print_s_ = -1.;
  int last_tenth_ = -1;
};

// The session's metadata (see OfflineRunOptions).
proto::SessionMetadata MakeSession(const proto::ThermalSlamOptions& options,
                                   const OfflineRunOptions& run_options,
                                   const std::string& loaded_site_name,
                                   std::optional<common::Time> first_time,
                                   common::Time last_time) {
  proto::SessionMetadata session;
  std::string site_name = run_options.site_name;
  if (site_name.empty()) site_name = loaded_site_name;
  if (site_name.empty() && !run_options.inputs.empty()) {
    site_name = std::filesystem::path(run_options.inputs.front()).stem();
  }
  session.set_site_name(site_name);
  if (first_time.has_value()) {
    session.set_start_time_ns(common::ToNanoseconds(*first_time));
    session.set_end_time_ns(common::ToNanoseconds(last_time));
  }
  if (run_options.hours_since_pour.has_value()) {
    session.set_hours_since_pour(*run_options.hours_since_pour);
  }
  session.set_robot_name(options.robot_name());
  *session.mutable_sensors() = options.sensors();
  for (const std::string& input : run_options.inputs) session.add_inputs(input);
  return session;
}

}  // namespace

absl::StatusOr<OfflineRunResult> RunOffline(
    const proto::ThermalSlamOptions& options,
    const OfflineRunOptions& run_options) {
  // Before anything is built: a bad value is an error naming its key.
  if (absl::Status status = app::ValidateThermalSlamOptions(options);
      !status.ok()) {
    return status;
  }
  std::error_code error;
  std::filesystem::create_directories(run_options.output_dir, error);
  if (error) {
    return absl::UnavailableError(absl::StrCat("cannot create output folder ",
                                               run_options.output_dir, ": ",
                                               error.message()));
  }
  io::RegisterBuiltinSources();
  absl::StatusOr<std::unique_ptr<sensor::SensorSource>> source =
      sensor::CreateSensorSource(options, run_options.inputs);
  if (!source.ok()) return source.status();

  OfflineRunResult result;
  // The thermal plugin (declared first: it outlives the map builder).
  std::unique_ptr<thermal::ThermalPlugin> thermal_plugin;
  if (options.thermal().enabled()) {
    absl::StatusOr<std::unique_ptr<thermal::ThermalPlugin>> plugin =
        thermal::ThermalPlugin::Create(options);
    if (!plugin.ok()) return plugin.status();
    thermal_plugin = std::move(*plugin);
  }
  // Freed once its state is saved (before the state file is assembled).
  auto map_builder = std::make_unique<mapping::MapBuilder>(options);
  state::SavedState loaded;
  if (!run_options.load_state.empty()) {
    const auto load_start = std::chrono::steady_clock::now();
    absl::StatusOr<state::SavedState> read =
        state::ReadStateFile(run_options.load_state);
    if (!read.ok()) return read.status();
    loaded = std::move(*read);
    absl::Status status =
        state::LoadIntoMapBuilder(loaded, /*freeze=*/true, map_builder.get());
    if (!status.ok()) {
      return absl::InvalidArgumentError(absl::StrCat(
          run_options.load_state, ": cannot load: ", status.message()));
    }
    result.state_load_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                      load_start)
            .count();
  } else if (run_options.localize_only) {
    return absl::InvalidArgumentError(
        "--localize_only needs a map to localise in (--load_state=FILE)");
  }
  if (thermal_plugin != nullptr) {
    map_builder->AddObserver(thermal_plugin.get());
    map_builder->pose_graph()->AddResidualProvider(thermal_plugin.get());
    if (options.thermal().odometry().enabled()) {
      map_builder->SetLocalPoseRefiner(thermal_plugin.get());
    }
  }
  const int trajectory_id = map_builder->AddTrajectoryBuilder(
      options.sensors(), nullptr, run_options.localize_only);
  result.trajectory_id = trajectory_id;

  const auto wall_start = std::chrono::steady_clock::now();
  const auto wall_seconds = [&wall_start]() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                         wall_start)
        .count();
  };
  ProgressPrinter progress(run_options.show_progress);
  std::optional<common::Time> first_time;
  common::Time last_time;
  for (;;) {
    absl::StatusOr<std::optional<sensor::SensorMessage>> message =
        (*source)->Next();
    if (!message.ok()) {
      result.input_status = message.status();
      break;
    }
    if (!message->has_value()) break;
    const common::Time time = sensor::GetTime(**message);
    if (!first_time.has_value()) first_time = time;
    last_time = std::max(last_time, time);
    map_builder->AddSensorData(trajectory_id, **message);
    progress.Update((*source)->Progress(),
                    common::ToSeconds(last_time - *first_time), wall_seconds());
  }
  map_builder->FinishTrajectory(trajectory_id);
  if (thermal_plugin != nullptr) thermal_plugin->Flush();
  map_builder->RunFinalOptimization();
  progress.Finish();
  result.wall_time_s = wall_seconds();
  if (first_time.has_value()) {
    result.data_duration_s = common::ToSeconds(last_time - *first_time);
  }
  result.report = (*source)->report();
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
    const thermal::ThermalMap fused = thermal::FuseThermalClouds(
        new_clouds, state::NodeGlobalPoses(pose_graph.nodes),
        options.thermal().map());
    renderer.join();
    if (!free_space.ok()) return free_space.status();
    occupancy = std::move(*free_space);
    thermal::ThermalMapBuildResult built = thermal::FinishThermalMap(
        fused, options.thermal(),
        occupancy.has_value() ? &*occupancy : nullptr);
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
  }
  state::SavedState saved = state::CollectState(
      options,
      MakeSession(options, run_options, loaded.session.site_name(), first_time,
                  last_time),
      pose_graph, loaded.thermal_clouds, /*new_clouds=*/{}, thermal_map);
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

  const std::filesystem::path out(run_options.output_dir);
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
                                  saved, run_options.output_dir,
                                  occupancy.has_value() ? &*occupancy : nullptr)
                            : poses.status();
  state_writer.join();
  if (!state_status.ok()) return state_status;
  if (!status.ok()) return status;
  result.state_file_bytes = std::filesystem::file_size(state_path, error);
  result.trajectory = std::move(*poses);
  return result;
}

}  // namespace thermal_slam
