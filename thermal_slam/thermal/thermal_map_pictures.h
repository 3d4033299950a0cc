#ifndef THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_MAP_PICTURES_H_
#define THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_MAP_PICTURES_H_

#include <vector>

#include "opencv2/core/mat.hpp"
#include "proto/thermal_options.pb.h"
#include "thermal_slam/map_rendering.h"
#include "thermal_slam/thermal/thermal_map.h"
#include "thermal_slam/thermal/thermal_map_export.h"

namespace thermal_slam {
namespace thermal {

// The pictures `run` and `export` write next to the thermal map. BGR, on the
// fixed colour scale of the output options, deterministic (the same state
// gives the same bytes).

// Wall number 'number' unrolled: along the wall from 'start' to the right,
// height up, temperature as colour; at least 40 pixels per metre (a 20 m wall
// is 800 px wide). The map's voxels are averaged into cells of
// elevation_resolution and the short gaps between extruded rows and columns
// (up to 3 cells) filled by interpolation, so no stripes of missing rows;
// larger holes (openings, parts not seen) stay grey. A two-line title (the
// wall's number, ends, length, height and points), axes in metres and a
// colour bar in degrees Celsius.
cv::Mat RenderWallElevation(const WallFace& wall, int number,
                            const std::vector<ThermalMapPoint>& points,
                            const proto::ThermalOutputOptions& options);

// The map from above: 'occupancy' (map.png's, when given) in greys, the map
// points' cells coloured by their mean temperature, each wall face drawn over
// them as a thick line coloured by its mean temperature along it, numbered
// like its elevation (1 first); a scale bar and a colour bar.
cv::Mat RenderTopView(const std::vector<ThermalMapPoint>& points,
                      const std::vector<WallFace>& walls,
                      const proto::ThermalOutputOptions& options,
                      const OccupancyImage* occupancy);

}  // namespace thermal
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_THERMAL_THERMAL_MAP_PICTURES_H_
