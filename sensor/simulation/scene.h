#ifndef THERMAL_SLAM_SENSOR_SIMULATION_SCENE_H_
#define THERMAL_SLAM_SENSOR_SIMULATION_SCENE_H_

#include <optional>
#include <vector>

#include "Eigen/Core"
#include "proto/simulation_options.pb.h"
#include "sensor/simulation/floor.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {

// What a surface is made of; decides its temperature and how the laser sees it.
enum class Material { kConcrete, kGlass, kObstacle, kFloor, kCeiling };

// Which element of the scenario a box was built from.
enum class Owner { kWall, kColumn, kObstacle, kWindowPane, kNone };

// A vertical prism with a rectangular footprint, rotated about z only. Walls
// with openings are cut into several boxes (full-height pieces, lintels above
// and parapets below the openings), so ray casting only needs boxes.
struct Box {
  Eigen::Vector2d center;
  double cos_yaw = 1.;
  double sin_yaw = 0.;
  double half_x = 0.;  // along the box's own x axis (a wall's direction)
  double half_y = 0.;
  double z_min = 0.;
  double z_max = 0.;
  Material material = Material::kConcrete;
  Owner owner = Owner::kNone;
  int owner_index = -1;  // index into the scenario's walls/columns/obstacles

  // World <-> box frame in the plane.
  Eigen::Vector2d ToLocal(const Eigen::Vector2d& world) const;
  Eigen::Vector2d ToWorldDirection(const Eigen::Vector2d& local) const;
};

// A face of a box: 0/1 = -x/+x, 2/3 = -y/+y, 4/5 = bottom/top.
struct FaceId {
  int box = -1;
  int face = -1;
  bool operator==(const FaceId& other) const {
    return box == other.box && face == other.face;
  }
};

struct RayHit {
  double distance = 0.;  // along the unit ray direction
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // outward, unit
  Material material = Material::kFloor;
  FaceId face;  // box == -1 for the floor and the ceiling
};

// The static geometry of a site: boxes for walls (cut by their openings),
// window panes, columns and obstacles; the floor height field and the ceiling
// plane. Ray casting walks a uniform 2D grid over the boxes' footprints
// (Amanatides & Woo, "A fast voxel traversal algorithm", 1987).
class Scene {
 public:
  explicit Scene(const proto::SimSiteOptions& options);

  // The nearest surface along origin + t * direction ('direction' unit) for t
  // in (0, max_distance]; window panes are skipped when 'through_glass'.
  std::optional<RayHit> CastRay(const Eigen::Vector3d& origin,
                                const Eigen::Vector3d& direction,
                                double max_distance, bool through_glass) const;

  // Distance from 'point' to the nearest surface (box faces, floor, ceiling),
  // computed directly from the geometry (not by ray casting), for tests.
  double DistanceToNearestSurface(const Eigen::Vector3d& point) const;

  // True if 'point' lies strictly inside a box (by more than 'margin').
  bool IsInsideSolid(const Eigen::Vector3d& point, double margin) const;

  const std::vector<Box>& boxes() const { return boxes_; }
  const Floor& floor() const { return floor_; }
  bool has_ceiling() const { return has_ceiling_; }
  double ceiling_height() const { return ceiling_height_; }  // world z

 private:
  void AddWall(const proto::SimWallOptions& wall, int index);
  void AddSegmentBox(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                     double along_begin, double along_end, double thickness,
                     double z_min, double z_max, Material material, Owner owner,
                     int owner_index);
  void BuildGrid(double cell_size);
  // Entry distance and face of a ray into box 'index', if it enters in
  // (0, max_distance].
  bool IntersectBox(int index, const Eigen::Vector3d& origin,
                    const Eigen::Vector3d& direction, double max_distance,
                    double* distance, int* face) const;
  Eigen::Vector3d FaceNormal(const Box& box, int face) const;

  Floor floor_;
  bool has_ceiling_ = false;
  double ceiling_height_ = 0.;
  double lowest_z_ = 0.;  // boxes start below the lowest floor point
  std::vector<Box> boxes_;
  // The grid: cells_[iy * grid_width_ + ix] lists box indices.
  Eigen::Vector2d grid_origin_ = Eigen::Vector2d::Zero();
  double cell_size_ = 1.;
  int grid_width_ = 0;
  int grid_height_ = 0;
  std::vector<std::vector<int>> cells_;
};

}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_SENSOR_SIMULATION_SCENE_H_
