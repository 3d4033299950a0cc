#include "mapping/pose_graph/fixed_ratio_sampler.h"

#include "glog/logging.h"

namespace thermal_slam {
namespace mapping {

FixedRatioSampler::FixedRatioSampler(const double ratio) : ratio_(ratio) {
  CHECK_GE(ratio, 0.);
  CHECK_LE(ratio, 1.);
}

bool FixedRatioSampler::Pulse() {
  ++num_pulses_;
  if (static_cast<double>(num_samples_) <
      ratio_ * static_cast<double>(num_pulses_)) {
    ++num_samples_;
    return true;
  }
  return false;
}

}  // namespace mapping
}  // namespace thermal_slam
