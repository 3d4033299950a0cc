#include "sensor/source_report.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace thermal_slam {
namespace sensor {

DamageTotals TotalDamage(const std::vector<DamagedPart>& parts) {
  DamageTotals totals;
  for (const DamagedPart& part : parts) {
    totals.bytes += part.size;
    if (part.messages_lost < 0) {
      totals.some_unknown = true;
    } else {
      totals.messages_lost += part.messages_lost;
    }
  }
  return totals;
}

std::string ToString(const SourceReport& report) {
  std::string out;
  for (const auto& [topic, counts] : report.topics) {
    absl::StrAppendFormat(&out, "%-32s %8d messages, %d rejected", topic,
                          counts.messages, counts.rejected);
    for (const auto& [reason, count] : counts.rejected_reasons) {
      absl::StrAppendFormat(&out, "; %d %s", count, reason);
    }
    for (const auto& [reason, count] : counts.dropped_beams) {
      absl::StrAppendFormat(&out, "; %d beams dropped: %s", count, reason);
    }
    out += "\n";
  }
  return out;
}

}  // namespace sensor
}  // namespace thermal_slam
