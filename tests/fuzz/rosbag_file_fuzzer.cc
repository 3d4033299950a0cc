// Fuzzes the ROS bag pre-parser (io/rosbag_file.h) and everything a bag goes
// through in a run: the scan of its records, the decompression of every chunk
// found intact, then the bag source (io/rosbag_source.h) with the simulated
// robot's topics, which reads the messages (librosbag for a bag the scan found
// intact, the chunk reader else), decodes and converts them.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "common/lua_configuration.h"
#include "io/rosbag_file.h"
#include "io/rosbag_source.h"
#include "proto/thermal_slam_options.pb.h"
#include "tests/fuzz/fuzz_input_file.h"

namespace {

const thermal_slam::proto::ThermalSlamOptions& Options() {
  static const auto* options = [] {
    auto* options = new thermal_slam::proto::ThermalSlamOptions;
    const absl::Status status = thermal_slam::common::LoadLuaConfiguration(
        thermal_slam::common::MakeConfigurationFileResolver(""),
        "sim_robot.lua", options);
    if (!status.ok()) {
      std::cerr << status << "\n";
      std::abort();
    }
    return options;
  }();
  return *options;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace io = thermal_slam::io;
  static thermal_slam::fuzz::FuzzInputFile file("fuzz.bag");
  const std::string& path = file.Write(data, size);
  const absl::StatusOr<io::BagFileScan> scan = io::ScanBagFile(path);
  if (!scan.ok()) return 0;
  for (const io::BagChunk& chunk : scan->chunks) {
    (void)io::ReadChunkData(*scan, chunk);
  }
  absl::StatusOr<std::unique_ptr<io::RosbagSource>> source =
      io::RosbagSource::Create(Options(), {path});
  if (!source.ok()) return 0;
  while (true) {
    const auto message = (*source)->Next();
    if (!message.ok() || !message->has_value()) break;
  }
  return 0;
}
