#include "thermal_slam/offline_run.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "glog/logging.h"
#include "io/builtin_sources.h"
#include "io/image_writer.h"
#include "io/tum_trajectory.h"
#include "mapping/map_builder.h"
#include "sensor/sensor_source.h"
#include "thermal_slam/map_rendering.h"
#include "thermal_slam/thermal/thermal_map_builder.h"
#include "thermal_slam/thermal/thermal_plugin.h"

namespace thermal_slam {
namespace {

// What the run keeps of every matched scan.
struct ScanRecord {
  common::Time time;
  common::Rigid3d local_pose;
  std::optional<mapping::NodeId> node_id;
};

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
    const double eta =
        fraction > 0. ? wall_seconds * (1. - fraction) / fraction : 0.;
    std::fprintf(stderr, "%s%5.1f %%  real-time factor %.1fx  ETA %.0f s%s",
                 on_terminal_ ? "\r" : "", 100. * fraction, rtf, eta,
                 on_terminal_ ? "   " : "\n");
    std::fflush(stderr);
  }

  void Finish() {
    if (enabled_ && on_terminal_) std::fprintf(stderr, "\n");
  }

 private:
  static constexpr double kTerminalPeriodS = 0.5;
  const bool enabled_;
  const bool on_terminal_;
  double last_print_s_ = -1.;
  int last_tenth_ = -1;
};

// The map-frame pose of every scan: a node's optimised pose, or for a scan the
// motion filter dropped, the nearest node's pose moved by the local motion
// between them.
std::vector<io::TimedPose> ScanPosesInMap(
    const std::vector<ScanRecord>& scans,
    const std::map<mapping::NodeId, mapping::TrajectoryNode>& nodes) {
  std::vector<std::pair<common::Time, const mapping::TrajectoryNode*>>
      node_times;
  for (const auto& [id, node] : nodes)
    node_times.emplace_back(node.time(), &node);
  std::sort(node_times.begin(), node_times.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<io::TimedPose> poses;
  if (node_times.empty()) return poses;
  poses.reserve(scans.size());
  for (const ScanRecord& scan : scans) {
    if (scan.node_id.has_value()) {
      const auto it = nodes.find(*scan.node_id);
      if (it != nodes.end()) {
        poses.push_back(io::TimedPose{scan.time, it->second.global_pose});
        continue;
      }
    }
    auto it = std::lower_bound(
        node_times.begin(), node_times.end(), scan.time,
        [](const auto& entry, common::Time t) { return entry.first < t; });
    if (it == node_times.end()) {
      it = std::prev(it);
    } else if (it != node_times.begin() &&
               scan.time - std::prev(it)->first < it->first - scan.time) {
      it = std::prev(it);
    }
    const mapping::TrajectoryNode& node = *it->second;
    poses.push_back(io::TimedPose{
        scan.time, node.global_pose * node.constant_data->local_pose.inverse() *
                       scan.local_pose});
  }
  return poses;
}

}  // namespace

absl::StatusOr<OfflineRunResult> RunOffline(
    const proto::ThermalSlamOptions& options,
    const OfflineRunOptions& run_options) {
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
  std::vector<ScanRecord> scans;
  std::map<mapping::NodeId, sensor::RangeData> node_range_data;
  // The thermal plugin (declared first: it outlives the map builder).
  std::unique_ptr<thermal::ThermalPlugin> thermal_plugin;
  if (options.thermal().enabled()) {
    absl::StatusOr<std::unique_ptr<thermal::ThermalPlugin>> plugin =
        thermal::ThermalPlugin::Create(options);
    if (!plugin.ok()) return plugin.status();
    thermal_plugin = std::move(*plugin);
  }
  mapping::MapBuilder map_builder(options);
  if (thermal_plugin != nullptr) {
    map_builder.AddObserver(thermal_plugin.get());
    map_builder.pose_graph()->AddResidualProvider(thermal_plugin.get());
  }
  const int trajectory_id = map_builder.AddTrajectoryBuilder(
      options.sensors(),
      [&](int,
          const mapping::LocalTrajectoryBuilder2D::MatchingResult& matching,
          std::optional<mapping::NodeId> node_id) {
        scans.push_back(ScanRecord{
            matching.time, common::Rigid3d::FromRigid2(matching.local_pose),
            node_id});
        if (node_id.has_value())
          node_range_data[*node_id] = matching.range_data_in_local;
      });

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
    map_builder.AddSensorData(trajectory_id, **message);
    progress.Update((*source)->Progress(),
                    common::ToSeconds(last_time - *first_time), wall_seconds());
  }
  map_builder.FinishTrajectory(trajectory_id);
  if (thermal_plugin != nullptr) thermal_plugin->Flush();
  map_builder.RunFinalOptimization();
  progress.Finish();
  result.wall_time_s = wall_seconds();
  if (first_time.has_value()) {
    result.data_duration_s = common::ToSeconds(last_time - *first_time);
  }
  result.report = (*source)->report();

  const std::map<mapping::NodeId, mapping::TrajectoryNode> nodes =
      map_builder.pose_graph()->GetTrajectoryNodes();
  result.num_scans = static_cast<int>(scans.size());
  result.num_nodes = static_cast<int>(nodes.size());
  for (const mapping::Constraint& constraint :
       map_builder.pose_graph()->constraints()) {
    ++result.num_constraints;
    if (constraint.tag == mapping::Constraint::INTER_SUBMAP)
      ++result.num_loop_closures;
  }
  result.trajectory = ScanPosesInMap(scans, nodes);

  // Outputs.
  const std::filesystem::path out(run_options.output_dir);
  absl::Status status = io::WriteTumTrajectory(
      (out / "trajectory.tum").string(), result.trajectory);
  if (!status.ok()) return status;

  std::vector<PlacedScan> placed;
  std::vector<Eigen::Vector2d> path;
  for (const auto& [id, node] : nodes) {
    const auto it = node_range_data.find(id);
    if (it == node_range_data.end()) continue;
    placed.push_back(PlacedScan{node.constant_data->local_pose,
                                node.global_pose, it->second});
  }
  for (const io::TimedPose& pose : result.trajectory) {
    path.push_back(pose.pose.translation().head<2>());
  }
  const OccupancyImage map =
      RenderOccupancy(placed, options.trajectory_builder().submaps());
  status = io::WritePng((out / "map.png").string(), DrawTrajectory(map, path));
  if (!status.ok()) return status;
  status = io::WriteRosMap((out / "map").string(), map.pixels, map.resolution,
                           map.origin);
  if (!status.ok()) return status;
  if (thermal_plugin != nullptr) {
    status = thermal::WriteThermalRunOutputs(
        *thermal_plugin, nodes, options.sensors().laser_height_above_floor(),
        run_options.output_dir);
    if (!status.ok()) return status;
  }
  return result;
}

}  // namespace thermal_slam
