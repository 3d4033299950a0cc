// Reading speed of a sensor source: every message of the inputs through
// sensor::CreateSensorSource (decoding and conversion included, no SLAM).
// Prints one line per repeat and the median:
//   source_read_benchmark INPUT [REPEATS] [CONTENT_BYTES]
// INPUT: a ROS 1 bag, an MCAP file or a rosbag2 folder (the source is chosen
// by the input, with the topics of configuration_files/sim_robot.lua).
// CONTENT_BYTES (default: INPUT's size) is the size the MB/s are counted
// against, so that formats of different file sizes compare on one content.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "io/builtin_sources.h"
#include "sensor/sensor_source.h"

namespace {

uint64_t InputSize(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_directory(path, error)) {
    return std::filesystem::file_size(path, error);
  }
  uint64_t size = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(path, error)) {
    if (entry.is_regular_file()) size += entry.file_size();
  }
  return size;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s INPUT [REPEATS] [CONTENT_BYTES]\n",
                 argv[0]);
    return 2;
  }
  const std::string input = argv[1];
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  const uint64_t file_bytes = InputSize(input);
  const uint64_t content_bytes =
      argc > 3 ? std::strtoull(argv[3], nullptr, 10) : file_bytes;
  thermal_slam::proto::ThermalSlamOptions options;
  auto* sensors = options.mutable_sensors();
  sensors->mutable_laser()->set_topic("/scan");
  sensors->mutable_laser()->set_min_range(0.1);
  sensors->mutable_laser()->set_max_range(30.);
  sensors->mutable_imu()->set_topic("/imu");
  sensors->mutable_thermal_camera()->set_image_topic("/thermal/image_raw");
  sensors->mutable_thermal_camera()->set_camera_info_topic(
      "/thermal/camera_info");
  options.mutable_source()->set_type("rosbag");
  options.mutable_source()->mutable_rosbag()->set_ignore_unknown_topics(true);
  options.mutable_source()->mutable_rosbag()->set_orientation_norm_tolerance(
      0.01);
  thermal_slam::io::RegisterBuiltinSources();
  std::vector<double> seconds;
  int64_t messages = 0;
  for (int repeat = 0; repeat < repeats; ++repeat) {
    const auto start = std::chrono::steady_clock::now();
    auto source = thermal_slam::sensor::CreateSensorSource(options, {input});
    if (!source.ok()) {
      std::fprintf(stderr, "%s\n",
                   std::string(source.status().message()).c_str());
      return 1;
    }
    messages = 0;
    for (;;) {
      auto next = (*source)->Next();
      if (!next.ok()) {
        std::fprintf(stderr, "%s\n",
                     std::string(next.status().message()).c_str());
        return 1;
      }
      if (!next->has_value()) break;
      ++messages;
    }
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count());
    std::printf("  run %d: %.3f s\n", repeat + 1, seconds.back());
  }
  std::sort(seconds.begin(), seconds.end());
  const double median = seconds[seconds.size() / 2];
  std::printf(
      "%s: %lld messages, file %.1f MB, median of %d: %.3f s = %.1f MB/s of "
      "file, %.1f MB/s of content (%.1f MB), %.0f messages/s\n",
      input.c_str(), static_cast<long long>(messages), file_bytes / 1e6,
      repeats, median, file_bytes / 1e6 / median, content_bytes / 1e6 / median,
      content_bytes / 1e6, messages / median);
  return 0;
}
