// Fuzzes the state file reader (thermal_slam/state/state_file.h, as
// `thermal_slam info` and `export` use it): framing, records, validation and
// the conversion of older content versions.

#include <cstddef>
#include <cstdint>

#include "tests/fuzz/fuzz_input_file.h"
#include "thermal_slam/state/state_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static thermal_slam::fuzz::FuzzInputFile file("fuzz.pbstream");
  (void)thermal_slam::state::ReadStateFile(file.Write(data, size));
  return 0;
}
