#ifndef THERMAL_SLAM_MAPPING_PROBABILITY_VALUES_H_
#define THERMAL_SLAM_MAPPING_PROBABILITY_VALUES_H_

#include <cstdint>
#include <vector>

namespace thermal_slam {
namespace mapping {

// Grid cells store the correspondence cost c = 1 - p (p: occupancy probability)
// quantized to 15 bits: 0 means unknown, 1..32767 map linearly onto [kMinValue,
// kMaxValue]. Bit 15 marks a cell already updated by the current scan (see
// ProbabilityGrid::ApplyLookupTable), so each cell changes at most once per
// scan. The bounds keep every cell revisable: no cell ever becomes certain.
constexpr float kMinProbability = 0.1f;
constexpr float kMaxProbability = 1.f - kMinProbability;
constexpr float kMinCorrespondenceCost = 1.f - kMaxProbability;
constexpr float kMaxCorrespondenceCost = 1.f - kMinProbability;
constexpr uint16_t kUnknownValue = 0;
constexpr uint16_t kUpdateMarker = 1u << 15;
constexpr int kValueCount = 1 << 15;

inline float Odds(float probability) {
  return probability / (1.f - probability);
}
inline float ProbabilityFromOdds(float odds) { return odds / (odds + 1.f); }

// Clamps to [kMinProbability, kMaxProbability] / [kMinCorrespondenceCost,
// kMaxCorrespondenceCost].
float ClampProbability(float probability);
float ClampCorrespondenceCost(float correspondence_cost);

// Quantization: cost in [kMinCorrespondenceCost, kMaxCorrespondenceCost]
// (values outside are clamped) to 1..32767, and back.
// ValueToCorrespondenceCost(0) is kMaxCorrespondenceCost (unknown = as
// improbable as possible).
uint16_t CorrespondenceCostToValue(float correspondence_cost);
float ValueToCorrespondenceCost(uint16_t value);
float ValueToProbability(uint16_t value);

// A table of kValueCount entries: entry v is the value after multiplying the
// occupancy odds of value v by 'odds' (for v = unknown, the cell becomes
// ProbabilityFromOdds(odds)), with kUpdateMarker set.
std::vector<uint16_t> ComputeLookupTableToApplyOdds(float odds);

// The shared tables, precomputed once: ValueToCorrespondenceCost for all 2^16
// values (marker bit ignored).
const std::vector<float>& ValueToCorrespondenceCostTable();

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_PROBABILITY_VALUES_H_
