#include "sensor/simulation/scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/math.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {
namespace {

// A window pane is a thin box in the wall's centre plane.
constexpr double kPaneThickness = 0.01;
// Boxes reach this far below the lowest floor point, so no ray passes under a
// wall where the floor dips.
constexpr double kFootingDepth = 0.5;
// Rays start this far past their origin (no self-hits on the surface a
// recast ray starts from).
constexpr double kMinDistance = 1e-6;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

Eigen::Vector2d Box::ToLocal(const Eigen::Vector2d& world) const {
  const Eigen::Vector2d d = world - center;
  return Eigen::Vector2d(cos_yaw * d.x() + sin_yaw * d.y(),
                         -sin_yaw * d.x() + cos_yaw * d.y());
}

Eigen::Vector2d Box::ToWorldDirection(const Eigen::Vector2d& local) const {
  return Eigen::Vector2d(cos_yaw * local.x() - sin_yaw * local.y(),
                         sin_yaw * local.x() + cos_yaw * local.y());
}

Scene::Scene(const proto::SimSiteOptions& options) : floor_(options.floor()) {
  has_ceiling_ = options.ceiling().present();
  ceiling_height_ = options.floor().height() + options.ceiling().height();
  lowest_z_ = floor_.min_height() - kFootingDepth;
  for (int i = 0; i < options.walls_size(); ++i) AddWall(options.walls(i), i);
  for (int i = 0; i < options.columns_size(); ++i) {
    const proto::SimColumnOptions& column = options.columns(i);
    Box box;
    box.center = Eigen::Vector2d(column.center().x(), column.center().y());
    const double yaw = common::DegToRad(column.yaw_degrees());
    box.cos_yaw = std::cos(yaw);
    box.sin_yaw = std::sin(yaw);
    box.half_x = 0.5 * column.size_x();
    box.half_y = 0.5 * column.size_y();
    box.z_min = lowest_z_;
    box.z_max = floor_.nominal_height() + column.height();
    box.material = Material::kConcrete;
    box.owner = Owner::kColumn;
    box.owner_index = i;
    boxes_.push_back(box);
  }
  for (int i = 0; i < options.obstacles_size(); ++i) {
    const proto::SimObstacleOptions& obstacle = options.obstacles(i);
    const Eigen::Vector2d from(obstacle.from().x(), obstacle.from().y());
    const Eigen::Vector2d to(obstacle.to().x(), obstacle.to().y());
    const double length = (to - from).norm();
    // Obstacles sit on the floor: one that starts at the floor reaches down to
    // the footing so the undulating floor never shows a gap beneath it.
    const double bottom =
        obstacle.bottom_height() <= 0.
            ? lowest_z_
            : floor_.nominal_height() + obstacle.bottom_height();
    AddSegmentBox(from, to, 0., length, obstacle.thickness(), bottom,
                  floor_.nominal_height() + obstacle.top_height(),
                  Material::kObstacle, Owner::kObstacle, i);
  }
  BuildGrid(options.grid_cell_size());
}

void Scene::AddSegmentBox(const Eigen::Vector2d& from,
                          const Eigen::Vector2d& to, double along_begin,
                          double along_end, double thickness, double z_min,
                          double z_max, Material material, Owner owner,
                          int owner_index) {
  if (along_end <= along_begin || z_max <= z_min) return;
  const Eigen::Vector2d direction = (to - from).normalized();
  Box box;
  box.center = from + 0.5 * (along_begin + along_end) * direction;
  box.cos_yaw = direction.x();
  box.sin_yaw = direction.y();
  box.half_x = 0.5 * (along_end - along_begin);
  box.half_y = 0.5 * thickness;
  box.z_min = z_min;
  box.z_max = z_max;
  box.material = material;
  box.owner = owner;
  box.owner_index = owner_index;
  boxes_.push_back(box);
}

void Scene::AddWall(const proto::SimWallOptions& wall, int index) {
  const Eigen::Vector2d from(wall.from().x(), wall.from().y());
  const Eigen::Vector2d to(wall.to().x(), wall.to().y());
  const double length = (to - from).norm();
  const double floor_z = floor_.nominal_height();
  const double top = floor_z + wall.height();
  const double half_thickness = 0.5 * wall.thickness();
  std::vector<const proto::SimOpeningOptions*> openings;
  for (const auto& opening : wall.openings()) openings.push_back(&opening);
  std::sort(openings.begin(), openings.end(), [](const auto* a, const auto* b) {
    return a->offset() < b->offset();
  });
  // The wall reaches half its thickness past both end points, so corners and
  // T-junctions are closed.
  double cursor = -half_thickness;
  const auto add = [&](double a, double b, double z_min, double z_max,
                       double thickness, Material material, Owner owner) {
    AddSegmentBox(from, to, a, b, thickness, z_min, z_max, material, owner,
                  index);
  };
  for (const proto::SimOpeningOptions* opening : openings) {
    const double a = opening->offset();
    const double b = opening->offset() + opening->width();
    add(cursor, a, lowest_z_, top, wall.thickness(), Material::kConcrete,
        Owner::kWall);
    add(a, b, floor_z + opening->head_height(), top, wall.thickness(),
        Material::kConcrete, Owner::kWall);
    if (opening->sill_height() > 0.) {
      add(a, b, lowest_z_, floor_z + opening->sill_height(), wall.thickness(),
          Material::kConcrete, Owner::kWall);
    }
    if (opening->kind() == proto::SimOpeningOptions::WINDOW) {
      add(a, b, floor_z + opening->sill_height(),
          floor_z + opening->head_height(), kPaneThickness, Material::kGlass,
          Owner::kWindowPane);
    }
    cursor = b;
  }
  add(cursor, length + half_thickness, lowest_z_, top, wall.thickness(),
      Material::kConcrete, Owner::kWall);
}

void Scene::BuildGrid(double cell_size) {
  cell_size_ = cell_size;
  Eigen::Vector2d lo(kInfinity, kInfinity), hi(-kInfinity, -kInfinity);
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> bounds;
  for (const Box& box : boxes_) {
    Eigen::Vector2d box_lo(kInfinity, kInfinity),
        box_hi(-kInfinity, -kInfinity);
    for (int sx = -1; sx <= 1; sx += 2) {
      for (int sy = -1; sy <= 1; sy += 2) {
        const Eigen::Vector2d corner =
            box.center + box.ToWorldDirection(
                             Eigen::Vector2d(sx * box.half_x, sy * box.half_y));
        box_lo = box_lo.cwiseMin(corner);
        box_hi = box_hi.cwiseMax(corner);
      }
    }
    bounds.push_back({box_lo, box_hi});
    lo = lo.cwiseMin(box_lo);
    hi = hi.cwiseMax(box_hi);
  }
  if (boxes_.empty()) {
    lo = hi = Eigen::Vector2d::Zero();
  }
  grid_origin_ = lo - Eigen::Vector2d::Constant(cell_size_);
  grid_width_ =
      static_cast<int>(std::ceil((hi.x() - grid_origin_.x()) / cell_size_)) + 1;
  grid_height_ =
      static_cast<int>(std::ceil((hi.y() - grid_origin_.y()) / cell_size_)) + 1;
  cells_.assign(static_cast<size_t>(grid_width_) * grid_height_, {});
  for (size_t i = 0; i < boxes_.size(); ++i) {
    const int x0 =
        static_cast<int>((bounds[i].first.x() - grid_origin_.x()) / cell_size_);
    const int y0 =
        static_cast<int>((bounds[i].first.y() - grid_origin_.y()) / cell_size_);
    const int x1 = static_cast<int>((bounds[i].second.x() - grid_origin_.x()) /
                                    cell_size_);
    const int y1 = static_cast<int>((bounds[i].second.y() - grid_origin_.y()) /
                                    cell_size_);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        cells_[static_cast<size_t>(y) * grid_width_ + x].push_back(
            static_cast<int>(i));
      }
    }
  }
}

