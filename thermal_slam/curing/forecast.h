#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_FORECAST_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_FORECAST_H_

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/time.h"
#include "proto/curing_options.pb.h"
#include "thermal_slam/curing/site_analysis.h"
#include "thermal_slam/curing/site_series.h"

namespace thermal_slam {
namespace curing {

// The readiness forecast (CuringForecastOptions): when each measurement point
// and each wall reaches the required strength.
//
// The strength relation reads one maturity index: the Nurse-Saul factor M
// (logarithmic form) or the equivalent age t_e (hyperbolic form). The required
// strength is a required index value; from a point's latest sample on, the
// index grows at the rate of an assumed temperature. The expected time uses
// the assumption; the band is the earliest and the latest of the assumption
// temperature_uncertainty warmer, colder, and of the index rate the point
// showed over its latest rate_samples samples held on (it catches a trend the
// assumption misses, e.g. concrete still cooling after the hydration peak),
// each with the most (early bound) and the least (late bound) maturity the
// unmeasured time between the pour and the point's first sample allows (a
// ramp from the placement temperature, or the first sample held).

// Rows of a forecast CSV: "time,temperature" header, then RFC 3339 time and
// degC per line; '#' comments and blank lines are skipped; times strictly
// increasing. Errors name the file and the line.
absl::StatusOr<std::vector<std::pair<common::Time, double>>> ReadForecastCsv(
    const std::string& path);

// What temperature a point is assumed to have after its latest sample.
class TemperatureAssumption {
 public:
  // Reads forecast_csv for FORECAST_CSV. The options must pass
  // CheckForecastOptions.
  static absl::StatusOr<TemperatureAssumption> FromOptions(
      const proto::CuringForecastOptions& options);

  // True when the temperature does not depend on the time (each point holds
  // its latest reading).
  bool holds_latest() const {
    return mode_ == proto::CuringForecastOptions::HOLD_LAST_TEMPERATURE;
  }
  // degC at 'time' for a point whose latest sample read 'latest' degC.
  double At(common::Time time, double latest) const;
  // E.g. "each point keeps its latest measured temperature".
  std::string Describe() const;

 private:
  proto::CuringForecastOptions::Temperature mode_ =
      proto::CuringForecastOptions::HOLD_LAST_TEMPERATURE;
  std::vector<double> profile_;
  double utc_offset_hours_ = 0.;
  std::string csv_path_;
  std::vector<std::pair<common::Time, double>> series_;
};

// Rejects options the forecast cannot use, naming the key.
absl::Status CheckForecastOptions(const proto::CuringForecastOptions& options);

enum class ForecastState {
  kNoData,    // the point has no sample
  kReached,   // its measured maturity reached the required strength
  kForecast,  // not yet: expected time and band
};

struct PointForecast {
  ForecastState state = ForecastState::kNoData;
  // kReached: all three are the time it was reached. kForecast: the expected
  // time and the band; nullopt is "not within the horizon".
  std::optional<common::Time> expected, earliest, latest;
};

// A wall's readiness, from left to right in the site plan's legend.
enum class WallStatus {
  kReady,    // the wall_fraction of its points reached the strength
  kOnTrack,  // expected within the horizon (and the plan, when there is one)
  kAtRisk,   // the late bound is after the plan or beyond the horizon, or
             // alerts earlier than the wall's latest session
  kAlert,    // alerts in the wall's latest session
  kNoData,   // no point of the wall was ever measured
};

// "ready", "on track", "at risk", "alert", "no data".
std::string WallStatusName(WallStatus status);

struct WallForecast {
  int64_t wall_id = 0;
  int num_points = 0;
  int num_measured = 0;  // points with a sample
  int num_reached = 0;
  // The wall_fraction quantile over its measured points (the slowest
  // 1 - wall_fraction decide); when ready, the time it became ready.
  bool ready = false;
  std::optional<common::Time> expected, earliest, latest;
  // When the plan needs it ready (pour + planned_hours_after_pour).
  std::optional<common::Time> planned;
  WallStatus status = WallStatus::kNoData;
  // Why, in plain words.
  std::string reason;
};

struct SiteForecast {
  common::Time evaluation_time;  // the latest session
  common::Time horizon_end;
  std::string assumption;             // TemperatureAssumption::Describe()
  std::string required_strength;      // DescribeRequiredStrength()
  std::vector<PointForecast> points;  // SiteSeries::points order
  std::vector<WallForecast> walls;    // SiteSeries::walls order
};

// The forecast of every point and wall of an analysed site.
absl::StatusOr<SiteForecast> ForecastSite(const SiteSeries& site,
                                          const SiteAnalysis& analysis,
                                          const proto::CuringOptions& options);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_FORECAST_H_
