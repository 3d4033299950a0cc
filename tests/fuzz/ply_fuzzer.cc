// Fuzzes the PLY reader (io/ply_writer.h, ParsePly).

#include <cstddef>
#include <cstdint>
#include <string>

#include "io/ply_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)thermal_slam::io::ParsePly(
      std::string(reinterpret_cast<const char*>(data), size), "fuzz.ply");
  return 0;
}
