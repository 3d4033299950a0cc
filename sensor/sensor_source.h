#ifndef THERMAL_SLAM_SENSOR_SENSOR_SOURCE_H_
#define THERMAL_SLAM_SENSOR_SENSOR_SOURCE_H_

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "proto/thermal_slam_options.pb.h"
#include "sensor/sensor_message.h"
#include "sensor/source_report.h"

namespace thermal_slam {
namespace sensor {

// Reads recorded sensor data (a ROS bag, a CARMEN log, ...) message by message
// in the order of the input. Concrete sources live in io/; a host can add its
// own through RegisterSensorSource().
class SensorSource {
 public:
  virtual ~SensorSource() = default;

  // The next message; std::nullopt at the end of the input. An error (a damaged
  // file) names the file and the position; every message before it was
  // delivered, and the source returns the same error on every later call.
  virtual absl::StatusOr<std::optional<SensorMessage>> Next() = 0;

  // Fraction of the input consumed so far, in [0, 1].
  virtual double Progress() const = 0;

  // Per-topic counts of what was read and rejected so far.
  virtual const SourceReport& report() const = 0;
};

// Creates a source for the given input files, configured by the robot's options
// (source type and its sub-options, sensor topics).
using SensorSourceFactory =
    std::function<absl::StatusOr<std::unique_ptr<SensorSource>>(
        const proto::ThermalSlamOptions& options,
        const std::vector<std::string>& input_paths)>;

// Registers 'factory' under 'type' (the `source.type` key in Lua). Returns
// false if the type is already taken.
bool RegisterSensorSource(const std::string& type, SensorSourceFactory factory);

// The names of all registered sources, sorted.
std::vector<std::string> RegisteredSensorSources();

// Creates the source named by options.source().type(); NotFound lists the
// registered types.
absl::StatusOr<std::unique_ptr<SensorSource>> CreateSensorSource(
    const proto::ThermalSlamOptions& options,
    const std::vector<std::string>& input_paths);

}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_SENSOR_SOURCE_H_
