#ifndef THERMAL_SLAM_THERMAL_SLAM_LIVE_INTERNAL_MESSAGE_CHECKS_H_
#define THERMAL_SLAM_THERMAL_SLAM_LIVE_INTERNAL_MESSAGE_CHECKS_H_

#include <optional>

#include "absl/status/status.h"
#include "proto/sensor_options.pb.h"
#include "sensor/sensor_message.h"

namespace thermal_slam {
namespace live {

// The content checks of LiveSlam::Push (stamps are the collator's): the
// sensor id is one of the setup's topics, the data is of that sensor's type,
// the numbers are finite (ranges not negative), a thermal image is not empty
// and has the size of the camera's calibration (the last accepted camera info,
// else the Lua intrinsics). InvalidArgument naming the topic and stamp.
// Unsupported image encodings are left to the thermal plugin, which reports
// them in its statistics.
class MessageChecker {
 public:
  explicit MessageChecker(const proto::SensorSetupOptions& sensors);

  // OK if 'message' may go to SLAM; remembers an accepted calibration's size.
  absl::Status Check(const sensor::SensorMessage& message);

 private:
  struct Size {
    int width;
    int height;
  };
  const proto::SensorSetupOptions sensors_;
  std::optional<Size> camera_size_;
};

}  // namespace live
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_LIVE_INTERNAL_MESSAGE_CHECKS_H_
