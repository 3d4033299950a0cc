#include "thermal_slam/thermal/thermal_cloud.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "Eigen/Eigenvalues"
#include "common/kd_tree.h"
#include "glog/logging.h"

namespace thermal_slam {
namespace thermal {

namespace {

using ScanAdaptor = common::PointsAdaptor<Eigen::Vector2f, float>;
using ScanTree = common::KdTree<ScanAdaptor, float, 2>;

// Keeps the points [begin, end) of one column (ascending height) that continue
// the surface the laser saw, walking away from 'anchor' in steps of 'step'
// (+1 up, -1 down); see ColumnContinuityOptions.
void WalkColumn(const std::vector<ThermalPoint>& points, const int anchor,
                const int begin, const int end, const int step,
                const double spacing,
                const proto::ColumnContinuityOptions& options,
                std::vector<bool>* keep) {
  int reference = anchor;
  int outliers = 0;
  bool cut = false;
  std::vector<int> run;
  for (int k = anchor + step; k >= begin && k < end; k += step) {
    const double difference =
        std::abs(points[k].temperature - points[reference].temperature);
    if (!cut) {
      const double dz =
          std::abs(points[k].position.z() - points[reference].position.z());
      const double allowed =
          options.max_step() +
          options.max_gradient() * std::max(0., dz - spacing);
      if (difference <= allowed) {
        (*keep)[k] = true;
        reference = k;
        outliers = 0;
      } else if (++outliers >= options.min_resume_points()) {
        cut = true;
        run.clear();
      }
      continue;
    }
    if (difference > options.max_step()) {
      run.clear();
      continue;
    }
    run.push_back(k);
    if (static_cast<int>(run.size()) >= options.min_resume_points()) {
      for (const int r : run) (*keep)[r] = true;
      reference = run.back();
      run.clear();
      cut = false;
      outliers = 0;
    }
  }
}

}  // namespace

void CutDiscontinuousColumns(const double vertical_spacing,
                             const proto::ColumnContinuityOptions& options,
                             std::vector<ThermalPoint>* points) {
  if (!options.enabled() || points->empty()) return;
  std::vector<bool> keep(points->size(), false);
  const int n = static_cast<int>(points->size());
  for (int begin = 0; begin < n;) {
    int end = begin + 1;
    while (end < n && (*points)[end].column == (*points)[begin].column) ++end;
    // The laser saw a surface at its own height (z = 0).
    int anchor = begin;
    for (int k = begin + 1; k < end; ++k) {
      if (std::abs((*points)[k].position.z()) <
          std::abs((*points)[anchor].position.z())) {
        anchor = k;
      }
    }
    keep[anchor] = true;
    WalkColumn(*points, anchor, begin, end, +1, vertical_spacing, options,
               &keep);
    WalkColumn(*points, anchor, begin, end, -1, vertical_spacing, options,
               &keep);
    begin = end;
  }
  int kept = 0;
  for (int k = 0; k < n; ++k) {
    if (keep[k]) (*points)[kept++] = (*points)[k];
  }
  points->resize(kept);
}

std::vector<WallColumn> ComputeWallColumns(
    const sensor::PointCloud& returns,
    const proto::WallExtrusionOptions& extrusion,
    const proto::ThermalProjectionOptions& projection) {
  std::vector<Eigen::Vector2f> points;
  points.reserve(returns.size());
  for (const Eigen::Vector3f& p : returns) {
    const float range = p.head<2>().norm();
    if (range < extrusion.min_range() || range > extrusion.max_range() ||
        !std::isfinite(range)) {
      continue;
    }
    points.push_back(p.head<2>());
  }
  std::vector<WallColumn> columns;
  if (points.empty()) return columns;
  columns.reserve(points.size());
  const ScanAdaptor adaptor{&points};
  const ScanTree tree(2, adaptor,
                      nanoflann::KDTreeSingleIndexAdaptorParams(10));
  // The nearest neighbours within the radius (the point itself included).
  const size_t k = std::min(
      points.size(),
      static_cast<size_t>(2 * projection.normal_estimation_half_window() + 1));
  const float radius_squared =
      static_cast<float>(projection.normal_estimation_radius() *
                         projection.normal_estimation_radius());
  std::vector<uint32_t> indices(k);
  std::vector<float> distances(k);
  for (const Eigen::Vector2f& center : points) {
    const size_t found =
        tree.knnSearch(center.data(), k, indices.data(), distances.data());
    Eigen::Vector2f sum = Eigen::Vector2f::Zero();
    Eigen::Matrix2f outer = Eigen::Matrix2f::Zero();
    int count = 0;
    for (size_t n = 0; n < found; ++n) {
      if (distances[n] > radius_squared) continue;
      const Eigen::Vector2f q = points[indices[n]] - center;
      sum += q;
      outer += q * q.transpose();
      ++count;
    }
    if (count < 3) continue;
    const Eigen::Vector2f mean = sum / count;
    const Eigen::Matrix2f covariance = outer / count - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2f> solver(covariance);
    Eigen::Vector2f normal = solver.eigenvectors().col(0);
    if (normal.dot(-center) < 0.f) normal = -normal;
    columns.push_back(WallColumn{center, normal.normalized()});
  }
  return columns;
}

std::vector<float> ExtrusionHeights(
    const double laser_height_above_floor, const double floor_to_ceiling_height,
    const proto::WallExtrusionOptions& options) {
  std::vector<float> heights;
  const double spacing = options.vertical_spacing();
  if (!(spacing > 0.)) return heights;
  const double bottom =
      -laser_height_above_floor + options.floor_ceiling_margin();
  const double top = floor_to_ceiling_height - laser_height_above_floor -
                     options.floor_ceiling_margin();
  for (int i = 0;; ++i) {
    const double z = bottom + i * spacing;
    if (z > top + 1e-9) break;
    heights.push_back(static_cast<float>(z));
  }
  return heights;
}

Eigen::Vector3d WallPointInCamera(const Eigen::Matrix3d& rotation,
                                  const Eigen::Vector3d& translation,
                                  const WallColumn& column,
                                  const float height) {
  const Eigen::Vector3d base_in_camera =
      rotation * Eigen::Vector3d(column.position.x(), column.position.y(), 0.) +
      translation;
  const Eigen::Vector3d up_in_camera = rotation.col(2);
  return base_in_camera + height * up_in_camera;
}

float CosIncidence(const Eigen::Vector3f& position,
                   const Eigen::Vector2f& normal,
                   const Eigen::Vector3f& camera_position, const float range) {
  const Eigen::Vector3f ray = (position - camera_position) / range;
  return -ray.dot(Eigen::Vector3f(normal.x(), normal.y(), 0.f));
}

float IncidenceAngle(const float cos_incidence) {
  return std::acos(std::min(1.f, cos_incidence));
}

float PixelFootprint(const float depth, const double fx) {
  return static_cast<float>(depth / fx);
}

float SampleBilinear(const cv::Mat& image, const Eigen::Vector2d& pixel) {
  CHECK_EQ(image.type(), CV_32FC1);
  const double x0f = std::floor(pixel.x());
  const double y0f = std::floor(pixel.y());
  const int x0 = static_cast<int>(x0f);
  const int y0 = static_cast<int>(y0f);
  // At the last column/row the right/lower neighbour is the pixel itself.
  if (x0 < -1 || y0 < -1 || x0 >= image.cols || y0 >= image.rows) {
    return std::numeric_limits<float>::quiet_NaN();
  }
  const int xa = std::clamp(x0, 0, image.cols - 1);
  const int xb = std::clamp(x0 + 1, 0, image.cols - 1);
  const int ya = std::clamp(y0, 0, image.rows - 1);
  const int yb = std::clamp(y0 + 1, 0, image.rows - 1);
  const float fx = static_cast<float>(pixel.x() - x0f);
  const float fy = static_cast<float>(pixel.y() - y0f);
  const float* row_a = image.ptr<float>(ya);
  const float* row_b = image.ptr<float>(yb);
  const float top = (1.f - fx) * row_a[xa] + fx * row_a[xb];
  const float bottom = (1.f - fx) * row_b[xa] + fx * row_b[xb];
  return (1.f - fy) * top + fy * bottom;  // NaN if any neighbour is NaN
}

ThermalCloud ComputeThermalCloud(
    const std::vector<WallColumn>& columns, const std::vector<float>& heights,
    const common::Rigid3d& camera_from_node, const CameraProjector& camera,
    const cv::Mat& celsius, const proto::ThermalProjectionOptions& options) {
  CHECK_EQ(celsius.cols, camera.width());
  CHECK_EQ(celsius.rows, camera.height());
  ThermalCloud cloud;
  const Eigen::Vector3d camera_in_node =
      camera_from_node.inverse().translation();
  cloud.camera_position = camera_in_node.cast<float>();

  struct Candidate {
    int column;
    int height;
    Eigen::Vector2d pixel;
    float depth;
    float range;
  };
  std::vector<Candidate> candidates;
  const int width = camera.width();
  const int height = camera.height();
  std::vector<float> depth_buffer(static_cast<size_t>(width) * height,
                                  std::numeric_limits<float>::infinity());
  const Eigen::Matrix3d rotation = camera_from_node.rotation().matrix();
  const Eigen::Vector3d translation = camera_from_node.translation();
  const double max_range = options.max_viewing_range();
  const double splat_pixels_metres =
      0.5 * options.occlusion_splat_size() * camera.fx();
  // A wall point is at least as far from the camera as its column is
  // horizontally: columns farther than max_range have no point in range and
  // are skipped whole (most of a 30 m scan beyond a 10 m viewing range). The
  // margin keeps rounding in the camera transform from deciding a point on
  // the border differently.
  constexpr double kRangeMargin = 1e-6;
  const Eigen::Vector2d camera_xy = camera_in_node.head<2>();
  const double max_horizontal_squared =
      (max_range + kRangeMargin) * (max_range + kRangeMargin);
  for (int c = 0; c < static_cast<int>(columns.size()); ++c) {
    if ((columns[c].position.cast<double>() - camera_xy).squaredNorm() >
        max_horizontal_squared) {
      continue;
    }
    for (int h = 0; h < static_cast<int>(heights.size()); ++h) {
      const Eigen::Vector3d p =
          WallPointInCamera(rotation, translation, columns[c], heights[h]);
      const double range = p.norm();
      if (range > max_range) continue;
      const std::optional<Eigen::Vector2d> pixel =
          camera.Project(p, options.border_pixels());
      if (!pixel.has_value()) continue;
      const float depth = static_cast<float>(p.z());
      candidates.push_back(
          Candidate{c, h, *pixel, depth, static_cast<float>(range)});
      // Splat over the point's footprint (at least its own pixel).
      const int radius = static_cast<int>(splat_pixels_metres / p.z());
      const int u = static_cast<int>(std::lround(pixel->x()));
      const int v = static_cast<int>(std::lround(pixel->y()));
      for (int y = std::max(0, v - radius);
           y <= std::min(height - 1, v + radius); ++y) {
        float* row = &depth_buffer[static_cast<size_t>(y) * width];
        for (int x = std::max(0, u - radius);
             x <= std::min(width - 1, u + radius); ++x) {
          row[x] = std::min(row[x], depth);
        }
      }
    }
  }

  const double cos_max_incidence = std::cos(options.max_incidence_angle());
  const Eigen::Vector3f camera_position = cloud.camera_position;
  cloud.points.reserve(candidates.size());
  for (const Candidate& candidate : candidates) {
    const int u = std::clamp(static_cast<int>(std::lround(candidate.pixel.x())),
                             0, width - 1);
    const int v = std::clamp(static_cast<int>(std::lround(candidate.pixel.y())),
                             0, height - 1);
    const float nearest = depth_buffer[static_cast<size_t>(v) * width + u];
    if (candidate.depth >
        nearest + options.occlusion_depth_tolerance() +
            options.occlusion_relative_depth_tolerance() * nearest) {
      continue;  // hidden behind a nearer surface of this view
    }
    const WallColumn& column = columns[candidate.column];
    const Eigen::Vector3f position(column.position.x(), column.position.y(),
                                   heights[candidate.height]);
    const float cos_incidence =
        CosIncidence(position, column.normal, camera_position, candidate.range);
    if (cos_incidence < cos_max_incidence) continue;
    const float temperature = SampleBilinear(celsius, candidate.pixel);
    if (!std::isfinite(temperature)) continue;
    ThermalPoint point;
    point.position = position;
    point.normal = column.normal;
    point.temperature = temperature;
    point.range = candidate.range;
    point.incidence = IncidenceAngle(cos_incidence);
    point.footprint = PixelFootprint(candidate.depth, camera.fx());
    point.column = candidate.column;
    cloud.points.push_back(point);
  }
  const double spacing =
      heights.size() >= 2 ? std::abs(heights[1] - heights[0]) : 0.;
  CutDiscontinuousColumns(spacing, options.column_continuity(), &cloud.points);
  return cloud;
}

}  // namespace thermal
}  // namespace thermal_slam
