#include "mapping/probability_values.h"

#include <cmath>

#include "common/math.h"

namespace thermal_slam {
namespace mapping {
namespace {

// Quantized values 1..kValueCount-1 span [kMinCorrespondenceCost,
// kMaxCorrespondenceCost] linearly.
constexpr float kScale = (kMaxCorrespondenceCost - kMinCorrespondenceCost) /
                         static_cast<float>(kValueCount - 2);

std::vector<float> ComputeValueToCorrespondenceCostTable() {
  std::vector<float> table(2 * kValueCount);
  for (int value = 0; value < 2 * kValueCount; ++value) {
    const int stripped = value & (kValueCount - 1);
    table[value] = stripped == kUnknownValue
                       ? kMaxCorrespondenceCost
                       : kMinCorrespondenceCost + kScale * (stripped - 1);
  }
  return table;
}

}  // namespace

float ClampProbability(const float probability) {
  return common::Clamp(probability, kMinProbability, kMaxProbability);
}

float ClampCorrespondenceCost(const float correspondence_cost) {
  return common::Clamp(correspondence_cost, kMinCorrespondenceCost,
                       kMaxCorrespondenceCost);
}

uint16_t CorrespondenceCostToValue(const float correspondence_cost) {
  const float clamped = ClampCorrespondenceCost(correspondence_cost);
  return static_cast<uint16_t>(
      1 + std::lround((clamped - kMinCorrespondenceCost) / kScale));
}

const std::vector<float>& ValueToCorrespondenceCostTable() {
  static const std::vector<float>* const table =
      new std::vector<float>(ComputeValueToCorrespondenceCostTable());
  return *table;
}

float ValueToCorrespondenceCost(const uint16_t value) {
  return ValueToCorrespondenceCostTable()[value];
}

float ValueToProbability(const uint16_t value) {
  return 1.f - ValueToCorrespondenceCost(value);
}

std::vector<uint16_t> ComputeLookupTableToApplyOdds(const float odds) {
  std::vector<uint16_t> table(kValueCount);
  table[kUnknownValue] =
      CorrespondenceCostToValue(1.f - ProbabilityFromOdds(odds)) +
      kUpdateMarker;
  for (int value = 1; value < kValueCount; ++value) {
    const float probability =
        1.f - ValueToCorrespondenceCost(static_cast<uint16_t>(value));
    table[value] = CorrespondenceCostToValue(
                       1.f - ProbabilityFromOdds(odds * Odds(probability))) +
                   kUpdateMarker;
  }
  return table;
}

}  // namespace mapping
}  // namespace thermal_slam
