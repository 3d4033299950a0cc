#ifndef THERMAL_SLAM_SENSOR_SOURCE_REPORT_H_
#define THERMAL_SLAM_SENSOR_SOURCE_REPORT_H_

#include <cstdint>
#include <map>
#include <string>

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

struct SourceReport {
  std::map<std::string, TopicReport> topics;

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
