// An example host program that embeds ThermalSLAM through the installed
// package only (docs/embedding.md): it loads the robot's Lua file, simulates a
// short run of a construction site with the simulator library, feeds every
// message to the map builder from its own loop, receives local SLAM results
// through the callback, runs the final optimisation, reads the thermal map and
// saves a state file.
//
// Usage: host OUTPUT_DIR [DURATION_S]
// Writes OUTPUT_DIR/thermal_map.ply and OUTPUT_DIR/host.state (read back to
// check it); exit 1 with a message if any step fails or the result is not
// plausible.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "common/lua_configuration.h"
#include "common/rigid_transform.h"
#include "common/time.h"
#include "common/version.h"
#include "io/tum_trajectory.h"
#include "mapping/map_builder.h"
#include "mapping/map_frame.h"
#include "mapping/pose_graph_state.h"
#include "proto/state.pb.h"
#include "proto/thermal_slam_options.pb.h"
#include "sensor/sensor_message.h"
#include "sensor/simulation/laser_model.h"
#include "sensor/simulation/scenario.h"
#include "sensor/simulation/simulator.h"
#include "thermal_slam/map_rendering.h"
#include "thermal_slam/state/state_builder.h"
#include "thermal_slam/state/state_file.h"
#include "thermal_slam/thermal/thermal_map.h"
#include "thermal_slam/thermal/thermal_map_builder.h"
#include "thermal_slam/thermal/thermal_map_export.h"
#include "thermal_slam/thermal/thermal_plugin.h"

namespace {

using thermal_slam::OccupancyImage;
using thermal_slam::common::Rigid3d;
namespace mapping = thermal_slam::mapping;
namespace proto = thermal_slam::proto;
namespace sensor = thermal_slam::sensor;
namespace simulation = thermal_slam::sensor::simulation;
namespace state = thermal_slam::state;
namespace thermal = thermal_slam::thermal;

// The robot, the site and the acceptance limits of this example.
constexpr char kRobot[] = "sim_robot.lua";
constexpr char kScenario[] = "site_floor";
constexpr uint64_t kSeed = 1;
constexpr double kDefaultDurationS = 20.;
// A plausibility check of the data flow, not an accuracy test (those are the
// SLAM tests' job): the estimate must follow the robot (a frozen or garbled
// trajectory has an error of the order of the path length) and the thermal
// map must hold wall points.
constexpr double kMaxErrorPerPathLength = 0.5;
constexpr int kMinThermalMapPoints = 100;
// Map-frame heights of the thermal map (m) may exceed [floor, ceiling] by this
// much.
constexpr double kHeightTolerance = 0.05;

// Hands the simulated sensor data to the map builder, under the topics of the
// robot's sensor setup, as a host's driver loop would.
class MapBuilderFeeder : public simulation::SimulationSink {
 public:
  MapBuilderFeeder(mapping::MapBuilder* builder, int trajectory_id,
                   const proto::SensorSetupOptions& sensors)
      : builder_(builder), trajectory_id_(trajectory_id), sensors_(sensors) {}

  absl::Status OnLaserScan(
      const simulation::SimulatedLaserScan& scan) override {
    Add(sensors_.laser().topic(), simulation::ToLaserScan(scan));
    ++num_messages;
    return absl::OkStatus();
  }
  absl::Status OnImu(const sensor::ImuData& imu) override {
    Add(sensors_.imu().topic(), imu);
    ++num_messages;
    return absl::OkStatus();
  }
  absl::Status OnThermalImage(
      const sensor::ThermalImage& image,
      const sensor::CameraCalibration& calibration) override {
    Add(sensors_.thermal_camera().image_topic(), image);
    Add(sensors_.thermal_camera().camera_info_topic(), calibration);
    num_messages += 2;
    return absl::OkStatus();
  }
  absl::Status OnGroundTruth(thermal_slam::common::Time time,
                             const Rigid3d& world_from_laser) override {
    ground_truth.push_back(thermal_slam::io::TimedPose{time, world_from_laser});
    return absl::OkStatus();
  }

  int64_t num_messages = 0;
  std::optional<thermal_slam::common::Time> first_time;
  thermal_slam::common::Time last_time;
  std::vector<thermal_slam::io::TimedPose> ground_truth;

 private:
  void Add(const std::string& topic, sensor::SensorData data) {
    const thermal_slam::common::Time time = sensor::GetTime(data);
    if (!first_time.has_value()) first_time = time;
    last_time = std::max(last_time, time);
    builder_->AddSensorData(trajectory_id_,
                            sensor::SensorMessage{topic, std::move(data)});
  }

