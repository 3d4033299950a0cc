#ifndef THERMAL_SLAM_IO_IMAGE_WRITER_H_
#define THERMAL_SLAM_IO_IMAGE_WRITER_H_

#include <string>

#include "Eigen/Core"
#include "absl/status/status.h"
#include "opencv2/core/mat.hpp"

namespace thermal_slam {
namespace io {

// Writes an 8-bit grey or BGR image as PNG. The file appears whole or not at
// all (written to a temporary file in the same folder, then renamed).
absl::Status WritePng(const std::string& path, const cv::Mat& image);

// Writes an occupancy image in ROS map_server's format: 'path_stem'.pgm (binary
// P5, 254 free, 0 occupied, 205 unknown) and 'path_stem'.yaml with the
// resolution (m/pixel) and the origin ([x, y, yaw] of the lower-left pixel in
// the world). Each line of 'comment' (may be empty) goes first into the YAML
// as a "# " comment line (map_server ignores them).
absl::Status WriteRosMap(const std::string& path_stem, const cv::Mat& occupancy,
                         double resolution, const Eigen::Vector2d& origin,
                         const std::string& comment = "");

}  // namespace io
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_IO_IMAGE_WRITER_H_
