#include "io/builtin_sources.h"

#include <mutex>

#include "io/carmen_log_source.h"
#include "io/rosbag_source.h"

namespace thermal_slam {
namespace io {

void RegisterBuiltinSources() {
  static std::once_flag once;
  std::call_once(once, []() {
    RegisterRosbagSource();
    RegisterCarmenLogSource();
  });
}

}  // namespace io
}  // namespace thermal_slam
