#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_MAP_EXPORT_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_MAP_EXPORT_H_

#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "proto/thermal_options.pb.h"
#include "thermal_slam/map_rendering.h"
#include "thermal_slam/thermal/thermal_map.h"

namespace thermal_slam {
namespace thermal {

// Both files are in the map frame (z up, the floor at z = 0; with SLAM poses
// the frame of trajectory.tum) and say so in a header comment.
//
// OUT/thermal_map.ply: binary little endian; float x, y, z, float temperature
// (degC), uchar red, green, blue (common/colour_map.h on the output scale),
// float view_count, float temperature_std (degC). 'extra_comment' (lines), when
// not empty, follows the header's comment (e.g. the probe anchoring's).
absl::Status WriteThermalMapPly(const std::string& path,
                                const std::vector<ThermalMapPoint>& points,
                                const proto::ThermalOutputOptions& options,
                                const std::string& extra_comment = "");

// OUT/thermal_map.pcd for PCL: binary; fields x y z temperature rgb (PCL's
// packed float) view_count (uint32) temperature_std.
absl::Status WriteThermalMapPcd(const std::string& path,
                                const std::vector<ThermalMapPoint>& points,
                                const proto::ThermalOutputOptions& options);

// A straight wall face of the map: points whose normal is within a few
// degrees of 'normal' and that lie within wall_line_tolerance of the line.
struct WallFace {
  Eigen::Vector2d start;   // left end seen from the room (facing -normal)
  Eigen::Vector2d end;     // right end
  Eigen::Vector2d normal;  // towards the room the camera looked from
  std::vector<int> points;
};

// Straight wall faces of at least min_wall_length: lines voted by the points'
// normals and offsets, split where the points along them leave a gap of more
// than one metre. Largest first.
std::vector<WallFace> ExtractWallFaces(
    const std::vector<ThermalMapPoint>& points,
    const proto::ThermalOutputOptions& options);

// The folder (in the output directory) of the wall pictures.
inline constexpr char kWallPictureFolder[] = "thermal_walls";

// Writes thermal_map.ply, thermal_map.pcd, thermal_top_view.png (over
// 'occupancy', the map.png image, when given) and thermal_walls/wall_NN.png
// (one per wall face, numbered from 1 as in the top view) into 'output_dir'.
// 'ply_comment' goes into thermal_map.ply's header (WriteThermalMapPly).
absl::Status WriteThermalMapOutputs(const std::string& output_dir,
                                    const std::vector<ThermalMapPoint>& points,
                                    const proto::ThermalOutputOptions& options,
                                    const OccupancyImage* occupancy,
                                    const std::string& ply_comment = "");

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_MAP_EXPORT_H_