bool Scene::IntersectBox(int index, const Eigen::Vector3d& origin,
                         const Eigen::Vector3d& direction, double max_distance,
                         double* distance, int* face) const {
  const Box& box = boxes_[index];
  const Eigen::Vector2d o = box.ToLocal(origin.head<2>());
  const Eigen::Vector2d d(
      box.cos_yaw * direction.x() + box.sin_yaw * direction.y(),
      -box.sin_yaw * direction.x() + box.cos_yaw * direction.y());
  const double origins[3] = {o.x(), o.y(), origin.z()};
  const double directions[3] = {d.x(), d.y(), direction.z()};
  const double lows[3] = {-box.half_x, -box.half_y, box.z_min};
  const double highs[3] = {box.half_x, box.half_y, box.z_max};
  double t_near = -kInfinity;
  double t_far = kInfinity;
  int near_face = -1;
  for (int axis = 0; axis < 3; ++axis) {
    if (directions[axis] == 0.) {
      if (origins[axis] < lows[axis] || origins[axis] > highs[axis])
        return false;
      continue;
    }
    const double inverse = 1. / directions[axis];
    double t_low = (lows[axis] - origins[axis]) * inverse;
    double t_high = (highs[axis] - origins[axis]) * inverse;
    int entry_face = 2 * axis;  // entering through the low side
    if (t_low > t_high) {
      std::swap(t_low, t_high);
      entry_face = 2 * axis + 1;
    }
    if (t_low > t_near) {
      t_near = t_low;
      near_face = entry_face;
    }
    t_far = std::min(t_far, t_high);
    if (t_near > t_far) return false;
  }
  if (t_near <= kMinDistance || t_near > max_distance) return false;
  *distance = t_near;
  *face = near_face;
  return true;
}

