#include "thermal_slam/map_rendering.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "mapping/probability_grid.h"
#include "mapping/range_data_inserter_2d.h"
#include "opencv2/imgproc.hpp"

namespace thermal_slam {
namespace {

// ROS map_server's pixel values.
constexpr uchar kFree = 254;
constexpr uchar kOccupied = 0;
constexpr uchar kUnknown = 205;
// Probabilities above / below these thresholds count as occupied / free
// (map_server's defaults occupied_thresh 0.65, free_thresh 0.196).
constexpr float kOccupiedThreshold = 0.65f;
constexpr float kFreeThreshold = 0.196f;

}  // namespace

cv::Point OccupancyImage::ToPixel(const Eigen::Vector2d& point) const {
  const int column =
      static_cast<int>(std::floor((point.x() - origin.x()) / resolution));
  const int row_from_bottom =
      static_cast<int>(std::floor((point.y() - origin.y()) / resolution));
  return cv::Point(column, pixels.rows - 1 - row_from_bottom);
}

bool OccupancyImage::IsFree(const Eigen::Vector2d& point) const {
  // In doubles first: a far point would overflow ToPixel's int cast.
  const double column = std::floor((point.x() - origin.x()) / resolution);
  const double row_from_bottom =
      std::floor((point.y() - origin.y()) / resolution);
  if (!(column >= 0. && column < pixels.cols && row_from_bottom >= 0. &&
        row_from_bottom < pixels.rows)) {
    return false;  // outside, or not finite
  }
  const int row = pixels.rows - 1 - static_cast<int>(row_from_bottom);
  return pixels.at<uchar>(row, static_cast<int>(column)) == kFree;
}

absl::Status ValidateMapOutputOptions(const proto::MapOutputOptions& options) {
  if (options.max_side_in_pixels() < 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "map_output.max_side_in_pixels: expected >= 0 (0: no limit), got ",
        options.max_side_in_pixels()));
  }
  return absl::OkStatus();
}

OccupancyImage RenderOccupancy(const std::vector<PlacedScan>& scans,
                               const proto::SubmapsOptions& submaps_options,
                               const proto::MapOutputOptions& map_output) {
  double resolution = submaps_options.resolution();
  // Bounding box of every point and origin.
  Eigen::Vector2d min =
      Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector2d max = -min;
  std::vector<sensor::RangeData> placed;
  placed.reserve(scans.size());
  for (const PlacedScan& scan : scans) {
    const common::Rigid3f correction =
        (scan.global_pose * scan.local_pose.inverse()).cast<float>();
    placed.push_back(
        sensor::TransformRangeData(scan.range_data_in_local, correction));
    const auto extend = [&](const Eigen::Vector3f& p) {
      if (!p.head<2>().allFinite()) return;  // the inserter skips them too
      min = min.cwiseMin(p.head<2>().cast<double>());
      max = max.cwiseMax(p.head<2>().cast<double>());
    };
    extend(placed.back().origin);
    for (const Eigen::Vector3f& p : placed.back().returns) extend(p);
  }
  OccupancyImage image;
  image.resolution = resolution;
  if (placed.empty()) {
    image.pixels = cv::Mat(1, 1, CV_8UC1, cv::Scalar(kUnknown));
    return image;
  }
  // Cells a side with a margin of one cell, at 'resolution'.
  const auto side_in_cells = [&](const double extent) {
    return std::ceil(extent / resolution) + 2.;
  };
  const double max_side = map_output.max_side_in_pixels() > 0
                              ? map_output.max_side_in_pixels()
                              : std::numeric_limits<int>::max();
  while (std::max(side_in_cells(max.x() - min.x()),
                  side_in_cells(max.y() - min.y())) > max_side) {
    resolution *= 2.;
  }
  image.resolution = resolution;
  min -= Eigen::Vector2d::Constant(resolution);
  max += Eigen::Vector2d::Constant(resolution);
  const mapping::CellLimits cell_limits{
      static_cast<int>(std::ceil((max.x() - min.x()) / resolution)),
      static_cast<int>(std::ceil((max.y() - min.y()) / resolution))};
  const Eigen::Vector2d grid_max =
      min + resolution * Eigen::Vector2d(cell_limits.num_x_cells,
                                         cell_limits.num_y_cells);
  mapping::ProbabilityGrid grid(
      mapping::MapLimits(resolution, grid_max, cell_limits));
  const mapping::ProbabilityGridRangeDataInserter2D inserter(
      submaps_options.range_data_inserter());
  for (const sensor::RangeData& range_data : placed)
    inserter.Insert(range_data, &grid);
  grid.FinishUpdate();

  const mapping::MapLimits& limits = grid.limits();
  const int width = limits.cell_limits().num_x_cells;
  const int height = limits.cell_limits().num_y_cells;
  image.origin = limits.min();
  image.pixels = cv::Mat(height, width, CV_8UC1, cv::Scalar(kUnknown));
  for (int y = 0; y < height; ++y) {
    uchar* row = image.pixels.ptr<uchar>(height - 1 - y);
    for (int x = 0; x < width; ++x) {
      const Eigen::Array2i cell(x, y);
      if (!grid.IsKnown(cell)) continue;
      const float probability = grid.GetProbability(cell);
      if (probability >= kOccupiedThreshold) {
        row[x] = kOccupied;
      } else if (probability <= kFreeThreshold) {
        row[x] = kFree;
      } else {
        // In between: grey proportional to the probability (darker = likelier).
        row[x] = static_cast<uchar>(std::lround(255.f * (1.f - probability)));
      }
    }
  }
  return image;
}

cv::Mat DrawTrajectory(const OccupancyImage& map,
                       const std::vector<Eigen::Vector2d>& trajectory) {
  cv::Mat colour;
  cv::cvtColor(map.pixels, colour, cv::COLOR_GRAY2BGR);
  if (trajectory.empty()) return colour;
  const int radius = std::max(3, std::min(colour.rows, colour.cols) / 100);
  for (size_t i = 1; i < trajectory.size(); ++i) {
    cv::line(colour, map.ToPixel(trajectory[i - 1]), map.ToPixel(trajectory[i]),
             cv::Scalar(255, 128, 0), 1, cv::LINE_AA);
  }
  cv::circle(colour, map.ToPixel(trajectory.front()), radius,
             cv::Scalar(0, 200, 0), cv::FILLED);
  cv::circle(colour, map.ToPixel(trajectory.back()), radius,
             cv::Scalar(0, 0, 255), cv::FILLED);
  return colour;
}

}  // namespace thermal_slam