  mapping::MapBuilder* builder_;
  const int trajectory_id_;
  const proto::SensorSetupOptions& sensors_;
};

// How well the optimised node positions follow the true ones, both taken
// relative to the first node: the largest horizontal distance between them and
// the true path length over the same nodes.
struct NodeError {
  double max_error_m = 0.;
  double path_length_m = 0.;
};
NodeError CompareNodes(const std::map<mapping::NodeId, Rigid3d>& estimated,
                       const std::map<mapping::NodeId, Rigid3d>& truth) {
  std::optional<Rigid3d> first_estimated, first_truth, previous_truth;
  NodeError result;
  for (const auto& [id, pose] : estimated) {
    const auto it = truth.find(id);
    if (it == truth.end()) continue;
    if (!first_estimated.has_value()) {
      first_estimated = pose;
      first_truth = it->second;
    }
    if (previous_truth.has_value()) {
      result.path_length_m +=
          (it->second.translation() - previous_truth->translation())
              .head<2>()
              .norm();
    }
    previous_truth = it->second;
    const Eigen::Vector3d a = (first_estimated->inverse() * pose).translation();
    const Eigen::Vector3d b =
        (first_truth->inverse() * it->second).translation();
    result.max_error_m = std::max(result.max_error_m, (a - b).head<2>().norm());
  }
  return result;
}

absl::Status Run(const std::string& output_dir, double duration_s) {
  // Options: the installed configuration files (the package tells where).
  const thermal_slam::common::ConfigurationFileResolver resolver(
      {THERMAL_SLAM_CONFIGURATION_DIR});
  proto::ThermalSlamOptions options;
  absl::Status status =
      thermal_slam::common::LoadLuaConfiguration(resolver, kRobot, &options);
  if (!status.ok()) return status;
  absl::StatusOr<proto::SimulationOptions> scenario =
      simulation::LoadScenario(resolver, kScenario);
  if (!scenario.ok()) return scenario.status();
  scenario->set_duration_s(duration_s);

  // The thermal plugin observes the map builder and adds residuals to its
  // pose graph; it must outlive the map builder.
  absl::StatusOr<std::unique_ptr<thermal::ThermalPlugin>> plugin =
      thermal::ThermalPlugin::Create(options);
  if (!plugin.ok()) return plugin.status();
  mapping::MapBuilder builder(options);
  builder.AddObserver(plugin->get());
  builder.pose_graph()->AddResidualProvider(plugin->get());

  int num_local_results = 0;
  int num_nodes = 0;
  const int trajectory_id = builder.AddTrajectoryBuilder(
      options.sensors(),
      [&](int, const mapping::LocalTrajectoryBuilder2D::MatchingResult&,
          std::optional<mapping::NodeId> node_id) {
        ++num_local_results;
        if (node_id.has_value()) ++num_nodes;
      });

  absl::StatusOr<std::unique_ptr<simulation::Simulator>> simulator =
      simulation::Simulator::Create(*scenario, kSeed, /*num_threads=*/1);
  if (!simulator.ok()) return simulator.status();
  MapBuilderFeeder feeder(&builder, trajectory_id, options.sensors());
  status = (*simulator)->Run(&feeder);
  if (!status.ok()) return status;
  builder.FinishTrajectory(trajectory_id);
  (*plugin)->Flush();
  builder.RunFinalOptimization();

  // The optimised node poses in the map frame (the floor at z = 0, the laser
  // at z = sensors.laser_height_above_floor), the frame of every output; the
  // pose graph's own are planar, in the laser plane.
  const std::map<mapping::NodeId, mapping::TrajectoryNode> nodes =
      builder.pose_graph()->GetTrajectoryNodes();
  std::map<mapping::NodeId, Rigid3d> poses;
  for (const auto& [id, node] : nodes) {
    poses[id] =
        mapping::LaserPlaneToMapFrame(node.global_pose, options.sensors());
  }
  const auto clouds = (*plugin)->clouds();
  const NodeError error = CompareNodes(
      poses, thermal::NodePosesFromGroundTruth(clouds, feeder.ground_truth));
  std::cout << "thermal_slam " << thermal_slam::common::kThermalSlamVersion
            << ": fed " << feeder.num_messages << " messages (" << duration_s
            << " s of " << kScenario << "), " << num_local_results
            << " local results, " << num_nodes << " nodes; max node error "
            << error.max_error_m << " m over a true path of "
            << error.path_length_m << " m\n";
  if (num_local_results == 0 || num_nodes < 2 || error.path_length_m <= 0.) {
    return absl::InternalError("local SLAM produced no trajectory");
  }
  if (!(error.max_error_m <= kMaxErrorPerPathLength * error.path_length_m)) {
    return absl::InternalError(absl::StrCat(
        "the trajectory does not follow the robot: node error ",
        error.max_error_m, " m over a path of ", error.path_length_m, " m"));
  }

  // The saved pose graph has the same map-frame poses.
  const mapping::PoseGraphState graph = builder.SaveState();
  const std::map<mapping::NodeId, Rigid3d> saved_poses =
      state::NodeGlobalPoses(graph.nodes);
  for (const auto& [id, pose] : poses) {
    const auto it = saved_poses.find(id);
    if (it == saved_poses.end() ||
        it->second.translation() != pose.translation()) {
      return absl::InternalError(absl::StrCat(
          "SaveState's pose of node (", id.trajectory_id, ", ", id.node_index,
          ") is not the map-frame pose of the pose graph's"));
    }
  }

  // The thermal map: the plugin's clouds fused at the optimised map-frame
  // poses (heights above the floor), without the points where the final
  // occupancy map is free.
  const absl::StatusOr<std::optional<OccupancyImage>> free_space =
      state::FreeSpaceForThermalMap(graph.nodes, options);
  if (!free_space.ok()) return free_space.status();
  const thermal::ThermalMapBuildResult map = thermal::BuildThermalMap(
      clouds, poses, options.thermal(),
      free_space->has_value() ? &**free_space : nullptr);
  double min_t = INFINITY, max_t = -INFINITY;
  double min_z = INFINITY, max_z = -INFINITY;
  for (const thermal::ThermalMapPoint& point : map.points) {
    min_t = std::min<double>(min_t, point.temperature);
    max_t = std::max<double>(max_t, point.temperature);
    min_z = std::min<double>(min_z, point.position.z());
    max_z = std::max<double>(max_z, point.position.z());
  }
  std::cout << "thermal map: " << map.points.size() << " points from "
            << clouds.size() << " thermal clouds, " << min_t << " to " << max_t
            << " degC, z " << min_z << " to " << max_z << " m\n";
  if (static_cast<int>(map.points.size()) < kMinThermalMapPoints) {
    return absl::InternalError("the thermal map is (almost) empty");
  }
  // Walls extruded from the floor (z = 0) to the ceiling.
  if (!(min_z >= -kHeightTolerance &&
        max_z <=
            options.sensors().floor_to_ceiling_height() + kHeightTolerance)) {
    return absl::InternalError(
        absl::StrCat("the thermal map's heights ", min_z, " to ", max_z,
                     " m are not between the floor (0) and the ceiling (",
                     options.sensors().floor_to_ceiling_height(), " m)"));
  }
  std::filesystem::create_directories(output_dir);
  const std::string ply =
      (std::filesystem::path(output_dir) / "thermal_map.ply").string();
  status =
      thermal::WriteThermalMapPly(ply, map.points, options.thermal().output());
  if (!status.ok()) return status;
  std::cout << "wrote " << ply << "\n";

  // The session as a state file (what `thermal_slam run` saves): the pose
  // graph with the scan poses, the thermal clouds and the thermal map.
  proto::SessionMetadata session;
  session.set_site_name(scenario->name());
  session.set_start_time_ns(
      thermal_slam::common::ToNanoseconds(feeder.first_time.value()));
  session.set_end_time_ns(
      thermal_slam::common::ToNanoseconds(feeder.last_time));
  session.set_hours_since_pour(scenario->hours_since_pour());
  session.set_robot_name(options.robot_name());
  *session.mutable_sensors() = options.sensors();
  session.add_inputs(absl::StrCat("simulated ", kScenario, " seed ", kSeed));
  const state::SavedState saved = state::CollectState(
      options, session, graph, /*loaded_clouds=*/{}, clouds, map.points);
  const std::string state_path =
      (std::filesystem::path(output_dir) / "host.state").string();
  status = state::WriteStateFile(saved, state_path);
  if (!status.ok()) return status;

  // Read it back as a later session would.
  const absl::StatusOr<state::SavedState> read =
      state::ReadStateFile(state_path);
  if (!read.ok()) return read.status();
  if (read->nodes.size() != nodes.size() ||
      read->thermal_clouds.size() != clouds.size() ||
      read->thermal_map.temperature_size() !=
          static_cast<int>(map.points.size())) {
    return absl::InternalError(absl::StrCat(
        state_path, " read back ", read->nodes.size(), " nodes, ",
        read->thermal_clouds.size(), " thermal clouds, ",
        read->thermal_map.temperature_size(), " map points; saved ",
        nodes.size(), ", ", clouds.size(), ", ", map.points.size()));
  }
  std::cout << "wrote " << state_path << " (" << read->nodes.size()
            << " nodes, " << read->submaps.size() << " submaps, "
            << read->thermal_clouds.size() << " thermal clouds, "
            << read->thermal_map.temperature_size()
            << " thermal map points; software "
            << read->header.software_version() << ")\n";
  return absl::OkStatus();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: " << argv[0] << " OUTPUT_DIR [DURATION_S]\n";
    return 1;
  }
  double duration_s = kDefaultDurationS;
  if (argc == 3) {
    char* end = nullptr;
    duration_s = std::strtod(argv[2], &end);
    if (end == argv[2] || *end != '\0' || !(duration_s > 0.) ||
        !std::isfinite(duration_s)) {
      std::cerr << "DURATION_S must be a positive number of seconds (got '"
                << argv[2] << "')\n";
      return 1;
    }
  }
  const absl::Status status = Run(argv[1], duration_s);
  if (!status.ok()) {
    std::cerr << "host: " << status << "\n";
    return 1;
  }
  return 0;
}
