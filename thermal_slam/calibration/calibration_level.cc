#include "thermal_slam/calibration/calibration_level.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/thread_pool.h"

namespace thermal_slam {
namespace calibration {
namespace {

constexpr int kMinViewsPerPoint = 3;
// An edge search reaches at most this fraction of the image height.
constexpr double kMaxWindowOfHeight = 0.25;

// 'count' of the indices [0, n), spread evenly (all of them if n <= count).
std::vector<size_t> Spread(const size_t n, const size_t count) {
  std::vector<size_t> chosen;
  if (n <= count) {
    for (size_t i = 0; i < n; ++i) chosen.push_back(i);
    return chosen;
  }
  for (size_t i = 0; i < count; ++i)
    chosen.push_back((2 * i + 1) * n / (2 * count));
  return chosen;
}

}  // namespace

std::vector<std::unique_ptr<ImagePyramid>> BuildPyramids(
    const CalibrationData& data, const std::vector<ViewPose>& views,
    const int num_threads) {
  std::vector<std::unique_ptr<ImagePyramid>> images(views.size());
  common::ParallelForStrided(
      num_threads, views.size(), [&](const size_t k, int) {
        images[k] =
            std::make_unique<ImagePyramid>(data.images[views[k].image].celsius);
      });
  return images;
}

double PixelBlur(const CalibrationContext& context, const double world_blur,
                 const double depth) {
  return depth > kMinProjectionDepth ? world_blur * context.camera->fx() / depth
                                     : 0.;
}

std::vector<ObservedPoint> SelectPoints(const WallVisibility& visibility,
                                        const CalibrationContext& context,
                                        const std::vector<ViewPose>& views,
                                        const CameraCorrection& correction,
                                        const PointSelection& selection) {
  std::vector<size_t> candidates;
  for (size_t i = 0; i < visibility.points.size(); ++i) {
    if (static_cast<int>(visibility.points[i].views.size()) >=
        kMinViewsPerPoint) {
      candidates.push_back(i);
    }
  }

  std::vector<ObservedPoint> points;
  for (const size_t c : Spread(candidates.size(), selection.max_points)) {
    const WallPointViews& point = visibility.points[candidates[c]];
    ObservedPoint observed;
    observed.position = point.position;
    for (const size_t v :
         Spread(point.views.size(), selection.max_views_per_point)) {
      const int k = point.views[v];
      const Eigen::Vector3d in_camera = MapPointInCamera(
          views[k], *context.stated, context.stated_time_offset,
          correction.rotation.data(), correction.translation.data(),
          correction.time_offset.data(), context.SegmentOf(views[k]),
          point.position);
      if (!(in_camera.z() > kMinProjectionDepth)) continue;
      observed.views.push_back(
          PointView{k, ImagePyramid::BlendFor(PixelBlur(
                           context, selection.world_blur, in_camera.z()))});
    }
    if (observed.views.size() >= 2) points.push_back(std::move(observed));
  }
  return points;
}

std::vector<ObservedEdge> FindWallEdges(
    const WallVisibility& visibility, const WallModel& walls,
    const CalibrationContext& context, const std::vector<ViewPose>& views,
    const std::vector<std::unique_ptr<ImagePyramid>>& images,
    const CameraCorrection& correction, const double world_blur,
    const EdgeSearchOptions& search, const int max_edges_per_view) {
  const bool heads_seen =
      std::any_of(visibility.edges.begin(), visibility.edges.end(),
                  [](const EdgeView& edge) { return edge.ceiling; });
  std::map<int, std::vector<const EdgeView*>> by_view;
  for (const EdgeView& edge : visibility.edges) {
    if (heads_seen && !edge.ceiling) continue;
    by_view[edge.view].push_back(&edge);
  }
  std::vector<ObservedEdge> edges;
  for (const auto& [k, candidates] : by_view) {
    for (const size_t c : Spread(candidates.size(), max_edges_per_view)) {
      const EdgeView& candidate = *candidates[c];
      const thermal::WallColumn& column = walls.columns[candidate.column];
      WallCorner corner;
      corner.point =
          Eigen::Vector3d(column.position.x(), column.position.y(),
                          candidate.ceiling ? walls.ceiling_height : 0.);
      corner.normal = column.normal.cast<double>();
      corner.ceiling = candidate.ceiling;
      const Eigen::Vector3d in_camera = MapPointInCamera(
          views[k], *context.stated, context.stated_time_offset,
          correction.rotation.data(), correction.translation.data(),
          correction.time_offset.data(), context.SegmentOf(views[k]),
          corner.point);
      const double blur = PixelBlur(context, world_blur, in_camera.z());
      const int octave = ImagePyramid::NearestOctave(blur);
      EdgeSearchOptions at_depth = search;
      at_depth.blur = ImagePyramid::OctaveBlur(octave);
      at_depth.window = std::min(search.window + 3. * blur,
                                 kMaxWindowOfHeight * images[k]->height());
      const std::optional<EdgeMeasurement> found =
          FindEdge(context, views[k], images[k]->octave(octave), correction,
                   corner, at_depth);
      if (!found.has_value()) continue;
      edges.push_back(
          ObservedEdge{k, corner.point, found->point, found->normal});
    }
  }
  return edges;
}

double RobustSigma(std::vector<double> residuals, const double fallback) {
  if (residuals.empty()) return fallback;
  for (double& r : residuals) r = std::abs(r);
  const auto middle = residuals.begin() + residuals.size() / 2;
  std::nth_element(residuals.begin(), middle, residuals.end());
  const double sigma = 1.4826 * *middle;
  return sigma > 0. ? sigma : fallback;
}

std::vector<double> ConsistencyResiduals(const CalibrationProblemInputs& inputs,
                                         const CameraCorrection& correction) {
  std::vector<double> residuals;
  for (const ObservedPoint& point : *inputs.points) {
    const std::vector<std::optional<double>> values =
        SampleViews(inputs, point, correction);
    double sum = 0.;
    int n = 0;
    for (const std::optional<double>& value : values) {
      if (value.has_value()) {
        sum += *value;
        ++n;
      }
    }
    if (n < 2) continue;
    for (const std::optional<double>& value : values) {
      if (value.has_value()) residuals.push_back(*value - sum / n);
    }
  }
  return residuals;
}

std::vector<double> EdgeResiduals(const CalibrationProblemInputs& inputs,
                                  const CameraCorrection& correction) {
  std::vector<double> residuals;
  for (const ObservedEdge& edge : *inputs.edges) {
    const std::optional<Eigen::Vector2d> pixel = ProjectMapPoint(
        *inputs.context, (*inputs.views)[edge.view], correction, edge.corner);
    if (pixel.has_value()) {
      residuals.push_back((*pixel - edge.point).dot(edge.normal));
    }
  }
  return residuals;
}

}  // namespace calibration
}  // namespace thermal_slam
