// Fuzzes the CDR decoder of the ROS 2 messages (io/cdr.h, io/ros2_messages.h)
// and checks that what decodes encodes to bytes that decode to the same
// message (compared by their encoding).

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "io/ros2_messages.h"
#include "tests/fuzz/ros2_message_types.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace io = thermal_slam::io;
  if (size < 1) return -1;
  thermal_slam::fuzz::VisitRos2Type(data[0], [&](auto* message) {
    if (!io::DecodeRos2(data + 1, size - 1, message).ok()) return;
    const std::vector<uint8_t> encoded = io::EncodeRos2(*message);
    auto again = *message;
    if (!io::DecodeRos2(encoded.data(), encoded.size(), &again).ok() ||
        io::EncodeRos2(again) != encoded) {
      std::abort();  // the encoder and the decoder disagree
    }
  });
  return 0;
}
