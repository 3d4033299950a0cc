#include "thermal_slam/app/simulate_command.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/lua_configuration.h"
#include "gflags/gflags.h"
#include "google/protobuf/text_format.h"
#include "io/atomic_file.h"
#include "io/ply_writer.h"
#include "io/ros2_bag_writer.h"
#include "io/rosbag_writer.h"
#include "io/tum_trajectory.h"
#include "sensor/simulation/scenario.h"
#include "sensor/simulation/simulator.h"
#include "thermal_slam/app/configuration_flags.h"

DEFINE_string(
    scenario, "",
    "simulate: scenario name (configuration_files/scenarios/NAME.lua, "
    "--configuration_directory searched first) or path to a .lua file.");
DEFINE_uint64(seed, 0,
              "simulate: seed of the sensor noise (the site is the same for "
              "every seed).");
DEFINE_string(
    output_dir, "",
    "simulate: directory for NAME.bag, ground_truth.tum and wall_truth.ply.");
DEFINE_double(
    duration_s, 0.,
    "simulate: length of the recording in seconds (default: the scenario's).");
DEFINE_int32(simulation_threads, 2,
             "simulate: worker threads for ray casting (0: none); the output "
             "does not depend on it.");
DEFINE_double(
    hours_since_pour, 0.,
    "simulate: hours since the concrete was poured (default: the scenario's); "
    "the run starts that much later and sees the site's later thermal state.");

DEFINE_string(format, "ros1",
              "simulate: the recording's format: ros1 (NAME.bag), mcap "
              "(NAME.mcap, ROS 2 messages, zstd chunks) or db3 (the rosbag2 "
              "folder NAME/ with NAME_0.db3 and metadata.yaml).");

DEFINE_int32(start_waypoint, 0,
             "simulate: the robot starts at this waypoint of the scenario's "
             "path (0-based) and drives the rest of it (default: the "
             "scenario's); sessions that start from different places.");

namespace thermal_slam {
namespace app {
namespace {

using sensor::simulation::SimulatedLaserScan;

// Writes the sensor streams into the bag and keeps the ground truth. Writer:
// io::RosbagWriter or io::Ros2BagWriter (the same methods).
template <typename Writer>
class BagSink : public sensor::simulation::SimulationSink {
 public:
  BagSink(Writer* writer, const proto::SimTopicsOptions& topics)
      : writer_(writer), topics_(topics) {}

  absl::Status OnLaserScan(const SimulatedLaserScan& scan) override {
    return writer_->WriteLaserScan(topics_.laser(), scan);
  }
  absl::Status OnImu(const sensor::ImuData& imu) override {
    return writer_->WriteImu(topics_.imu(), imu);
  }
  absl::Status OnThermalImage(
      const sensor::ThermalImage& image,
      const sensor::CameraCalibration& calibration) override {
    const absl::Status status =
        writer_->WriteThermalImage(topics_.thermal_image(), image);
    if (!status.ok()) return status;
    return writer_->WriteCameraInfo(topics_.thermal_camera_info(), calibration);
  }
  absl::Status OnGroundTruth(common::Time time,
                             const common::Rigid3d& world_from_laser) override {
    poses.push_back(io::TimedPose{time, world_from_laser});
    return absl::OkStatus();
  }

  std::vector<io::TimedPose> poses;

