#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_PAIR_CACHE_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_PAIR_CACHE_H_

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "common/rigid_transform.h"
#include "mapping/id.h"
#include "thermal_slam/thermal/thermal_residual.h"

namespace thermal_slam {
namespace thermal {

// The point correspondences of the thermal residual pairs (i, j) from one
// pose graph optimisation to the next. Searching a pair's correspondences
// means decoding and indexing node j's cloud, most of the residuals' cost; a
// pair whose relative pose j_from_i has moved less than the thresholds since
// would find the same points, so it keeps them.
//
// One optimisation: for each pair, Reuse() and Get() its correspondences, or
// else Store() what was searched; then Commit(). Pairs that took part in
// neither are forgotten at Commit(). Points, normals and temperatures are
// kept in single precision, the clouds' own (so they come back exactly), the
// fitted temperature gradient in double: 64 bytes per correspondence.
// Not thread-safe.
class ThermalPairCache {
 public:
  using Key = std::pair<mapping::NodeId, mapping::NodeId>;

  // Reuse while the relative pose has moved at most 'max_translation' (m) and
  // 'max_rotation' (rad); both 0: never reuse.
  ThermalPairCache(double max_translation, double max_rotation)
      : max_translation_(max_translation), max_rotation_(max_rotation) {}

  bool reuse_enabled() const {
    return max_translation_ > 0. || max_rotation_ > 0.;
  }

  // True (and the pair is kept for this optimisation) if the pair was
  // searched before at a relative pose within the thresholds of 'j_from_i'.
  bool Reuse(const Key& key, const common::Rigid2d& j_from_i);
  // The correspondences just searched for 'key' at 'j_from_i'.
  void Store(const Key& key, const common::Rigid2d& j_from_i,
             const std::vector<ThermalCorrespondence>& correspondences);
  // The pair's correspondences of this optimisation (reused or stored).
  // CHECK-fails if the pair was neither.
  std::vector<ThermalCorrespondence> Get(const Key& key) const;
  // Ends the optimisation: the pairs of this one become the ones to reuse.
  void Commit();
  // Forgets everything (after the final optimisation).
  void Clear();

  // Pairs kept and their correspondences' bytes (of the last Commit()).
  size_t num_pairs() const { return previous_.size(); }
  int64_t num_bytes() const;

 private:
  struct Stored {
    Eigen::Vector3f a;
    float temperature_a;
    Eigen::Vector3f b;
    Eigen::Vector2f normal_b;
    float temperature_b;
    Eigen::Vector3d gradient_b;
  };
  struct Entry {
    common::Rigid2d j_from_i;
    std::vector<Stored> correspondences;
  };

  const double max_translation_;
  const double max_rotation_;
  std::map<Key, Entry> previous_;  // as of the last Commit()
  std::map<Key, Entry> current_;   // this optimisation
};

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_PAIR_CACHE_H_
