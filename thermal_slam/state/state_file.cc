#include "thermal_slam/state/state_file.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/thread_pool.h"
#include "common/version.h"
#include "io/proto_stream.h"
#include "mapping/map_frame.h"
#include "mapping/pose_graph_state.h"
#include "thermal_slam/thermal/thermal_state.h"

namespace thermal_slam {
namespace state {
namespace {

// Thermal cloud records are encoded on this many threads (`run` writes its
// other outputs beside the state file, which leaves a core mostly idle), in
// batches of this many clouds; records are read back the same way.
constexpr int kEncodingThreads = 2;
constexpr size_t kCloudsPerBatch = 32;
constexpr size_t kRecordsPerBatch = 32;

// The record kinds in the order a file holds them.
enum class Stage {
  kHeader = 0,
  kOptions,
  kSession,
  kPoseGraph,  // per trajectory: its TrajectoryState, submaps, nodes
  kConstraints,
  kThermalClouds,
  kThermalMap,
};

const char* RecordName(proto::StateRecord::RecordCase record) {
  switch (record) {
    case proto::StateRecord::kHeader:
      return "header";
    case proto::StateRecord::kOptions:
      return "options";
    case proto::StateRecord::kSession:
      return "session metadata";
    case proto::StateRecord::kTrajectory:
      return "trajectory";
    case proto::StateRecord::kSubmap:
      return "submap";
    case proto::StateRecord::kNode:
      return "node";
    case proto::StateRecord::kConstraint:
      return "constraint";
    case proto::StateRecord::kThermalCloud:
      return "thermal cloud";
    case proto::StateRecord::kThermalMap:
      return "thermal map";
    case proto::StateRecord::RECORD_NOT_SET:
      break;
  }
  return "empty record";
}

Stage StageOf(proto::StateRecord::RecordCase record) {
  switch (record) {
    case proto::StateRecord::kHeader:
      return Stage::kHeader;
    case proto::StateRecord::kOptions:
      return Stage::kOptions;
    case proto::StateRecord::kSession:
      return Stage::kSession;
    case proto::StateRecord::kTrajectory:
    case proto::StateRecord::kSubmap:
    case proto::StateRecord::kNode:
      return Stage::kPoseGraph;
    case proto::StateRecord::kConstraint:
      return Stage::kConstraints;
    case proto::StateRecord::kThermalCloud:
      return Stage::kThermalClouds;
    default:
      return Stage::kThermalMap;
  }
}

using Key = std::pair<int, int>;

Key KeyOf(const proto::SubmapIdProto& id) {
  return {id.trajectory_id(), id.submap_index()};
}
Key KeyOf(const proto::NodeIdProto& id) {
  return {id.trajectory_id(), id.node_index()};
}

std::string Name(const char* what, const Key& key) {
  return absl::StrCat(what, " (", key.first, ", ", key.second, ")");
}

absl::Status ValidateScans(const proto::TrajectoryState& trajectory,
                           const std::set<Key>& nodes) {
  const proto::ScanPosesState& scans = trajectory.scans();
  const std::string what =
      absl::StrCat("trajectory ", trajectory.trajectory_id(), " scans");
  const int n = scans.time_ns_size();
  if (scans.local_pose_size() != 7 * n || scans.node_index_size() != n) {
    return absl::InvalidArgumentError(absl::StrCat(
        what, ": ", n, " stamps, ", scans.local_pose_size(),
        " pose values (expected ", 7 * n, "), ", scans.node_index_size(),
        " node indices (expected ", n, ")"));
  }
  for (int i = 0; i < n; ++i) {
    if (i > 0 && scans.time_ns(i) < scans.time_ns(i - 1)) {
      return absl::InvalidArgumentError(
          absl::StrCat(what, ": scan ", i, " is older than scan ", i - 1));
    }
    const absl::StatusOr<common::Rigid3d> checked =
        mapping::ScanLocalPoseFromStateProto(scans, i,
                                             absl::StrCat(what, ": scan ", i));
    if (!checked.ok()) return checked.status();
    const int node_index = scans.node_index(i);
    if (node_index != -1 &&
        nodes.count(Key{trajectory.trajectory_id(), node_index}) == 0) {
      return absl::InvalidArgumentError(
          absl::StrCat(what, ": scan ", i, " names node ", node_index,
                       " which the file does not hold"));
    }
  }
  return absl::OkStatus();
}

}  // namespace

proto::SerializationHeader CurrentHeader() {
  proto::SerializationHeader header;
  header.set_content_version(kStateContentVersion);
  header.set_software_version(common::kThermalSlamVersion);
  return header;
}

namespace {

// 'node', a thermal cloud's, after the previous cloud's '*last_cloud', which
// it advances: clouds are in ascending node order, one per node at most.
absl::Status CheckCloudOrder(const Key& node, Key* const last_cloud) {
  if (node <= *last_cloud) {
    return absl::InvalidArgumentError(
        absl::StrCat("thermal cloud of ", Name("node", node),
                     ": node ids must be ascending and unique"));
  }
  *last_cloud = node;
  return absl::OkStatus();
}

// A thermal cloud record against the nodes' stamps ('nodes': id -> time_ns)
// and, unless 'last_cloud' is null, after the previous cloud's node
// (CheckCloudOrder).
absl::Status ValidateThermalCloud(const proto::ThermalCloudState& cloud,
                                  const std::map<Key, int64_t>& nodes,
                                  Key* const last_cloud) {
  const Key node = KeyOf(cloud.node_id());
  const std::string name =
      absl::StrCat("thermal cloud of ", Name("node", node));
  const auto it = nodes.find(node);
  if (it == nodes.end()) {
    return absl::InvalidArgumentError(
        absl::StrCat(name, ": the file holds no such node"));
  }
  if (last_cloud != nullptr) {
    if (absl::Status status = CheckCloudOrder(node, last_cloud); !status.ok()) {
      return status;
    }
  }
  if (cloud.node_time_ns() != it->second) {
    return absl::InvalidArgumentError(
        absl::StrCat(name, ": stamp ", cloud.node_time_ns(),
                     " ns differs from the node's ", it->second, " ns"));
  }
  const auto converted = thermal::ThermalCloudFromProto(cloud);
  if (!converted.ok()) return converted.status();
  return absl::OkStatus();
}

// WriteStateFile's refusal of an inconsistent state.
absl::Status NotWriting(const std::string& path, const absl::Status& status) {
  return absl::InvalidArgumentError(absl::StrCat(
      "not writing ", path, ", the state is inconsistent: ", status.message()));
}

// Node id -> stamp (ns) of every node of 'state'.
std::map<Key, int64_t> NodeStamps(const SavedState& state) {
  std::map<Key, int64_t> stamps;
  for (const proto::NodeState& node : state.nodes) {
    stamps.emplace(KeyOf(node.id()), node.time_ns());
  }
  return stamps;
}

}  // namespace

absl::Status ValidateSavedState(const SavedState& state) {
  const uint32_t version = state.header.content_version();
  if (version == 0) {
    return absl::InvalidArgumentError("header: content_version is missing (0)");
  }
  if (version > kStateContentVersion) {
    return absl::InvalidArgumentError(absl::StrCat(
        "header: content version ", version, " (written by thermal_slam ",
        state.header.software_version(), ") is newer than this thermal_slam ",
        common::kThermalSlamVersion, " reads (up to ", kStateContentVersion,
        "); upgrade thermal_slam to read it"));
  }
  if (version < kOldestStateContentVersion) {
    return absl::InvalidArgumentError(absl::StrCat(
        "header: content version ", version, " (written by thermal_slam ",
        state.header.software_version(),
        ") is an older layout this thermal_slam ", common::kThermalSlamVersion,
        " no longer reads (it reads version ", kOldestStateContentVersion,
        " to ", kStateContentVersion,
        "); recompute the state with `thermal_slam run` on the session's "
        "inputs (listed by an older thermal_slam's `info`)"));
  }
  std::set<int> trajectories;
  for (const proto::TrajectoryState& trajectory : state.trajectories) {
    const int id = trajectory.trajectory_id();
    if (id < 0 || (!trajectories.empty() && id <= *trajectories.rbegin())) {
      return absl::InvalidArgumentError(absl::StrCat(
          "trajectory ", id, ": ids must be non-negative and ascending"));
    }
    trajectories.insert(id);
  }
  std::set<Key> submaps;
  for (const proto::SubmapState& submap : state.submaps) {
    const Key key = KeyOf(submap.id());
    const std::string name = Name("submap", key);
    if (trajectories.count(key.first) == 0) {
      return absl::InvalidArgumentError(
          absl::StrCat(name, ": no such trajectory in the file"));
    }
    if (!submaps.empty() && key <= *submaps.rbegin()) {
      return absl::InvalidArgumentError(
          absl::StrCat(name, ": submap ids must be ascending and unique"));
    }
    const auto converted = mapping::SubmapFromProto(submap);
    if (!converted.ok()) return converted.status();
    submaps.insert(key);
  }
  std::map<Key, int64_t> nodes;
  for (const proto::NodeState& node : state.nodes) {
    const Key key = KeyOf(node.id());
    const std::string name = Name("node", key);
    if (trajectories.count(key.first) == 0) {
      return absl::InvalidArgumentError(
          absl::StrCat(name, ": no such trajectory in the file"));
    }
    if (!nodes.empty() && key <= nodes.rbegin()->first) {
      return absl::InvalidArgumentError(
          absl::StrCat(name, ": node ids must be ascending and unique"));
    }
    const auto converted = mapping::NodeFromProto(node);
    if (!converted.ok()) return converted.status();
    nodes.emplace(key, node.time_ns());
  }
  std::set<Key> node_keys;
  for (const auto& [key, time] : nodes) node_keys.insert(key);
  for (const proto::TrajectoryState& trajectory : state.trajectories) {
    absl::Status status = ValidateScans(trajectory, node_keys);
    if (!status.ok()) return status;
  }
  std::tuple<Key, Key> last_constraint{{-1, -1}, {-1, -1}};
  for (const proto::ConstraintState& constraint : state.constraints) {
    const Key submap = KeyOf(constraint.submap_id());
    const Key node = KeyOf(constraint.node_id());
    const std::string name =
        absl::StrCat("constraint between ", Name("submap", submap), " and ",
                     Name("node", node));
    if (submaps.count(submap) == 0 || nodes.count(node) == 0) {
      return absl::InvalidArgumentError(
          absl::StrCat(name, ": the file holds no such ",
                       submaps.count(submap) == 0 ? "submap" : "node"));
    }
    if (std::make_tuple(submap, node) < last_constraint) {
      return absl::InvalidArgumentError(
          absl::StrCat(name, ": constraints must be sorted by (submap, node)"));
    }
    last_constraint = std::make_tuple(submap, node);
    const auto converted = mapping::ConstraintFromProto(constraint);
    if (!converted.ok()) return converted.status();
  }
  Key last_cloud{-1, -1};
  for (const proto::ThermalCloudState& cloud : state.thermal_clouds) {
    if (absl::Status status = ValidateThermalCloud(cloud, nodes, &last_cloud);
        !status.ok()) {
      return status;
    }
  }
  const auto map = thermal::ThermalMapFromProto(state.thermal_map);
  if (!map.ok()) return map.status();
  return absl::OkStatus();
}

absl::Status WriteStateFile(const SavedState& state, const std::string& path,
                            const DeferredThermalClouds& deferred) {
  if (absl::Status status = ValidateSavedState(state); !status.ok()) {
    return NotWriting(path, status);
  }
  io::ProtoStreamWriter writer(path);
  proto::StateRecord record;
  const auto write = [&](auto setter) {
    record.Clear();
    setter(&record);
    return writer.WriteProto(record);
  };
  absl::Status status = write(
      [&](proto::StateRecord* r) { *r->mutable_header() = state.header; });
  if (status.ok()) {
    status = write(
        [&](proto::StateRecord* r) { *r->mutable_options() = state.options; });
  }
  if (status.ok()) {
    status = write(
        [&](proto::StateRecord* r) { *r->mutable_session() = state.session; });
  }
  // Per trajectory: its record, its submaps, its nodes (both sorted by id).
  size_t submap = 0;
  size_t node = 0;
  for (const proto::TrajectoryState& trajectory : state.trajectories) {
    if (!status.ok()) break;
    status = write(
        [&](proto::StateRecord* r) { *r->mutable_trajectory() = trajectory; });
    for (; status.ok() && submap < state.submaps.size() &&
           state.submaps[submap].id().trajectory_id() ==
               trajectory.trajectory_id();
         ++submap) {
      status = write([&](proto::StateRecord* r) {
        *r->mutable_submap() = state.submaps[submap];
      });
    }
    for (; status.ok() && node < state.nodes.size() &&
           state.nodes[node].id().trajectory_id() == trajectory.trajectory_id();
         ++node) {
      status = write([&](proto::StateRecord* r) {
        *r->mutable_node() = state.nodes[node];
      });
    }
  }
  for (const proto::ConstraintState& constraint : state.constraints) {
    if (!status.ok()) break;
    status = write(
        [&](proto::StateRecord* r) { *r->mutable_constraint() = constraint; });
  }
  // The thermal clouds are most of the bytes (compressing them took ~2 s of
  // site_floor's end): encoded in batches, on kEncodingThreads threads, and
  // written in order, so the bytes are the same. The deferred ones are made
  // (and validated) batch by batch too, so only a batch of them exists as
  // protos at a time.
  const std::vector<proto::ThermalCloudState>& clouds = state.thermal_clouds;
  const size_t num_clouds = clouds.size() + deferred.size;
  std::map<Key, int64_t> node_stamps;
  Key last_cloud{-1, -1};
  if (deferred.size > 0) {
    node_stamps = NodeStamps(state);
    if (!clouds.empty()) last_cloud = KeyOf(clouds.back().node_id());
  }
  std::vector<absl::StatusOr<std::string>> frames;
  std::vector<absl::Status> made;
  for (size_t begin = 0; status.ok() && begin < num_clouds;
       begin += kCloudsPerBatch) {
    const size_t end = std::min(num_clouds, begin + kCloudsPerBatch);
    frames.assign(end - begin, std::string());
    made.assign(end - begin, absl::OkStatus());
    std::vector<Key> deferred_nodes(end - begin);
    common::ParallelForStrided(
        kEncodingThreads, end - begin, [&](size_t i, int) {
          const size_t index = begin + i;
          proto::StateRecord cloud_record;
          if (index < clouds.size()) {
            *cloud_record.mutable_thermal_cloud() = clouds[index];
          } else {
            *cloud_record.mutable_thermal_cloud() =
                deferred.make(index - clouds.size());
            // The order is checked below, in sequence.
            made[i] = ValidateThermalCloud(cloud_record.thermal_cloud(),
                                           node_stamps, nullptr);
            deferred_nodes[i] = KeyOf(cloud_record.thermal_cloud().node_id());
          }
          frames[i] = io::ProtoStreamWriter::EncodeRecord(cloud_record);
        });
    for (size_t i = 0; status.ok() && i < frames.size(); ++i) {
      if (begin + i >= clouds.size()) {
        absl::Status consistent = made[i];
        if (consistent.ok()) {
          consistent = CheckCloudOrder(deferred_nodes[i], &last_cloud);
        }
        if (!consistent.ok()) return NotWriting(path, consistent);
      }
      status = writer.WriteEncodedRecord(frames[i]);
    }
  }
  if (status.ok()) {
    status = write([&](proto::StateRecord* r) {
      *r->mutable_thermal_map() = state.thermal_map;
    });
  }
  if (!status.ok()) return status;
  return writer.Close();
}

namespace {

// Reads records in batches and decodes them (inflate and parse, most of the
// time of reading) on kEncodingThreads threads; hands them out in file order,
// and a record's error only when its turn comes, so the first error in file
// order is the one reported.
class BatchedRecordReader {
 public:
  explicit BatchedRecordReader(io::ProtoStreamReader* reader)
      : reader_(reader), scratch_(kEncodingThreads) {}

