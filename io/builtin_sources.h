#ifndef THERMAL_SLAM_IO_BUILTIN_SOURCES_H_
#define THERMAL_SLAM_IO_BUILTIN_SOURCES_H_

namespace thermal_slam {
namespace io {

// Registers the sources shipped with ThermalSLAM ("rosbag", "carmen") with
// sensor::RegisterSensorSource. Safe to call more than once.
void RegisterBuiltinSources();

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_BUILTIN_SOURCES_H_
