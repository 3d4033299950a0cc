#include "thermal_slam/thermal/wall_texture_map.h"

#include <algorithm>
#include <cmath>

#include "glog/logging.h"

namespace thermal_slam {
namespace thermal {
namespace {

// 21 bits per axis: +-1 048 576 voxels (+-21 km at 2 cm).
constexpr int64_t kAxisBits = 21;
constexpr int64_t kAxisOffset = int64_t{1} << (kAxisBits - 1);
constexpr uint64_t kAxisMask = (uint64_t{1} << kAxisBits) - 1;

}  // namespace

WallTextureMap::WallTextureMap(const double voxel_size,
                               const int64_t max_voxels)
    : voxel_size_(voxel_size), max_voxels_(max_voxels) {
  CHECK_GT(voxel_size, 0.);
  CHECK_GT(max_voxels, 0);
}

uint64_t WallTextureMap::Key(const int64_t x, const int64_t y,
                             const int64_t z) {
  return (static_cast<uint64_t>(x + kAxisOffset) & kAxisMask) |
         ((static_cast<uint64_t>(y + kAxisOffset) & kAxisMask) << kAxisBits) |
         ((static_cast<uint64_t>(z + kAxisOffset) & kAxisMask)
          << (2 * kAxisBits));
}

void WallTextureMap::Insert(const std::vector<TexturePoint>& points,
                            const double time_s) {
  const double inverse = 1. / voxel_size_;
  for (const TexturePoint& point : points) {
    if (!std::isfinite(point.temperature) || !point.position.allFinite()) {
      continue;
    }
    Voxel& voxel =
        voxels_[Key(std::lround(std::floor(point.position.x() * inverse)),
                    std::lround(std::floor(point.position.y() * inverse)),
                    std::lround(std::floor(point.position.z() * inverse)))];
    voxel.temperature_sum += point.temperature;
    voxel.count += 1.f;
    voxel.last_seen_s = time_s;
  }
  if (num_voxels() > max_voxels_) ForgetOldest();
}

void WallTextureMap::ForgetSeenBefore(const double time_s) {
  absl::erase_if(voxels_, [time_s](const auto& entry) {
    return entry.second.last_seen_s < time_s;
  });
}

void WallTextureMap::ForgetOldest() {
  std::vector<double> times;
  times.reserve(voxels_.size());
  for (const auto& [key, voxel] : voxels_) times.push_back(voxel.last_seen_s);
  std::nth_element(times.begin(), times.begin() + times.size() / 2,
                   times.end());
  ForgetSeenBefore(times[times.size() / 2]);
}

template <bool kWithGradient, typename FindVoxel>
std::optional<WallTextureMap::ValueAndGradient> WallTextureMap::Interpolate(
    const Eigen::Vector3f& position, FindVoxel&& find_voxel) const {
  // Voxel centres at (i + 1/2) * voxel_size: interpolate between the two
  // centres around the position along x and y.
  const double fx = position.x() / voxel_size_ - 0.5;
  const double fy = position.y() / voxel_size_ - 0.5;
  const int64_t x0 = std::lround(std::floor(fx));
  const int64_t y0 = std::lround(std::floor(fy));
  const int64_t z = std::lround(std::floor(position.z() / voxel_size_));
  const double ax = fx - x0;
  const double ay = fy - y0;
  double weight_sum = 0.;
  double value_sum = 0.;
  // d/d(ax) and d/d(ay) of both sums, for the gradient.
  double weight_dx = 0., weight_dy = 0., value_dx = 0., value_dy = 0.;
  for (int dy = 0; dy < 2; ++dy) {
    for (int dx = 0; dx < 2; ++dx) {
      const Voxel* const voxel = find_voxel(Key(x0 + dx, y0 + dy, z));
      if (voxel == nullptr) continue;
      const double weight_x = dx ? ax : 1. - ax;
      const double weight_y = dy ? ay : 1. - ay;
      const double weight = weight_x * weight_y;
      weight_sum += weight;
      value_sum += weight * voxel->temperature_sum / voxel->count;
      if (kWithGradient) {
        const double mean = voxel->temperature_sum / voxel->count;
        const double d_weight_x = (dx ? 1. : -1.) * weight_y;
        const double d_weight_y = (dy ? 1. : -1.) * weight_x;
        weight_dx += d_weight_x;
        weight_dy += d_weight_y;
        value_dx += d_weight_x * mean;
        value_dy += d_weight_y * mean;
      }
    }
  }
  if (weight_sum < 0.25) return std::nullopt;
  ValueAndGradient result;
  result.value = static_cast<float>(value_sum / weight_sum);
  if (kWithGradient) {
    // The quotient rule on value_sum / weight_sum, and d(ax)/dx = 1 / voxel.
    const double scale = 1. / (weight_sum * weight_sum * voxel_size_);
    result.gradient =
        Eigen::Vector2d(value_dx * weight_sum - value_sum * weight_dx,
                        value_dy * weight_sum - value_sum * weight_dy)
            .cast<float>() *
        static_cast<float>(scale);
  }
  return result;
}

const WallTextureMap::Voxel* WallTextureMap::Find(const uint64_t key) const {
  const auto it = voxels_.find(key);
  return it == voxels_.end() ? nullptr : &it->second;
}

std::optional<float> WallTextureMap::Lookup(
    const Eigen::Vector3f& position) const {
  const std::optional<ValueAndGradient> found =
      Interpolate<false>(position, [this](uint64_t key) { return Find(key); });
  if (!found.has_value()) return std::nullopt;
  return found->value;
}

std::optional<WallTextureMap::ValueAndGradient>
WallTextureMap::LookupWithGradient(const Eigen::Vector3f& position) const {
  return Interpolate<true>(position,
                           [this](uint64_t key) { return Find(key); });
}

void WallTextureMap::LookupAtOffsets(
    const Eigen::Vector3f& position,
    const std::vector<Eigen::Vector3f>& offsets,
    std::vector<std::optional<float>>* values) const {
  // Nearby offsets share voxels: remember the last few found (or missing).
  constexpr int kRemembered = 8;
  std::pair<uint64_t, const Voxel*> remembered[kRemembered];
  int num_remembered = 0;
  int next = 0;
  const auto find_voxel = [&](const uint64_t key) {
    for (int i = 0; i < num_remembered; ++i) {
      if (remembered[i].first == key) return remembered[i].second;
    }
    const Voxel* const voxel = Find(key);
    remembered[next] = {key, voxel};
    next = (next + 1) % kRemembered;
    num_remembered = std::min(num_remembered + 1, kRemembered);
    return voxel;
  };
  values->clear();
  values->reserve(offsets.size());
  for (const Eigen::Vector3f& offset : offsets) {
    const std::optional<ValueAndGradient> found =
        Interpolate<false>(position + offset, find_voxel);
    values->push_back(found.has_value() ? std::optional<float>(found->value)
                                        : std::nullopt);
  }
}

}  // namespace thermal
}  // namespace thermal_slam