Eigen::Vector3d Scene::FaceNormal(const Box& box, int face) const {
  const double sign = (face % 2 == 0) ? -1. : 1.;
  switch (face / 2) {
    case 0:
      return sign * Eigen::Vector3d(box.cos_yaw, box.sin_yaw, 0.);
    case 1:
      return sign * Eigen::Vector3d(-box.sin_yaw, box.cos_yaw, 0.);
    default:
      return Eigen::Vector3d(0., 0., sign);
  }
}

std::optional<RayHit> Scene::CastRay(const Eigen::Vector3d& origin,
                                     const Eigen::Vector3d& direction,
                                     double max_distance,
                                     bool through_glass) const {
  double limit = max_distance;
  RayHit hit;
  bool found = false;
  if (has_ceiling_ && direction.z() > 0.) {
    const double t = (ceiling_height_ - origin.z()) / direction.z();
    if (t > kMinDistance && t <= limit) {
      limit = t;
      found = true;
      hit.distance = t;
      hit.normal = Eigen::Vector3d(0., 0., -1.);
      hit.material = Material::kCeiling;
    }
  }
  // Below the floor's lowest point the ray has surely met the floor: no box
  // beyond that can be the nearest surface.
  if (direction.z() < 0.) {
    limit = std::min(limit, (floor_.min_height() - origin.z()) / direction.z());
  }
  // Walk the grid cells the ray's footprint crosses, nearest first.
  const Eigen::Vector2d o = origin.head<2>();
  const Eigen::Vector2d d = direction.head<2>();
  const Eigen::Vector2d grid_size(grid_width_ * cell_size_,
                                  grid_height_ * cell_size_);
  double t_enter = 0.;
  double t_leave = limit;
  bool in_grid = true;
  for (int axis = 0; axis < 2 && in_grid; ++axis) {
    const double lo = grid_origin_[axis];
    const double hi = grid_origin_[axis] + grid_size[axis];
    if (d[axis] == 0.) {
      in_grid = o[axis] >= lo && o[axis] < hi;
      continue;
    }
    double t0 = (lo - o[axis]) / d[axis];
    double t1 = (hi - o[axis]) / d[axis];
    if (t0 > t1) std::swap(t0, t1);
    t_enter = std::max(t_enter, t0);
    t_leave = std::min(t_leave, t1);
    in_grid = t_enter <= t_leave;
  }
  if (in_grid) {
    const Eigen::Vector2d start = o + t_enter * d - grid_origin_;
    int cell[2] = {
        common::Clamp(static_cast<int>(std::floor(start.x() / cell_size_)), 0,
                      grid_width_ - 1),
        common::Clamp(static_cast<int>(std::floor(start.y() / cell_size_)), 0,
                      grid_height_ - 1)};
    int step[2];
    double t_max[2];
    double t_delta[2];
    for (int axis = 0; axis < 2; ++axis) {
      if (d[axis] > 0.) {
        step[axis] = 1;
        t_max[axis] =
            ((cell[axis] + 1) * cell_size_ + grid_origin_[axis] - o[axis]) /
            d[axis];
        t_delta[axis] = cell_size_ / d[axis];
      } else if (d[axis] < 0.) {
        step[axis] = -1;
        t_max[axis] =
            (cell[axis] * cell_size_ + grid_origin_[axis] - o[axis]) / d[axis];
        t_delta[axis] = -cell_size_ / d[axis];
      } else {
        step[axis] = 0;
        t_max[axis] = kInfinity;
        t_delta[axis] = kInfinity;
      }
    }
    double best = limit;
    int best_box = -1;
    int best_face = -1;
    while (true) {
      for (const int index :
           cells_[static_cast<size_t>(cell[1]) * grid_width_ + cell[0]]) {
        if (through_glass && boxes_[index].material == Material::kGlass) {
          continue;
        }
        double t;
        int face;
        if (IntersectBox(index, origin, direction, best, &t, &face) &&
            t < best) {
          best = t;
          best_box = index;
          best_face = face;
        }
      }
      const int axis = t_max[0] < t_max[1] ? 0 : 1;
      const double cell_exit = t_max[axis];
      if (best <= cell_exit || cell_exit > t_leave) break;
      cell[axis] += step[axis];
      if (cell[axis] < 0 ||
          cell[axis] >= (axis == 0 ? grid_width_ : grid_height_)) {
        break;
      }
      t_max[axis] += t_delta[axis];
    }
    if (best_box >= 0) {
      found = true;
      limit = best;
      const Box& box = boxes_[best_box];
      hit.distance = best;
      hit.normal = FaceNormal(box, best_face);
      hit.material = box.material;
      hit.face = FaceId{best_box, best_face};
    }
  }
  const std::optional<double> floor_t =
      floor_.Intersect(origin, direction, limit);
  if (floor_t.has_value() && *floor_t <= limit) {
    found = true;
    hit.distance = *floor_t;
    hit.material = Material::kFloor;
    hit.face = FaceId();
    const Eigen::Vector3d p = origin + *floor_t * direction;
    hit.normal = floor_.Normal(p.head<2>());
  }
  if (!found) return std::nullopt;
  hit.point = origin + hit.distance * direction;
  return hit;
}

