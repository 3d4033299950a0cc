#include "thermal_slam/calibration/edge_detection.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace thermal_slam {
namespace calibration {
namespace {

// Profile step (pixels) and the distance (m) of the points that give the
// projected directions.
constexpr double kStep = 0.5;
constexpr double kDirectionLength = 0.05;
// The other side of an edge is sampled this many pixels (plus this many
// blur sigmas) away.
constexpr double kContrastDistance = 2.;
constexpr double kContrastDistanceInBlur = 2.;
// No second place within the window may change more than this fraction of
// the edge's change.
constexpr double kMaxSecondPeak = 0.5;

// The unit image direction from 'from' to 'to', or nullopt.
std::optional<Eigen::Vector2d> Direction(
    const std::optional<Eigen::Vector2d>& from,
    const std::optional<Eigen::Vector2d>& to) {
  if (!from.has_value() || !to.has_value()) return std::nullopt;
  const Eigen::Vector2d d = *to - *from;
  if (!(d.norm() > 1e-9)) return std::nullopt;
  return Eigen::Vector2d(d.normalized());
}

// The index of the largest |values[i]|, and whether any value farther than
// 'exclusion' indices from it exceeds kMaxSecondPeak of it.
int PeakIndex(const std::vector<double>& values, const int exclusion,
              bool* ambiguous) {
  int peak = 0;
  for (int i = 1; i < static_cast<int>(values.size()); ++i) {
    if (std::abs(values[i]) > std::abs(values[peak])) peak = i;
  }
  *ambiguous = false;
  for (int i = 0; i < static_cast<int>(values.size()); ++i) {
    if (std::abs(i - peak) > exclusion &&
        std::abs(values[i]) > kMaxSecondPeak * std::abs(values[peak])) {
      *ambiguous = true;
    }
  }
  return peak;
}

}  // namespace

std::optional<EdgeMeasurement> FindEdge(const CalibrationContext& context,
                                        const ViewPose& view,
                                        const ImageSampler& image,
                                        const CameraCorrection& correction,
                                        const WallCorner& corner,
                                        const EdgeSearchOptions& options) {
  const auto project = [&](const Eigen::Vector3d& point) {
    return ProjectMapPoint(context, view, correction, point);
  };
  const std::optional<Eigen::Vector2d> base = project(corner.point);
  const Eigen::Vector3d up(
      0., 0., corner.ceiling ? -kDirectionLength : kDirectionLength);
  const Eigen::Vector3d along(-corner.normal.y() * kDirectionLength,
                              corner.normal.x() * kDirectionLength, 0.);
  // Towards the wall, and along the projected wall-floor line.
  const std::optional<Eigen::Vector2d> towards_wall =
      Direction(base, project(corner.point + up));
  const std::optional<Eigen::Vector2d> line =
      Direction(project(corner.point - along), project(corner.point + along));
  if (!towards_wall.has_value() || !line.has_value()) return std::nullopt;
  Eigen::Vector2d normal(-line->y(), line->x());
  if (normal.dot(*towards_wall) < 0.) normal = -normal;
  const double across =
      kContrastDistance + kContrastDistanceInBlur * options.blur;
  const double reach = options.window + across + kStep;
  if (!image.Inside(*base - reach * *towards_wall, 1.) ||
      !image.Inside(*base + reach * *towards_wall, 1.)) {
    return std::nullopt;
  }
  const auto sample = [&](const double s) {
    const Eigen::Vector2d p = *base + s * *towards_wall;
    return image.Sample(p.x(), p.y());
  };
  const int n = static_cast<int>(std::floor(options.window / kStep));
  std::vector<double> change(2 * n + 1);
  for (int i = -n; i <= n; ++i) {
    change[i + n] =
        sample(i * kStep + 0.5 * kStep) - sample(i * kStep - 0.5 * kStep);
  }
  bool ambiguous = false;
  const int peak = PeakIndex(
      change, static_cast<int>(std::ceil(across / kStep)), &ambiguous);
  if (ambiguous || peak == 0 || peak == 2 * n) return std::nullopt;
  // Parabola through the peak and its neighbours.
  const double a = std::abs(change[peak - 1]);
  const double b = std::abs(change[peak]);
  const double c = std::abs(change[peak + 1]);
  const double curvature = a - 2. * b + c;
  const double shift =
      curvature < 0. ? std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5) : 0.;
  const double offset = ((peak - n) + shift) * kStep;
  EdgeMeasurement edge;
  edge.contrast = sample(offset + across) - sample(offset - across);
  if (!(std::abs(edge.contrast) >= options.min_contrast)) return std::nullopt;
  edge.offset = offset * towards_wall->dot(normal);
  edge.point = *base + offset * *towards_wall;
  edge.normal = normal;
  return edge;
}

}  // namespace calibration
}  // namespace thermal_slam
