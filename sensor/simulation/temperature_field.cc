#include "sensor/simulation/temperature_field.h"

#include <cmath>
#include <cstdint>

#include "common/math.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {
namespace {

// Hash of an integer lattice point to [-1, 1] (a 64-bit mix, SplitMix64).
double LatticeValue(int64_t x, int64_t y, int64_t z) {
  uint64_t h = static_cast<uint64_t>(x) * 0x9E3779B97F4A7C15ull ^
               static_cast<uint64_t>(y) * 0xC2B2AE3D27D4EB4Full ^
               static_cast<uint64_t>(z) * 0x165667B19E3779F9ull;
  h ^= h >> 30;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 27;
  h *= 0x94D049BB133111EBull;
  h ^= h >> 31;
  return static_cast<double>(h >> 11) / static_cast<double>(1ull << 52) - 1.;
}

double SmoothStep(double t) { return t * t * (3. - 2. * t); }

double ValueNoise(const Eigen::Vector3d& p) {
  const Eigen::Vector3d cell = p.array().floor();
  const Eigen::Vector3d f = p - cell;
  const int64_t x = static_cast<int64_t>(cell.x());
  const int64_t y = static_cast<int64_t>(cell.y());
  const int64_t z = static_cast<int64_t>(cell.z());
  const double u = SmoothStep(f.x()), v = SmoothStep(f.y()),
               w = SmoothStep(f.z());
  double result = 0.;
  for (int dz = 0; dz <= 1; ++dz) {
    for (int dy = 0; dy <= 1; ++dy) {
      for (int dx = 0; dx <= 1; ++dx) {
        const double weight =
            (dx ? u : 1. - u) * (dy ? v : 1. - v) * (dz ? w : 1. - w);
        result += weight * LatticeValue(x + dx, y + dy, z + dz);
      }
    }
  }
  return result;
}

}  // namespace

TemperatureField::TemperatureField(const proto::SimulationOptions& options,
                                   const Scene* scene, double hours_since_pour)
    : options_(options), scene_(scene), hours_since_pour_(hours_since_pour) {
  const double azimuth =
      common::DegToRad(options.temperature().sun_azimuth_degrees());
  towards_sun_ = Eigen::Vector2d(std::cos(azimuth), std::sin(azimuth));
}

double TemperatureField::HydrationRise(double age_hours) const {
  if (age_hours <= 0.) return 0.;
  const auto& t = options_.temperature();
  const double x = age_hours / t.hydration_peak_hours();
  return t.hydration_peak_rise() * x * std::exp(1. - x);
}

double TemperatureField::Texture(const Eigen::Vector3d& point) const {
  const Eigen::Vector3d p = point / options_.temperature().texture_cell_size();
  // Two octaves, normalized so the sum stays in [-1, 1].
  return (ValueNoise(p) +
          0.5 * ValueNoise(2. * p + Eigen::Vector3d(17.3, 5.1, 3.7))) /
         1.5;
}

bool TemperatureField::InWindowFrame(const Eigen::Vector3d& point,
                                     int wall_index) const {
  const proto::SimWallOptions& wall = options_.site().walls(wall_index);
  const Eigen::Vector2d from(wall.from().x(), wall.from().y());
  const Eigen::Vector2d to(wall.to().x(), wall.to().y());
  const double along = (to - from).normalized().dot(point.head<2>() - from);
  const double height = point.z() - options_.site().floor().height();
  const double band = options_.temperature().window_frame_width();
  for (const auto& opening : wall.openings()) {
    if (opening.kind() != proto::SimOpeningOptions::WINDOW) continue;
    if (along >= opening.offset() - band &&
        along <= opening.offset() + opening.width() + band &&
        height >= opening.sill_height() - band &&
        height <= opening.head_height() + band) {
      return true;
    }
  }
  return false;
}

double TemperatureField::PourOffsetHours(const Box& box) const {
  if (box.owner == Owner::kWall) {
    return options_.site().walls(box.owner_index).pour_offset_hours();
  }
  if (box.owner == Owner::kColumn) {
    return options_.site().columns(box.owner_index).pour_offset_hours();
  }
  return 0.;
}

double TemperatureField::AgeHours(const FaceId& face) const {
  return hours_since_pour_ + PourOffsetHours(scene_->boxes()[face.box]);
}

double TemperatureField::ConcreteTemperature(const Eigen::Vector3d& point,
                                             const Box& box) const {
  const auto& t = options_.temperature();
  const double pour_offset_hours = PourOffsetHours(box);
  double sun = 0.;
  if (box.owner == Owner::kWall) {
    const proto::SimWallOptions& wall = options_.site().walls(box.owner_index);
    // The sun warms the whole (thin) wall by the cosine of its incidence on
    // whichever face is sunlit.
    const Eigen::Vector2d wall_normal(-box.sin_yaw, box.cos_yaw);
    sun = t.sun_gain() * wall.sun_exposure() *
          std::abs(wall_normal.dot(towards_sun_));
  }
  double temperature = t.ambient() + sun +
                       HydrationRise(hours_since_pour_ + pour_offset_hours) +
                       t.texture_amplitude() * Texture(point);
  for (const auto& patch : t.patches()) {
    const Eigen::Vector3d center(patch.center().x(), patch.center().y(),
                                 patch.center().z());
    temperature +=
        patch.amplitude() * std::exp(-(point - center).squaredNorm() /
                                     (2. * common::Pow2(patch.radius())));
  }
  if (box.owner == Owner::kWall && InWindowFrame(point, box.owner_index)) {
    temperature += t.window_frame_excess();
  }
  return temperature;
}

double TemperatureField::Temperature(const Eigen::Vector3d& point,
                                     Material material,
                                     const FaceId& face) const {
  const auto& t = options_.temperature();
  switch (material) {
    case Material::kFloor:
      return t.floor();
    case Material::kCeiling:
      return t.ceiling();
    case Material::kGlass:
      return t.glass();
    case Material::kObstacle:
      return options_.site()
          .obstacles(scene_->boxes()[face.box].owner_index)
          .temperature();
    case Material::kConcrete:
      return ConcreteTemperature(point, scene_->boxes()[face.box]);
  }
  return t.ambient();
}

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam
