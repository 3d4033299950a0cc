#ifndef THERMAL_SLAM_SENSOR_SOURCE_REPORT_H_
#define THERMAL_SLAM_SENSOR_SOURCE_REPORT_H_

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace thermal_slam {
namespace sensor {

// What a source read from its input, per sensor id (topic).
struct TopicReport {
  int64_t messages = 0;  // messages delivered
  int64_t rejected = 0;  // messages dropped whole
  // Why messages were dropped, with counts, e.g. {"time went backwards", 3}.
  std::map<std::string, int64_t> rejected_reasons;
  // Beams removed from delivered scans (NaN, inf, out of range), with counts.
  std::map<std::string, int64_t> dropped_beams;
};

// A part of an input that was damaged and skipped (a bag chunk, an index, a
// truncated tail, a message that does not decode); the source read on after
// it.
struct DamagedPart {
  std::string path;
  int64_t position = -1;       // byte offset in the file; -1: not known
  int64_t size = 0;            // bytes skipped
  int64_t messages_lost = -1;  // on all topics; -1: not known
  std::string reason;
};

// What the damaged parts of an input lost, summed.
struct DamageTotals {
  int64_t bytes = 0;
  int64_t messages_lost = 0;  // of the parts where it is known
  bool some_unknown = false;  // a part whose message count is not known
};
DamageTotals TotalDamage(const std::vector<DamagedPart>& parts);

struct SourceReport {
  std::map<std::string, TopicReport> topics;
  std::vector<DamagedPart> damaged_parts;  // in the order they were found

  void CountMessage(const std::string& topic) { ++topics[topic].messages; }
  void CountRejected(const std::string& topic, const std::string& reason) {
    TopicReport& report = topics[topic];
    ++report.rejected;
    ++report.rejected_reasons[reason];
  }
  void CountDroppedBeams(const std::string& topic, const std::string& reason,
                         int64_t count) {
    if (count > 0) topics[topic].dropped_beams[reason] += count;
  }
};

// A table a person reads: one line per topic with its counts and reasons.
std::string ToString(const SourceReport& report);

}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_SOURCE_REPORT_H_
