#include "thermal_slam/calibration/coarse_search.h"

#include <cmath>

#include "glog/logging.h"

namespace thermal_slam {
namespace calibration {

void CoarseSearch(const CalibrationProblemInputs& inputs,
                  const ParameterArray& steps, const ParameterArray& windows,
                  const int sweeps, CameraCorrection* correction) {
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    for (int i = 0; i < kNumParameters; ++i) {
      if (!(steps[i] > 0.) || !(windows[i] > 0.)) continue;
      const int n = static_cast<int>(std::ceil(windows[i] / steps[i]));
      double best_value = ParameterValue(i, *correction);
      double best_score = ConsistencyScore(inputs, *correction);
      CameraCorrection candidate = *correction;
      for (int k = -n; k <= n; ++k) {
        const double value = k * windows[i] / n;
        ParameterValue(i, &candidate) = value;
        const double score = ConsistencyScore(inputs, candidate);
        if (score < best_score ||
            (score == best_score && std::abs(value) < std::abs(best_value))) {
          best_score = score;
          best_value = value;
        }
      }
      ParameterValue(i, correction) = best_value;
      VLOG(1) << "coarse search " << ParameterName(i) << ": " << best_value
              << " (score " << best_score << ")";
    }
  }
}

}  // namespace calibration
}  // namespace thermal_slam