double Scene::DistanceToNearestSurface(const Eigen::Vector3d& point) const {
  // The floor's vertical offset overestimates the distance by 1 / cos(slope),
  // under 0.1 % for slopes of a few degrees.
  double nearest = std::abs(point.z() - floor_.Height(point.head<2>()));
  if (has_ceiling_)
    nearest = std::min(nearest, std::abs(ceiling_height_ - point.z()));
  for (const Box& box : boxes_) {
    const Eigen::Vector2d local = box.ToLocal(point.head<2>());
    const Eigen::Vector3d p(local.x(), local.y(), point.z());
    const Eigen::Vector3d lo(-box.half_x, -box.half_y, box.z_min);
    const Eigen::Vector3d hi(box.half_x, box.half_y, box.z_max);
    const Eigen::Vector3d outside =
        (lo - p).cwiseMax(p - hi).cwiseMax(Eigen::Vector3d::Zero());
    double distance;
    if (outside.squaredNorm() > 0.) {
      distance = outside.norm();
    } else {
      distance = (p - lo).cwiseMin(hi - p).minCoeff();
    }
    nearest = std::min(nearest, distance);
  }
  return nearest;
}

bool Scene::IsInsideSolid(const Eigen::Vector3d& point, double margin) const {
  const Eigen::Vector2d g = (point.head<2>() - grid_origin_) / cell_size_;
  const int x = static_cast<int>(std::floor(g.x()));
  const int y = static_cast<int>(std::floor(g.y()));
  if (x < 0 || y < 0 || x >= grid_width_ || y >= grid_height_) return false;
  for (const int index : cells_[static_cast<size_t>(y) * grid_width_ + x]) {
    const Box& box = boxes_[index];
    const Eigen::Vector2d local = box.ToLocal(point.head<2>());
    if (std::abs(local.x()) < box.half_x - margin &&
        std::abs(local.y()) < box.half_y - margin &&
        point.z() > box.z_min + margin && point.z() < box.z_max - margin) {
      return true;
    }
  }
  return false;
}

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam
