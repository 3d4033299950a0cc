#include "sensor/sensor_source.h"

#include <map>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/synchronization/mutex.h"

namespace thermal_slam {
namespace sensor {
namespace {

absl::Mutex registry_mutex(absl::kConstInit);

std::map<std::string, SensorSourceFactory>& Registry() {
  static auto* registry = new std::map<std::string, SensorSourceFactory>();
  return *registry;
}

}  // namespace

bool RegisterSensorSource(const std::string& type,
                          SensorSourceFactory factory) {
  absl::MutexLock lock(&registry_mutex);
  return Registry().emplace(type, std::move(factory)).second;
}

std::vector<std::string> RegisteredSensorSources() {
  absl::MutexLock lock(&registry_mutex);
  std::vector<std::string> types;
  for (const auto& entry : Registry()) types.push_back(entry.first);
  return types;
}

absl::StatusOr<std::unique_ptr<SensorSource>> CreateSensorSource(
    const proto::ThermalSlamOptions& options,
    const std::vector<std::string>& input_paths) {
  SensorSourceFactory factory;
  {
    absl::MutexLock lock(&registry_mutex);
    const auto it = Registry().find(options.source().type());
    if (it != Registry().end()) factory = it->second;
  }
  if (!factory) {
    return absl::NotFoundError(
        absl::StrCat("unknown source type '", options.source().type(),
                     "' (source.type); registered types: ",
                     absl::StrJoin(RegisteredSensorSources(), ", ")));
  }
  return factory(options, input_paths);
}

}  // namespace sensor
}  // namespace thermal_slam
