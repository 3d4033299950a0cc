#include "thermal_slam/thermal/thermal_pair_cache.h"

#include <cmath>

#include "glog/logging.h"

namespace thermal_slam {
namespace thermal {

bool ThermalPairCache::Reuse(const Key& key, const common::Rigid2d& j_from_i) {
  if (!reuse_enabled()) return false;
  const auto it = previous_.find(key);
  if (it == previous_.end()) return false;
  const common::Rigid2d change = it->second.j_from_i.inverse() * j_from_i;
  if (change.translation().norm() > max_translation_ ||
      std::abs(change.rotation().angle()) > max_rotation_) {
    return false;
  }
  current_.insert(previous_.extract(it));
  return true;
}

void ThermalPairCache::Store(
    const Key& key, const common::Rigid2d& j_from_i,
    const std::vector<ThermalCorrespondence>& correspondences) {
  Entry& entry = current_[key];
  entry.j_from_i = j_from_i;
  entry.correspondences.clear();
  entry.correspondences.reserve(correspondences.size());
  for (const ThermalCorrespondence& c : correspondences) {
    entry.correspondences.push_back(
        Stored{c.a.cast<float>(), static_cast<float>(c.temperature_a),
               c.b.cast<float>(), c.normal_b.cast<float>(),
               static_cast<float>(c.temperature_b), c.gradient_b});
  }
}

std::vector<ThermalCorrespondence> ThermalPairCache::Get(const Key& key) const {
  const auto it = current_.find(key);
  CHECK(it != current_.end()) << "pair " << key.first << " - " << key.second
                              << " was neither reused nor stored";
  std::vector<ThermalCorrespondence> correspondences;
  correspondences.reserve(it->second.correspondences.size());
  for (const Stored& c : it->second.correspondences) {
    correspondences.push_back(ThermalCorrespondence{
        c.a.cast<double>(), c.temperature_a, c.b.cast<double>(),
        c.normal_b.cast<double>(), c.gradient_b, c.temperature_b});
  }
  return correspondences;
}

void ThermalPairCache::Commit() {
  previous_ = std::move(current_);
  current_.clear();
}

void ThermalPairCache::Clear() {
  previous_.clear();
  current_.clear();
}

int64_t ThermalPairCache::num_bytes() const {
  int64_t bytes = 0;
  for (const auto& [key, entry] : previous_) {
    bytes +=
        static_cast<int64_t>(entry.correspondences.size() * sizeof(Stored));
  }
  return bytes;
}

}  // namespace thermal
}  // namespace thermal_slam