 private:
  Writer* writer_;
  const proto::SimTopicsOptions& topics_;
};

// Runs the simulation into 'writer' and closes it; the ground truth poses.
template <typename Writer>
absl::StatusOr<std::vector<io::TimedPose>> Record(
    sensor::simulation::Simulator* simulator,
    const proto::SimTopicsOptions& topics, Writer* writer) {
  BagSink<Writer> sink(writer, topics);
  absl::Status status = simulator->Run(&sink);
  if (!status.ok()) return status;
  status = writer->Close();
  if (!status.ok()) return status;
  return std::move(sink.poses);
}

}  // namespace

absl::StatusOr<SimulationFormat> ParseSimulationFormat(
    const std::string& name) {
  if (name == "ros1") return SimulationFormat::kRos1;
  if (name == "mcap") return SimulationFormat::kMcap;
  if (name == "db3") return SimulationFormat::kDb3;
  return absl::InvalidArgumentError(
      absl::StrCat("--format=", name, ": expected ros1, mcap or db3"));
}

absl::StatusOr<SimulationSummary> Simulate(
    const proto::SimulationOptions& options, uint64_t seed,
    const std::string& output_dir, int num_threads, SimulationFormat format) {
  const auto start = std::chrono::steady_clock::now();
  std::error_code error;
  std::filesystem::create_directories(output_dir, error);
  if (error) {
    return absl::UnavailableError(absl::StrCat(
        "cannot create --output_dir '", output_dir, "': ", error.message()));
  }
  absl::StatusOr<std::unique_ptr<sensor::simulation::Simulator>> simulator =
      sensor::simulation::Simulator::Create(options, seed, num_threads);
  if (!simulator.ok()) return simulator.status();
  SimulationSummary summary;
  const std::filesystem::path directory(output_dir);
  switch (format) {
    case SimulationFormat::kRos1:
      summary.bag_path = (directory / (options.name() + ".bag")).string();
      break;
    case SimulationFormat::kMcap:
      summary.bag_path = (directory / (options.name() + ".mcap")).string();
      break;
    case SimulationFormat::kDb3:
      summary.bag_path = (directory / options.name()).string();
      std::filesystem::remove_all(summary.bag_path, error);
      break;
  }
  summary.ground_truth_path = (directory / "ground_truth.tum").string();
  summary.wall_truth_path = (directory / "wall_truth.ply").string();
  absl::StatusOr<std::vector<io::TimedPose>> poses;
  if (format == SimulationFormat::kRos1) {
    absl::StatusOr<std::unique_ptr<io::RosbagWriter>> writer =
        io::RosbagWriter::Open(summary.bag_path,
                               io::RosbagWriter::Compression::kNone);
    if (!writer.ok()) return writer.status();
    poses = Record(simulator->get(), options.topics(), writer->get());
  } else {
    absl::StatusOr<std::unique_ptr<io::Ros2BagWriter>> writer =
        io::Ros2BagWriter::Open(summary.bag_path,
                                format == SimulationFormat::kMcap
                                    ? io::Ros2BagWriter::Format::kMcap
                                    : io::Ros2BagWriter::Format::kDb3);
    if (!writer.ok()) return writer.status();
    poses = Record(simulator->get(), options.topics(), writer->get());
  }
  if (!poses.ok()) return poses.status();
  absl::Status status =
      io::WriteTumTrajectory(summary.ground_truth_path, *poses);
  if (!status.ok()) return status;

  const std::vector<sensor::simulation::WallTruthPoint> truth =
      (*simulator)
          ->SampleFaces((*simulator)->SeenConcreteFaces(),
                        options.wall_truth_spacing());
  std::vector<float> x, y, z, temperature, age_hours;
  for (const auto& point : truth) {
    x.push_back(point.position.x());
    y.push_back(point.position.y());
    z.push_back(point.position.z());
    temperature.push_back(point.temperature);
    age_hours.push_back(point.age_hours);
  }
  io::PlyVertices vertices;
  for (const absl::Status& added :
       {vertices.AddFloatProperty("x", std::move(x)),
        vertices.AddFloatProperty("y", std::move(y)),
        vertices.AddFloatProperty("z", std::move(z)),
        vertices.AddFloatProperty("temperature", std::move(temperature)),
        vertices.AddFloatProperty("age_hours", std::move(age_hours))}) {
    if (!added.ok()) return added;
  }
  status = io::WritePly(
      summary.wall_truth_path, vertices,
      absl::StrFormat(
          "thermal_slam simulate: true wall temperature (degC) of scenario "
          "%s at %g h since pour, every %g m",
          options.name(), options.hours_since_pour(),
          options.wall_truth_spacing()));
  if (!status.ok()) return status;
  // The resolved scenario: what made this data, and (with age_hours) the
  // hydration model that gives the truth at other ages.
  std::string scenario_text;
  google::protobuf::TextFormat::PrintToString(options, &scenario_text);
  status = io::WriteFileAtomically(
      (std::filesystem::path(output_dir) / "scenario.pbtxt").string(),
      scenario_text);
  if (!status.ok()) return status;

  const auto& counts = (*simulator)->counts();
  summary.laser_scans = counts.laser_scans;
  summary.imu_readings = counts.imu_readings;
  summary.thermal_images = counts.thermal_images;
  summary.ground_truth_poses = counts.ground_truth_poses;
  summary.wall_truth_points = static_cast<int64_t>(truth.size());
  summary.duration_s = options.duration_s();
  summary.path_length_m = (*simulator)->trajectory().length();
  summary.path_duration_s = (*simulator)->trajectory().duration();
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return summary;
}

int RunSimulateCommand(const std::vector<std::string>& arguments) {
  if (!arguments.empty()) {
    std::cerr << "simulate takes no positional arguments (got '" << arguments[0]
              << "')\n";
    return 1;
  }
  if (FLAGS_output_dir.empty()) {
    std::cerr << "--output_dir is required\n";
    return 1;
  }
  const common::ConfigurationFileResolver resolver =
      common::MakeConfigurationFileResolver(FLAGS_configuration_directory);
  absl::StatusOr<proto::SimulationOptions> options =
      sensor::simulation::LoadScenario(resolver, FLAGS_scenario);
  if (!options.ok()) {
    std::cerr << options.status().message() << "\n";
    return 1;
  }
  if (!gflags::GetCommandLineFlagInfoOrDie("duration_s").is_default) {
    if (!(FLAGS_duration_s > 0.) || !std::isfinite(FLAGS_duration_s)) {
      std::cerr << "--duration_s must be > 0 (got " << FLAGS_duration_s
                << ")\n";
      return 1;
    }
    options->set_duration_s(FLAGS_duration_s);
  }
  if (!gflags::GetCommandLineFlagInfoOrDie("hours_since_pour").is_default) {
    if (!std::isfinite(FLAGS_hours_since_pour)) {
      std::cerr << "--hours_since_pour must be a finite number\n";
      return 1;
    }
    options->set_hours_since_pour(FLAGS_hours_since_pour);
  }
  if (!gflags::GetCommandLineFlagInfoOrDie("start_waypoint").is_default) {
    options->mutable_trajectory()->set_start_waypoint(FLAGS_start_waypoint);
    const absl::Status valid = sensor::simulation::ValidateScenario(*options);
    if (!valid.ok()) {
      std::cerr << "--start_waypoint: " << valid.message() << "\n";
      return 1;
    }
  }
  const absl::StatusOr<SimulationFormat> format =
      ParseSimulationFormat(FLAGS_format);
  if (!format.ok()) {
    std::cerr << format.status().message() << "\n";
    return 1;
  }
  const absl::StatusOr<SimulationSummary> summary =
      Simulate(*options, FLAGS_seed, FLAGS_output_dir,
               std::max(0, FLAGS_simulation_threads), *format);
  if (!summary.ok()) {
    std::cerr << summary.status().message() << "\n";
    return 1;
  }
  std::cout << absl::StrFormat(
      "scenario %s, seed %d, %.1f h since pour: %.1f s of data, path %.1f m "
      "(driven in %.1f s)\n"
      "  %s: %d scans, %d IMU readings, %d thermal images (+ camera info)\n"
      "  %s: %d poses\n"
      "  %s: %d wall samples\n"
      "  wall time %.1f s (%.1fx real time)\n",
      options->name(), FLAGS_seed, options->hours_since_pour(),
      summary->duration_s, summary->path_length_m, summary->path_duration_s,
      summary->bag_path, summary->laser_scans, summary->imu_readings,
      summary->thermal_images, summary->ground_truth_path,
      summary->ground_truth_poses, summary->wall_truth_path,
      summary->wall_truth_points, summary->wall_time_s,
      summary->duration_s / std::max(summary->wall_time_s, 1e-9));
  return 0;
}

}  // namespace app
}  // namespace thermal_slam
