// Fuzzes the MCAP reader (io/mcap_reader.h): every message of the file.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>

#include "io/mcap_reader.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace io = thermal_slam::io;
  static thermal_slam::fuzz::FuzzInputFile file("fuzz.mcap");
  absl::StatusOr<std::unique_ptr<io::McapReader>> reader =
      io::McapReader::Open(file.Write(data, size));
  if (!reader.ok()) return 0;
  while (true) {
    const absl::StatusOr<std::optional<io::McapMessage>> message =
        (*reader)->Next();
    if (!message.ok() || !message->has_value()) break;
    (void)(*reader)->Progress();
  }
  return 0;
}
