#ifndef THERMAL_SLAM_TESTS_TESTING_ROS2_INTEROP_H_
#define THERMAL_SLAM_TESTS_TESTING_ROS2_INTEROP_H_

#include <map>
#include <string>

namespace thermal_slam {
namespace testing {

// The Node side of the interoperability tests: tests/interop (package.json,
// write_mcap.mjs, read_mcap.mjs) with its node_modules, which
// scripts/install_dependencies.sh installs.
bool NodeInteropInstalled();
extern const char kNodeInteropMissing[];

// "node <source>/tests/interop/<script>".
std::string NodeScript(const std::string& script);

// What a reader found in an MCAP file of ROS 2 messages.
struct McapSummary {
  // Topic -> "SCHEMA_NAME SCHEMA_ENCODING MESSAGE_ENCODING COUNT".
  std::map<std::string, std::string> topics;
  // "TOPIC first|last PATH" -> value, for fields of the first and last
  // message of each topic (ReadWithThermalSlam gives every field it knows).
  std::map<std::string, std::string> fields;
  std::string error;  // empty when the file was read
};

// Read by tests/interop/read_mcap.mjs (@mcap/core, rosmsg2-serialization).
McapSummary ReadWithNode(const std::string& path);
// Read by io::McapReader and io::DecodeRos2.
McapSummary ReadWithThermalSlam(const std::string& path);

// Every field Node printed has the value ThermalSLAM decoded (numbers
// compared as doubles, exactly).
void ExpectSameFields(const McapSummary& node, const McapSummary& ours);

}  // namespace testing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_TESTS_TESTING_ROS2_INTEROP_H_
