// Fuzzes the rosbag2 metadata.yaml reader (io/rosbag2_db3.h).

#include <cstddef>
#include <cstdint>
#include <string>

#include "io/rosbag2_db3.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)thermal_slam::io::ParseRosbag2Metadata(
      std::string(reinterpret_cast<const char*>(data), size), "metadata.yaml");
  return 0;
}
