#ifndef THERMAL_SLAM_IO_BUILTIN_SOURCES_H_
#define THERMAL_SLAM_IO_BUILTIN_SOURCES_H_

namespace thermal_slam {
namespace io {

// Registers the sources shipped with ThermalSLAM with
// sensor::RegisterSensorSource: "rosbag" (ROS 1 bags; ROS 2 recordings given
// by file: .mcap, .db3, a rosbag2 folder), "mcap" and "rosbag2" (ROS 2
// recordings), "carmen". Safe to call more than once.
void RegisterBuiltinSources();

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_BUILTIN_SOURCES_H_
