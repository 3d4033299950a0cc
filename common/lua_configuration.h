#ifndef THERMAL_SLAM_COMMON_LUA_CONFIGURATION_H_
#define THERMAL_SLAM_COMMON_LUA_CONFIGURATION_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "google/protobuf/message.h"

namespace thermal_slam {
namespace common {

// Finds configuration files by basename in an ordered list of directories: the
// user's --configuration_directory first, then the shipped
// configuration_files/.
class ConfigurationFileResolver {
 public:
  explicit ConfigurationFileResolver(std::vector<std::string> directories);

  // The full path of the first directory holding 'basename', or NotFound naming
  // the basename and every path tried.
  absl::StatusOr<std::string> Resolve(const std::string& basename) const;
  const std::vector<std::string>& directories() const { return directories_; }

 private:
  std::vector<std::string> directories_;
};

// The configuration_files/ directory shipped with ThermalSLAM: the installed
// copy next to the program if there is one, else the source tree's.
std::string ShippedConfigurationDirectory();

// `user_directory` (when not empty), then ShippedConfigurationDirectory().
ConfigurationFileResolver MakeConfigurationFileResolver(
    const std::string& user_directory);

// Runs the Lua file 'basename' (found through 'resolver'; `include "x.lua"`
// inside it is resolved the same way and runs each file once) and converts the
// table it returns into 'message' by reflection, strictly:
//  - nested tables become sub-messages, Lua arrays repeated fields, tables with
//    string keys map fields; enums are given by name;
//  - every key must name a field (else the error suggests the nearest one);
//  - every field must be given, except repeated fields and fields declared with
//  the
//    proto3 `optional` keyword;
//  - integers must be integral and in range, strings must be strings, booleans
//  must
//    be booleans.
// Errors name the file, the full key path (e.g. "trajectory_builder.submaps.
// num_range_data") and what was expected.
absl::Status LoadLuaConfiguration(const ConfigurationFileResolver& resolver,
                                  const std::string& basename,
                                  google::protobuf::Message* message);

// As above for Lua code held in memory; 'chunk_name' stands for the file in
// errors.
absl::Status LoadLuaConfigurationFromString(
    const ConfigurationFileResolver& resolver, const std::string& code,
    const std::string& chunk_name, google::protobuf::Message* message);

// Prints 'message' as a Lua configuration file ("options = { ... }" and
// "return options") that LoadLuaConfiguration() turns back into an equal
// message.
std::string ToLuaConfiguration(const google::protobuf::Message& message);

}  // namespace common
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_COMMON_LUA_CONFIGURATION_H_
