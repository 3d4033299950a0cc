#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_STRENGTH_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_STRENGTH_H_

#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "common/time.h"
#include "proto/curing_options.pb.h"
#include "thermal_slam/curing/maturity.h"

namespace thermal_slam {
namespace curing {

// Strength-maturity relations of ASTM C1074 appendix X1:
//  - logarithmic (Plowman 1956): S = a + b ln(M), M the Nurse-Saul factor in
//    degC h; reported as 0 where the line is negative or M = 0;
//  - hyperbolic (Carino 1984, "The maturity method: theory and application",
//    ASTM J. Cem. Concr. Aggr. 6(2)): S = S_u k (t_e - t_0) /
//    (1 + k (t_e - t_0)), t_e the equivalent age (h); 0 before t_0.

// Rejects a calibration that is not increasing in maturity or has
// non-finite coefficients, naming the option.
absl::Status CheckStrengthCalibration(
    const proto::StrengthCalibrationOptions& options);

// The strength (MPa) the next step needs: required_fraction_of_specified_
// strength * specified_strength when the fraction is given, else
// required_strength.
double RequiredStrength(const proto::StrengthCalibrationOptions& options);

// "5.0 MPa" or "21.0 MPa (70 % of f'c = 30 MPa)".
std::string DescribeRequiredStrength(
    const proto::StrengthCalibrationOptions& options);

// Estimated strength (MPa) at the given maturity.
double EstimateStrength(const MaturitySample& maturity,
                        const proto::StrengthCalibrationOptions& options);

// The first time 'curve' reaches RequiredStrength(options) (linear between
// the curve's samples: strength grows with maturity); nullopt if it does not.
std::optional<common::Time> TimeAtRequiredStrength(
    const std::vector<MaturitySample>& curve,
    const proto::StrengthCalibrationOptions& options);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_STRENGTH_H_
