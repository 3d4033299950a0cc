// Fuzzes the CARMEN line parser (io/carmen_line_parser.h): each line of the
// input is split into fields and parsed as the log reader would, by its
// message name; every field is also parsed as a stamp.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "absl/strings/str_split.h"
#include "absl/strings/string_view.h"
#include "io/carmen_line_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace io = thermal_slam::io;
  const absl::string_view text(reinterpret_cast<const char*>(data), size);
  for (const absl::string_view line : absl::StrSplit(text, '\n')) {
    const std::vector<absl::string_view> fields = io::SplitCarmenFields(line);
    if (fields.empty()) continue;
    if (fields[0] == "FLASER" || fields[0] == "RLASER") {
      (void)io::ParseOldFormatLaserLine(fields);
    } else if (fields[0] == "ROBOTLASER1") {
      (void)io::ParseRobotLaserLine(fields);
    } else if (fields[0] == "ODOM") {
      (void)io::ParseOdometryLine(fields);
    }
    for (const absl::string_view field : fields) {
      (void)io::ParseCarmenStamp(field);
    }
  }
  return 0;
}
