#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_MATURITY_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_MATURITY_H_

#include <vector>

#include "common/time.h"
#include "proto/curing_options.pb.h"
#include "thermal_slam/curing/temperature_history.h"

namespace thermal_slam {
namespace curing {

// Maturity functions of ASTM C1074-19 ("Standard Practice for Estimating
// Concrete Strength by the Maturity Method"):
//  - Nurse-Saul temperature-time factor (eq. 1): M = sum (T_a - T0) dt, with
//    T_a the average temperature of an interval and T0 the datum temperature;
//    intervals with T_a below T0 contribute zero (degC h).
//  - Equivalent age at the reference temperature T_r (eq. 2, the Arrhenius
//    function): t_e = sum exp(-E/R (1/T_a - 1/T_r)) dt, T_a and T_r in
//    kelvin (h).
// The activation energy E is constant, or follows Freiesleben Hansen &
// Pedersen (1977, "Maleinstrument til kontrol af betons haerdning", Nordisk
// Betong 1): E = 33.5 kJ/mol for T >= 20 degC and
// E = 33.5 + 1.47 (20 - T) kJ/mol below.

// The universal gas constant (J/(mol K)).
constexpr double kGasConstant = 8.314462618;
constexpr double kZeroCelsiusInKelvin = 273.15;

// E (J/mol) at 'temperature' (degC).
double ActivationEnergy(double temperature,
                        const proto::MaturityOptions& options);

// d M / d t (degC): max(0, T - T0).
double NurseSaulRate(double temperature, const proto::MaturityOptions& options);

// d t_e / d t: exp(-E/R (1/T - 1/T_r)), kelvin inside the exponent.
double ArrheniusAgeFactor(double temperature,
                          const proto::MaturityOptions& options);

// Cumulative maturity at 'time'.
struct MaturitySample {
  common::Time time;
  double temperature_time_factor = 0.;  // Nurse-Saul M, degC h
  double equivalent_age_hours = 0.;     // t_e at the reference temperature
};

// The running sums from history.start() to min(until, history.end()): one
// sample at start() (zeros), then one at the end of every sub-interval. Each
// span between knots is cut into ceil(span / integration_step_hours) equal
// sub-intervals; T_a of a sub-interval is the interpolated temperature at its
// middle (the exact average on a straight line). Empty for an empty history or
// 'until' before start().
std::vector<MaturitySample> IntegrateMaturity(
    const TemperatureHistory& history, common::Time until,
    const proto::CuringInterpolationOptions& interpolation,
    const proto::MaturityOptions& maturity);

// The cumulative values of 'curve' at 'time' (linear between its samples;
// the last sample after its end, zeros before its start).
MaturitySample MaturityAt(const std::vector<MaturitySample>& curve,
                          common::Time time);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_MATURITY_H_
