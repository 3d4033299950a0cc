// Fuzzes the rosbag2 SQLite reader (io/rosbag2_db3.h): every message of a
// .db3 file.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>

#include "io/rosbag2_db3.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace io = thermal_slam::io;
  static thermal_slam::fuzz::FuzzInputFile file("fuzz.db3");
  absl::StatusOr<std::unique_ptr<io::Db3Reader>> reader =
      io::Db3Reader::Open(file.Write(data, size));
  if (!reader.ok()) return 0;
  while (true) {
    const absl::StatusOr<std::optional<io::Db3Message>> message =
        (*reader)->Next();
    if (!message.ok() || !message->has_value()) break;
  }
  return 0;
}
