#ifndef THERMAL_SLAM_THERMAL_SLAM_STATE_STATE_FILE_H_
#define THERMAL_SLAM_THERMAL_SLAM_STATE_STATE_FILE_H_

// A whole ThermalSLAM session in one file (OUT/state.pbstream): the records of
// proto/state.proto, framed by io/proto_stream.h, in the order the schema
// prescribes.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "proto/state.pb.h"
#include "proto/thermal_slam_options.pb.h"

namespace thermal_slam {
namespace state {

// The record layout this software writes (SerializationHeader.content_version)
// and the oldest it reads. Version 3 stores node and submap global poses in the
// map frame (the floor at z = 0, each trajectory's laser at its
// sensors.laser_height_above_floor; mapping/map_frame.h). Version 2 stored
// them in the laser plane (z = 0 at the laser); ReadStateFile moves them into
// the map frame. Version 2 introduced the thermal clouds' runs and byte-planed
// float columns (proto/state.proto); version 1 files (thermal_slam 0.2.0
// before that change) are refused with a message saying to recompute them
// with `thermal_slam run`.
inline constexpr uint32_t kStateContentVersion = 3;
inline constexpr uint32_t kOldestStateContentVersion = 2;

// A state in the current layout (kStateContentVersion), whatever the file's.
struct SavedState {
  // As written; ReadStateFile sets content_version to kStateContentVersion
  // when it converted an older file (see read_content_version).
  proto::SerializationHeader header;
  // ReadStateFile: the file's content version (what `info` reports). 0 for a
  // state not read from a file.
  uint32_t read_content_version = 0;
  proto::ThermalSlamOptions options;
  proto::SessionMetadata session;
  // Ids ascending; submaps and nodes grouped by trajectory, ids ascending.
  std::vector<proto::TrajectoryState> trajectories;
  std::vector<proto::SubmapState> submaps;
  std::vector<proto::NodeState> nodes;
  // Sorted by (submap id, node id).
  std::vector<proto::ConstraintState> constraints;
  // One per node that has a thermal cloud, node ids ascending.
  std::vector<proto::ThermalCloudState> thermal_clouds;
  proto::ThermalMapState thermal_map;
};

// A header for this software: kStateContentVersion and kThermalSlamVersion.
proto::SerializationHeader CurrentHeader();

// Checks what ReadStateFile checks (order, ids, references, sizes of the
// packed arrays, content_version); the error names the record ("node (0, 12):
// ...").
absl::Status ValidateSavedState(const SavedState& state);

// Thermal clouds made into records only as they are written: `run` has this
// session's clouds in their compact form, and site_floor's 12.7 million
// points as protos at once take ~250 MB (20 bytes a point). The i-th cloud,
// for i in [0, size), is make(i): called once per i, from several threads at
// once. Its node ids ascend and follow those of SavedState::thermal_clouds.
struct DeferredThermalClouds {
  size_t size = 0;
  std::function<proto::ThermalCloudState(size_t)> make;
};

// Validates, then writes the records atomically (the old file stays intact on
// any failure). The file holds state.thermal_clouds followed by 'deferred''s
// clouds, byte for byte what it would hold with those appended to
// state.thermal_clouds; each deferred cloud is validated as it is made.
absl::Status WriteStateFile(const SavedState& state, const std::string& path,
                            const DeferredThermalClouds& deferred = {});

// Reads and validates a state file, and converts an older content version to
// the current one (see kStateContentVersion), so that writing the state back
// gives a current file. Errors name the file, the record index and what is
// wrong: damaged framing (the stream reader's message), records out of order,
// unknown ids, packed arrays of the wrong length, a newer content version
// (with the software version that wrote it).
absl::StatusOr<SavedState> ReadStateFile(const std::string& path);

}  // namespace state
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_STATE_STATE_FILE_H_