  // The next record: true, false after the end marker, or the first error.
  absl::StatusOr<bool> Next(proto::StateRecord* record) {
    if (next_ == decoded_.size()) {
      if (!read_status_.ok()) return read_status_;
      if (at_end_) return false;
      ReadBatch();
      if (decoded_.empty()) return Next(record);
    }
    const size_t i = next_++;
    if (!decode_status_[i].ok()) return decode_status_[i];
    record->Swap(&decoded_[i]);
    return true;
  }

 private:
  void ReadBatch() {
    frames_.resize(kRecordsPerBatch);
    size_t n = 0;
    for (; n < kRecordsPerBatch; ++n) {
      absl::StatusOr<bool> more = reader_->ReadRecord(&frames_[n]);
      if (!more.ok()) read_status_ = more.status();
      if (!more.ok() || !*more) {
        at_end_ = more.ok();
        break;
      }
    }
    decoded_.assign(n, proto::StateRecord());
    decode_status_.assign(n, absl::OkStatus());
    next_ = 0;
    common::ParallelForStrided(
        kEncodingThreads, n, [this](const size_t i, const int thread) {
          decode_status_[i] = reader_->DecodeRecord(frames_[i], &decoded_[i],
                                                    &scratch_[thread]);
        });
  }

  io::ProtoStreamReader* const reader_;
  std::vector<io::ProtoStreamRecord> frames_;
  std::vector<proto::StateRecord> decoded_;
  std::vector<absl::Status> decode_status_;
  std::vector<std::string> scratch_;  // one inflate buffer per thread
  size_t next_ = 0;
  absl::Status read_status_;
  bool at_end_ = false;
};

// The first content version with the global poses in the map frame.
constexpr uint32_t kMapFrameContentVersion = 3;

// Older content versions held the node and submap global poses in the laser
// plane: moves them into the map frame with each trajectory's own sensor
// setup, as MapBuilder::SaveState writes them.
void MoveGlobalPosesIntoTheMapFrame(SavedState* state) {
  std::map<int, const proto::SensorSetupOptions*> sensors;
  for (const proto::TrajectoryState& trajectory : state->trajectories) {
    sensors[trajectory.trajectory_id()] = &trajectory.sensors();
  }
  // ValidateSavedState has checked that every node and submap has its
  // trajectory.
  for (proto::SubmapState& submap : state->submaps) {
    *submap.mutable_global_pose() = mapping::LaserPlaneToMapFrame(
        submap.global_pose(), *sensors.at(submap.id().trajectory_id()));
  }
  for (proto::NodeState& node : state->nodes) {
    *node.mutable_global_pose() = mapping::LaserPlaneToMapFrame(
        node.global_pose(), *sensors.at(node.id().trajectory_id()));
  }
}

}  // namespace

absl::StatusOr<SavedState> ReadStateFile(const std::string& path) {
  absl::StatusOr<std::unique_ptr<io::ProtoStreamReader>> reader =
      io::ProtoStreamReader::Open(path);
  if (!reader.ok()) return reader.status();
  SavedState state;
  const auto error = [&path](int64_t index, const std::string& what) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": record ", index, ": ", what));
  };
  Stage stage = Stage::kHeader;
  int64_t index = 0;
  bool have_map = false;
  // The trajectory whose submaps and nodes may follow; nodes after submaps.
  int current_trajectory = -1;
  bool in_nodes = false;
  BatchedRecordReader records(reader->get());
  proto::StateRecord record;
  for (;; ++index) {
    absl::StatusOr<bool> more = records.Next(&record);
    if (!more.ok()) return more.status();
    if (!*more) break;
    const proto::StateRecord::RecordCase kind = record.record_case();
    if (kind == proto::StateRecord::RECORD_NOT_SET) {
      return error(index,
                   "holds no known record (written by a newer thermal_slam?)");
    }
    const Stage record_stage = StageOf(kind);
    const int expected_index = static_cast<int>(record_stage);
    const bool once = record_stage == Stage::kHeader ||
                      record_stage == Stage::kOptions ||
                      record_stage == Stage::kSession;
    if (record_stage < stage || (once && index != expected_index) ||
        (!once && index < static_cast<int64_t>(Stage::kPoseGraph)) ||
        have_map) {
      return error(index,
                   absl::StrCat("unexpected ", RecordName(kind),
                                " record here (expected order: header, "
                                "options, session metadata, per trajectory its "
                                "trajectory, submap and node records, "
                                "constraints, thermal clouds, thermal map)"));
    }
    stage = record_stage;
    switch (kind) {
      case proto::StateRecord::kHeader:
        state.header = record.header();
        // Refuse a newer layout before reading anything else.
        if (state.header.content_version() > kStateContentVersion ||
            state.header.content_version() < kOldestStateContentVersion) {
          SavedState header_only;
          header_only.header = state.header;
          return absl::InvalidArgumentError(absl::StrCat(
              path, ": ", ValidateSavedState(header_only).message()));
        }
        break;
      case proto::StateRecord::kOptions:
        state.options = record.options();
        break;
      case proto::StateRecord::kSession:
        state.session = record.session();
        break;
      case proto::StateRecord::kTrajectory:
        current_trajectory = record.trajectory().trajectory_id();
        in_nodes = false;
        state.trajectories.push_back(std::move(*record.mutable_trajectory()));
        break;
      case proto::StateRecord::kSubmap:
        if (record.submap().id().trajectory_id() != current_trajectory ||
            in_nodes) {
          return error(
              index,
              absl::StrCat(Name("submap", KeyOf(record.submap().id())),
                           " is not among trajectory ", current_trajectory,
                           "'s submaps (they follow its trajectory "
                           "record, before its nodes)"));
        }
        state.submaps.push_back(std::move(*record.mutable_submap()));
        break;
      case proto::StateRecord::kNode:
        if (record.node().id().trajectory_id() != current_trajectory) {
          return error(index,
                       absl::StrCat(Name("node", KeyOf(record.node().id())),
                                    " is not among trajectory ",
                                    current_trajectory, "'s nodes"));
        }
        in_nodes = true;
        state.nodes.push_back(std::move(*record.mutable_node()));
        break;
      case proto::StateRecord::kConstraint:
        state.constraints.push_back(std::move(*record.mutable_constraint()));
        break;
      case proto::StateRecord::kThermalCloud:
        state.thermal_clouds.push_back(
            std::move(*record.mutable_thermal_cloud()));
        break;
      case proto::StateRecord::kThermalMap:
        state.thermal_map = std::move(*record.mutable_thermal_map());
        have_map = true;
        break;
      case proto::StateRecord::RECORD_NOT_SET:
        break;
    }
  }
  if (!have_map) {
    return absl::InvalidArgumentError(absl::StrCat(
        path, ": ", index,
        " records but no thermal map record (the last record of a state "
        "file)"));
  }
  if (absl::Status status = ValidateSavedState(state); !status.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": ", status.message()));
  }
  state.read_content_version = state.header.content_version();
  if (state.read_content_version < kMapFrameContentVersion) {
    MoveGlobalPosesIntoTheMapFrame(&state);
  }
  state.header.set_content_version(kStateContentVersion);
  return state;
}

}  // namespace state
}  // namespace thermal_slam
