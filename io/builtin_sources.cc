#include "io/builtin_sources.h"

#include <algorithm>
#include <mutex>

#include "absl/strings/str_cat.h"
#include "io/carmen_log_source.h"
#include "io/ros2_bag_source.h"
#include "io/rosbag_source.h"

namespace thermal_slam {
namespace io {
namespace {

// "rosbag": ROS 1 bags, and ROS 2 recordings when every input is one by its
// name (.mcap, .db3, a rosbag2 folder), so that the shipped defaults read both.
absl::StatusOr<std::unique_ptr<sensor::SensorSource>> CreateBagSource(
    const proto::ThermalSlamOptions& options,
    const std::vector<std::string>& paths) {
  const size_t ros2 = std::count_if(
      paths.begin(), paths.end(),
      [](const std::string& path) { return IsRos2Recording(path); });
  if (ros2 > 0 && ros2 < paths.size()) {
    return absl::InvalidArgumentError(
        "the inputs mix ROS 1 bags and ROS 2 recordings (.mcap, .db3, "
        "rosbag2 folders); map them in separate runs");
  }
  if (ros2 > 0) {
    absl::StatusOr<std::unique_ptr<Ros2BagSource>> source =
        Ros2BagSource::Create(options, paths);
    if (!source.ok()) return source.status();
    return std::unique_ptr<sensor::SensorSource>(std::move(*source));
  }
  absl::StatusOr<std::unique_ptr<RosbagSource>> source =
      RosbagSource::Create(options, paths);
  if (!source.ok()) return source.status();
  return std::unique_ptr<sensor::SensorSource>(std::move(*source));
}

}  // namespace

void RegisterBuiltinSources() {
  static std::once_flag once;
  std::call_once(once, []() {
    sensor::RegisterSensorSource("rosbag", CreateBagSource);
    RegisterRos2BagSources();
    RegisterCarmenLogSource();
  });
}

}  // namespace io
}  // namespace thermal_slam
