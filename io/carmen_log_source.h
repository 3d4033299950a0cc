#ifndef THERMAL_SLAM_IO_CARMEN_LOG_SOURCE_H_
#define THERMAL_SLAM_IO_CARMEN_LOG_SOURCE_H_

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "io/carmen_line_clock.h"
#include "io/carmen_line_parser.h"
#include "io/text_line_reader.h"
#include "proto/thermal_slam_options.pb.h"
#include "sensor/sensor_source.h"

namespace thermal_slam {
namespace io {

// A SensorSource over one or more CARMEN logs (plain or gzip-compressed), read
// in sequence: the format of the Radish / Freiburg 2D laser datasets.
//
// What is delivered:
//  - Laser scans from one laser message type, chosen by sensors.laser.topic
//  when
//    it names one ("FLASER", "RLASER", "ROBOTLASER1"), else by
//    source.carmen.laser_message; they carry the sensor id sensors.laser.topic
//    (or the message name when that topic is empty) and frame id = the message
//    name. Beam i is at start_angle + i * angular_resolution: for old-format
//    FLASER/RLASER lines, which store no geometry, CARMEN's own assumption
//    (OldFormatAngularResolution(), from -90 degrees). Beams that are NaN/inf,
//    <= 0, below sensors.laser.min_range, or at/beyond the max range (the
//    smaller of sensors.laser.max_range and, for ROBOTLASER1, the line's
//    maximum_range) are dropped and counted; a scan left with no beams is still
//    delivered. ROBOTLASER1 remissions become intensities when there is one per
//    beam.
//  - Odometry as selected by sensors.odometry.topic: "ODOM" for the ODOM lines,
//    "<laser message>/odometry" (e.g. "FLASER/odometry") for the robot's
//    odometry pose stored in each laser line (delivered right after its scan,
//    with the same stamp), "" for none. Frame id "odom".
//  - Stamps: the ipc_timestamp, parsed from its decimal text to the nanosecond.
//    With source.carmen.order_by_line they pass through CarmenLineClock
//    (strictly increasing per sensor id, see there); without it they are used
//    exactly as written and a message not after the previous message of its
//    sensor id is rejected and counted.
// What is skipped and counted: comment lines ("#", under the topic "#"), blank
// lines, PARAM, SYNC, NEFF, the laser types not selected, ODOM when not
// selected, and any other message type (under its message name). A malformed
// line (wrong field count, a non-numeric field) is rejected and counted under
// the sensor id it would have had, with the file and line number in the reason.
// A line with a NUL byte (a binary file), a damaged gzip stream or a read error
// ends the input with an error naming the file and the last line read; every
// message before it was delivered.
class CarmenLogSource : public sensor::SensorSource {
 public:
  // What the source saw, beyond the per-topic report.
  struct Stats {
    int64_t lines = 0;          // lines read
    int64_t comment_lines = 0;  // starting with '#'
    int64_t blank_lines = 0;
    int64_t malformed_lines = 0;  // rejected with a reason
    // Message lines skipped because this source does not read them, by name.
    std::map<std::string, int64_t> skipped_by_message;
    // order_by_line: stamps replaced by CarmenLineClock, by sensor id.
    std::map<std::string, int64_t> replaced_stamps;
  };

  // InvalidArgument for inconsistent options (naming the key), NotFound for an
  // input path that does not exist.
  static absl::StatusOr<std::unique_ptr<CarmenLogSource>> Create(
      const proto::ThermalSlamOptions& options,
      const std::vector<std::string>& input_paths);

  absl::StatusOr<std::optional<sensor::SensorMessage>> Next() override;
  double Progress() const override;
  const sensor::SourceReport& report() const override { return report_; }
  const Stats& stats() const { return stats_; }

  // The sensor ids this source delivers under.
  const std::string& laser_sensor_id() const { return laser_sensor_id_; }
  // Empty when no odometry is delivered.
  const std::string& odometry_sensor_id() const { return odometry_sensor_id_; }

 private:
  enum class OdometrySource { kNone, kOdomLines, kLaserLines };

  CarmenLogSource() = default;
  // Reads lines until one gives messages (queued in pending_), the input ends
  // (false) or an error ends it.
  absl::StatusOr<bool> ReadMessages();
  void ProcessLine(const std::string& line);
  void ProcessLaserLine(const std::vector<absl::string_view>& fields);
  void ProcessOdometryLine(const std::vector<absl::string_view>& fields);
  // The delivered stamp, or nullopt if the message is rejected (counted).
  std::optional<common::Time> StampFor(const std::string& sensor_id,
                                       const CarmenStamp& stamp);
  void RejectMalformed(const std::string& sensor_id, const std::string& what);
  std::string Position() const;  // "file:line"

  // Configuration.
  std::vector<std::string> paths_;
  std::string laser_message_;
  std::string laser_sensor_id_;
  OdometrySource odometry_source_ = OdometrySource::kNone;
  std::string odometry_sensor_id_;
  // Range limits and no-return codes (sensors.laser).
  proto::LaserOptions laser_;
  bool order_by_line_ = false;
  std::unique_ptr<CarmenLineClock> clock_;

  // State.
  size_t next_path_ = 0;
  std::unique_ptr<TextLineReader> reader_;
  int64_t total_bytes_ = 0;
  int64_t finished_bytes_ = 0;
  bool finished_ = false;
  absl::Status error_;
  std::deque<sensor::SensorMessage> pending_;
  std::map<std::string, common::Time> last_stamp_;  // without order_by_line
  int64_t listed_rejections_ = 0;
  sensor::SourceReport report_;
  Stats stats_;
};

// Registers CarmenLogSource as the source type "carmen" (source.type in Lua).
// Calling it again has no effect.
void RegisterCarmenLogSource();

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_CARMEN_LOG_SOURCE_H_
