#ifndef THERMAL_SLAM_MAPPING_POSE_GRAPH_FIXED_RATIO_SAMPLER_H_
#define THERMAL_SLAM_MAPPING_POSE_GRAPH_FIXED_RATIO_SAMPLER_H_

#include <cstdint>

namespace thermal_slam {
namespace mapping {

// Deterministically selects a fixed fraction of a stream of events: Pulse()
// returns true whenever the fraction taken so far is below 'ratio' (so the
// first event is always taken unless 'ratio' is 0).
class FixedRatioSampler {
 public:
  // 'ratio' in [0, 1].
  explicit FixedRatioSampler(double ratio);

  bool Pulse();

 private:
  const double ratio_;
  int64_t num_pulses_ = 0;
  int64_t num_samples_ = 0;
};

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_POSE_GRAPH_FIXED_RATIO_SAMPLER_H_
