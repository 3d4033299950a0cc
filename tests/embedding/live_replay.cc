// An example host program for live use (docs/embedding.md, "Live use"): it
// plays a recording (an MCAP file, a ROS bag, ...) back at its recorded speed
// as a robot's drivers would deliver it, pushes every message to a LiveSlam
// from its own loop, prints each pose as it comes out with its latency (wall
// time from the scan's push to its pose), and at the end writes what
// `thermal_slam run` writes and the latency summary.
//
// Usage: live_replay INPUT OUTPUT_DIR [--as_fast_as_possible]
//                    [--configuration_basename=sim_robot.lua] [--quiet]
//   --as_fast_as_possible  push each message as soon as it is read (tests)
//   --quiet                no line per pose, only the summary
// Prints "pose STAMP local X Y YAW map X Y YAW [node N] latency MS ms" per
// matched scan and ends with "latency: N scans, median MS ms, p99 MS ms, max
// MS ms". Exit 1 if a step fails; rejected messages are printed and skipped.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "common/lua_configuration.h"
#include "common/rigid_transform.h"
#include "common/time.h"
#include "io/builtin_sources.h"
#include "proto/thermal_slam_options.pb.h"
#include "sensor/sensor_message.h"
#include "sensor/sensor_source.h"
#include "thermal_slam/live/live_slam.h"

namespace {

namespace common = thermal_slam::common;
namespace sensor = thermal_slam::sensor;
using thermal_slam::LivePose;
using thermal_slam::LiveSlam;
using thermal_slam::LiveSlamOptions;
using Clock = std::chrono::steady_clock;

struct Arguments {
  std::string input;
  std::string output_dir;
  std::string configuration_basename = "sim_robot.lua";
  bool as_fast_as_possible = false;
  bool quiet = false;
};

double Yaw(const common::Rigid3d& pose) {
  const Eigen::Vector3d x = pose.rotation() * Eigen::Vector3d::UnitX();
  return std::atan2(x.y(), x.x());
}

// The q-quantile (0 <= q <= 1) of 'values', nearest rank.
double Quantile(std::vector<double> values, const double q) {
  if (values.empty()) return 0.;
  std::sort(values.begin(), values.end());
  const size_t rank =
      static_cast<size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

absl::Status Run(const Arguments& arguments) {
  const common::ConfigurationFileResolver resolver(
      {THERMAL_SLAM_CONFIGURATION_DIR});
  thermal_slam::proto::ThermalSlamOptions options;
  absl::Status status = common::LoadLuaConfiguration(
      resolver, arguments.configuration_basename, &options);
  if (!status.ok()) return status;

  // The "drivers": the shipped readers, picked by the input's name.
  thermal_slam::io::RegisterBuiltinSources();
  absl::StatusOr<std::unique_ptr<sensor::SensorSource>> source =
      sensor::CreateSensorSource(options, {arguments.input});
  if (!source.ok()) return source.status();

  std::vector<double> latencies_ms;
  LiveSlamOptions live_options;
  live_options.inputs = {arguments.input};
  // Runs on this thread inside Push (or Finish): keep it short.
  live_options.pose_callback = [&](const LivePose& pose) {
    latencies_ms.push_back(1e3 * pose.latency_s);
    if (arguments.quiet) return;
    const common::Rigid3d& local = pose.local_pose;
    const common::Rigid3d& map = pose.global_pose;
    std::printf("pose %.6f local %.4f %.4f %.4f map %.4f %.4f %.4f",
                common::ToSeconds(pose.time), local.translation().x(),
                local.translation().y(), Yaw(local), map.translation().x(),
                map.translation().y(), Yaw(map));
    if (pose.node_id.has_value()) {
      std::printf(" node %d", pose.node_id->node_index);
    }
    std::printf(" latency %.2f ms\n", 1e3 * pose.latency_s);
  };
  absl::StatusOr<std::unique_ptr<LiveSlam>> slam =
      LiveSlam::Create(options, live_options);
  if (!slam.ok()) return slam.status();

  // Message i is pushed at wall_start + (stamp_i - stamp_0): the recording's
  // own pace (its stamps are when the drivers published).
  std::optional<common::Time> first_stamp;
  Clock::time_point wall_start;
  int64_t num_pushed = 0, num_rejected = 0;
  for (;;) {
    absl::StatusOr<std::optional<sensor::SensorMessage>> message =
        (*source)->Next();
    if (!message.ok()) {
      std::cerr << "live_replay: reading stopped: " << message.status() << "\n";
      break;
    }
    if (!message->has_value()) break;
    const common::Time stamp = sensor::GetTime(**message);
    if (!first_stamp.has_value()) {
      first_stamp = stamp;
      wall_start = Clock::now();
    }
    if (!arguments.as_fast_as_possible && stamp > *first_stamp) {
      std::this_thread::sleep_until(
          wall_start +
          std::chrono::duration_cast<Clock::duration>(stamp - *first_stamp));
    }
    status = (*slam)->Push(std::move(**message));
    ++num_pushed;
    if (!status.ok()) {
      ++num_rejected;
      std::cerr << "live_replay: rejected: " << status << "\n";
    }
  }
  absl::StatusOr<thermal_slam::SessionResult> result =
      (*slam)->Finish(arguments.output_dir);
  if (!result.ok()) return result.status();
  std::printf(
      "pushed %lld messages (%lld rejected) over %.1f s of data; %d scans "
      "matched, %d nodes, %d loop closures; wrote %s/trajectory.tum\n",
      static_cast<long long>(num_pushed), static_cast<long long>(num_rejected),
      result->data_duration_s, result->num_scans, result->num_nodes,
      result->num_loop_closures, arguments.output_dir.c_str());
  std::printf("latency: %zu scans, median %.2f ms, p99 %.2f ms, max %.2f ms\n",
              latencies_ms.size(), Quantile(latencies_ms, 0.5),
              Quantile(latencies_ms, 0.99), Quantile(latencies_ms, 1.));
  if (latencies_ms.empty()) {
    return absl::InternalError("no scan was matched");
  }
  return absl::OkStatus();
}

}  // namespace

int main(int argc, char** argv) {
  Arguments arguments;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    const std::string basename_flag = "--configuration_basename=";
    if (argument == "--as_fast_as_possible") {
      arguments.as_fast_as_possible = true;
    } else if (argument == "--quiet") {
      arguments.quiet = true;
    } else if (argument.rfind(basename_flag, 0) == 0) {
      arguments.configuration_basename = argument.substr(basename_flag.size());
    } else if (argument.rfind("--", 0) == 0) {
      std::cerr << "live_replay: unknown flag " << argument << "\n";
      return 1;
    } else {
      positional.push_back(argument);
    }
  }
  if (positional.size() != 2) {
    std::cerr << "usage: " << argv[0]
              << " INPUT OUTPUT_DIR [--as_fast_as_possible]"
                 " [--configuration_basename=ROBOT.lua] [--quiet]\n";
    return 1;
  }
  arguments.input = positional[0];
  arguments.output_dir = positional[1];
  const absl::Status status = Run(arguments);
  if (!status.ok()) {
    std::cerr << "live_replay: " << status << "\n";
    return 1;
  }
  return 0;
}
