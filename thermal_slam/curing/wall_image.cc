#include "thermal_slam/curing/wall_image.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/escaping.h"
#include "glog/logging.h"
#include "opencv2/imgcodecs.hpp"
#include "opencv2/imgproc.hpp"

namespace thermal_slam {
namespace curing {
namespace {

// Greys of the wall background and of points without a value (BGR).
const cv::Scalar kWallBackground(238, 238, 238);
const cv::Scalar kNoValue(190, 190, 190);
// Positions closer than this (m) are the same grid line.
constexpr double kSameCoordinate = 1e-3;

// The median positive spacing between the distinct sorted coordinates; 0 when
// there are fewer than two.
double MedianSpacing(std::vector<double> coordinates) {
  std::sort(coordinates.begin(), coordinates.end());
  std::vector<double> steps;
  for (size_t i = 1; i < coordinates.size(); ++i) {
    const double step = coordinates[i] - coordinates[i - 1];
    if (step > kSameCoordinate) steps.push_back(step);
  }
  if (steps.empty()) return 0.;
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2,
                   steps.end());
  return steps[steps.size() / 2];
}

}  // namespace

cv::Mat RenderWallImage(const Wall& wall,
                        const std::vector<const MeasurementPoint*>& points,
                        const std::vector<double>& values,
                        const ColourScale& scale,
                        const std::vector<WallMarker>& markers,
                        const proto::CuringReportOptions& options) {
  CHECK_EQ(points.size(), values.size());
  std::vector<double> us, vs;
  double length = (wall.end - wall.start).norm();
  double height = wall.height;
  for (const MeasurementPoint* point : points) {
    us.push_back(point->u);
    vs.push_back(point->v);
  }
  double du = MedianSpacing(us);
  double dv = MedianSpacing(vs);
  if (du == 0.) du = dv;
  if (dv == 0.) dv = du;
  for (const MeasurementPoint* point : points) {
    length = std::max(length, point->u + 0.5 * du);
    height = std::max(height, point->v + 0.5 * dv);
  }
  double ppm = options.image_pixels_per_metre();
  const double largest = std::max(length, height) * ppm;
  if (largest > options.max_image_size()) {
    ppm *= options.max_image_size() / largest;
  }
  if (du == 0.) du = dv = 1. / ppm;  // a single point: one pixel
  const int cols = std::max(1, static_cast<int>(std::ceil(length * ppm)));
  const int rows = std::max(1, static_cast<int>(std::ceil(height * ppm)));
  cv::Mat image(rows, cols, CV_8UC3, kWallBackground);
  for (size_t i = 0; i < points.size(); ++i) {
    const MeasurementPoint& point = *points[i];
    const int x0 = static_cast<int>(std::floor((point.u - 0.5 * du) * ppm));
    const int x1 = static_cast<int>(std::ceil((point.u + 0.5 * du) * ppm));
    // v up: row 0 is the top of the wall.
    const int y0 =
        static_cast<int>(std::floor((height - point.v - 0.5 * dv) * ppm));
    const int y1 =
        static_cast<int>(std::ceil((height - point.v + 0.5 * dv) * ppm));
    cv::Scalar colour = kNoValue;
    if (std::isfinite(values[i])) {
      const auto rgb = scale.Rgb(values[i]);
      colour = cv::Scalar(rgb[2], rgb[1], rgb[0]);
    }
    const cv::Rect cell =
        cv::Rect(x0, y0, std::max(1, x1 - x0), std::max(1, y1 - y0)) &
        cv::Rect(0, 0, cols, rows);
    if (cell.area() > 0) image(cell).setTo(colour);
  }
  // Markers: a white ring with a black outline and the label beside it,
  // sized to stay legible when the image is shown at phone width.
  const int radius = std::max(4, rows / 14);
  const double font_scale = std::max(0.35, radius / 12.);
  for (const WallMarker& marker : markers) {
    const cv::Point centre(
        static_cast<int>(std::lround(marker.u * ppm)),
        static_cast<int>(std::lround((height - marker.v) * ppm)));
    cv::circle(image, centre, radius, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::circle(image, centre, radius, cv::Scalar(255, 255, 255), 1,
               cv::LINE_AA);
    const cv::Point text(centre.x + radius + 2, centre.y + radius / 2);
    cv::putText(image, marker.label, text, cv::FONT_HERSHEY_SIMPLEX, font_scale,
                cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(image, marker.label, text, cv::FONT_HERSHEY_SIMPLEX, font_scale,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  return image;
}

absl::StatusOr<std::string> PngDataUri(const cv::Mat& image) {
  std::vector<unsigned char> png;
  if (image.empty() || !cv::imencode(".png", image, png)) {
    return absl::InternalError("could not encode a wall image as PNG");
  }
  return "data:image/png;base64," +
         absl::Base64Escape(absl::string_view(
             reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace curing
}  // namespace thermal_slam
