#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_CURING_TEST_UTIL_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_CURING_TEST_UTIL_H_

#include <string>

#include "common/lua_configuration.h"
#include "common/time.h"
#include "glog/logging.h"
#include "proto/curing_options.pb.h"
#include "thermal_slam/curing/site_series.h"

namespace thermal_slam {
namespace curing {
namespace testing {

// The shipped defaults (configuration_files/curing.lua).
inline proto::CuringOptions DefaultCuringOptions() {
  const common::ConfigurationFileResolver resolver(
      {std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files"});
  proto::CuringOptions options;
  const absl::Status status = common::LoadLuaConfigurationFromString(
      resolver, "include \"curing.lua\"\nreturn CURING", "curing defaults",
      &options);
  CHECK(status.ok()) << status;
  return options;
}

// 2026-06-01T08:00:00Z plus 'hours'.
inline common::Time Hours(double hours) {
  return common::TimeFromSeconds(1780300800. + hours * 3600.);
}

inline Sample MakeSample(int64_t session_id, double hours, double temperature) {
  Sample sample;
  sample.session_id = session_id;
  sample.time = Hours(hours);
  sample.temperature = static_cast<float>(temperature);
  sample.standard_deviation = 0.2f;
  sample.num_views = 3;
  return sample;
}

}  // namespace testing
}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_CURING_TEST_UTIL_H_
