#ifndef THERMAL_SLAM_SCRIPTS_CONFIGURATION_DOC_CONFIGURATION_DOC_H_
#define THERMAL_SLAM_SCRIPTS_CONFIGURATION_DOC_CONFIGURATION_DOC_H_

// Writes docs/configuration.md: one Markdown section per options message of
// proto/, with each field's type, its default from the shipped Lua files and
// its comment in the .proto. The comments come from a descriptor set that
// protoc wrote with --include_source_info (Debian 12 has no development
// package of libprotoc's parser); the defaults from loading the Lua defaults
// into a dynamic message of that descriptor set, as `thermal_slam config`
// loads a robot file.

#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/lua_configuration.h"
#include "google/protobuf/descriptor.h"

namespace thermal_slam {
namespace configuration_doc {

// A message that the program loads from a Lua file, and its defaults.
struct Root {
  // Full name, e.g. "thermal_slam.proto.ThermalSlamOptions".
  std::string message;
  // The Lua variable such files build, e.g. "options": keys are shown as
  // "options.sensors.laser.topic".
  std::string lua_variable;
  // Markdown: which files and commands use this root.
  std::string description;
  // Lua code returning the defaults (run with the resolver given to
  // GenerateConfigurationDoc); empty: the document shows no defaults.
  std::string defaults_code;
  // Markdown: where the defaults come from.
  std::string defaults_description;
  // Keys below the root (e.g. "robot_name") that every file sets itself:
  // their value in 'defaults_code' is a placeholder, not a default.
  std::vector<std::string> keys_without_default;
};

struct Spec {
  // Markdown put before the sections (title, how to regenerate, ...).
  std::string preamble;
  std::vector<Root> roots;
  // Files of the pool (e.g. "proto/sensor_options.proto") whose every message
  // is documented, reached from a root or not.
  std::vector<std::string> option_files;
};

// The messages of a FileDescriptorSet file, with the source locations
// (comments) it holds.
struct DescriptorSet {
  std::unique_ptr<google::protobuf::DescriptorPool> pool;
  // The names of its files, in the set's order (e.g. "proto/state.proto").
  std::vector<std::string> files;
};

// Reads 'path', written by `protoc --include_source_info --include_imports
// --descriptor_set_out=...`. Errors name the file.
absl::StatusOr<DescriptorSet> LoadDescriptorSet(const std::string& path);

// The Markdown document for 'spec'. Errors name the root or the Lua file at
// fault.
absl::StatusOr<std::string> GenerateConfigurationDoc(
    const google::protobuf::DescriptorPool& pool, const Spec& spec,
    const common::ConfigurationFileResolver& resolver);

// The command that rewrites docs/configuration.md (from the repository's top
// folder), for the preamble and the staleness test's message.
inline constexpr char kRegenerateCommand[] =
    "build/bin/configuration_doc --output=docs/configuration.md";
inline constexpr char kBazelRegenerateCommand[] =
    "bazel run //scripts/configuration_doc -- "
    "--output=docs/configuration.md";

// ThermalSLAM's roots (robot files, the monitor, simulated scenarios) and
// docs/configuration.md's preamble. 'option_files' becomes every file of
// 'files' named "*_options.proto" outside a testing/ folder.
Spec ThermalSlamSpec(const std::vector<std::string>& files);

}  // namespace configuration_doc
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SCRIPTS_CONFIGURATION_DOC_CONFIGURATION_DOC_H_
