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

// The record layout this software writes and the only one it reads
// (SerializationHeader.content_version). Version 2 stores thermal clouds in
// runs and byte-planed float columns (proto/state.proto); version 1 files
// (thermal_slam 0.2.0 before that change) are refused with a message saying
// to recompute them with `thermal_slam run`.
inline constexpr uint32_t kStateContentVersion = 2;
inline constexpr uint32_t kOldestStateContentVersion = 2;

struct SavedState {
  proto::SerializationHeader header;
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

// Reads and validates a state file. Errors name the file, the record index
// and what is wrong: damaged framing (the stream reader's message), records
// out of order, unknown ids, packed arrays of the wrong length, a newer
// content version (with the software version that wrote it).
absl::StatusOr<SavedState> ReadStateFile(const std::string& path);

}  // namespace state
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_STATE_STATE_FILE_H_
