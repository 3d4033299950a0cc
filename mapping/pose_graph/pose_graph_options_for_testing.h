#ifndef THERMAL_SLAM_MAPPING_POSE_GRAPH_POSE_GRAPH_OPTIONS_FOR_TESTING_H_
#define THERMAL_SLAM_MAPPING_POSE_GRAPH_POSE_GRAPH_OPTIONS_FOR_TESTING_H_

// Test helper (header only): the shipped defaults of configuration_files/.

#include <string>

#include "common/lua_configuration.h"
#include "glog/logging.h"
#include "proto/pose_graph_options.pb.h"
#include "proto/submaps_options.pb.h"

namespace thermal_slam {
namespace mapping {
namespace testing {

// Loads the table 'name' defined by 'file' in the source tree's
// configuration_files/ into 'message'; dies on error (a broken default).
inline void LoadShippedTable(const std::string& file, const std::string& name,
                             google::protobuf::Message* message) {
  const common::ConfigurationFileResolver resolver(
      {std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files"});
  const absl::Status status = common::LoadLuaConfigurationFromString(
      resolver, "include \"" + file + "\"\nreturn " + name, "test.lua",
      message);
  CHECK(status.ok()) << status;
}

inline proto::PoseGraphOptions ShippedPoseGraphOptions() {
  proto::PoseGraphOptions options;
  LoadShippedTable("pose_graph.lua", "POSE_GRAPH", &options);
  return options;
}

inline proto::SubmapsOptions ShippedSubmapsOptions() {
  proto::SubmapsOptions options;
  LoadShippedTable("mapping_2d.lua", "SUBMAPS_2D", &options);
  return options;
}

}  // namespace testing
}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_POSE_GRAPH_POSE_GRAPH_OPTIONS_FOR_TESTING_H_
