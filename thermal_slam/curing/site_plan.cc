#include "thermal_slam/curing/site_plan.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "Eigen/Geometry"
#include "absl/strings/escaping.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "opencv2/imgcodecs.hpp"
#include "opencv2/imgproc.hpp"
#include "thermal_slam/curing/forecast_report.h"
#include "thermal_slam/curing/svg_plot.h"

namespace thermal_slam {
namespace curing {
namespace {

constexpr uint8_t kFree = 254;
constexpr uint8_t kOccupied = 0;
constexpr uint8_t kUnknown = 205;
// Around the walls (m): room for the numbers and what is just outside.
constexpr double kMargin = 1.5;
// Without any stored map (databases older than the maps), the plan is drawn
// at this resolution (m per pixel) on an unknown background.
constexpr double kDefaultResolution = 0.05;
// What the plan shows for the three map values: the laser's walls in a dark
// grey (the coloured lines stand out on it), free space white, unknown a
// light grey.
constexpr uint8_t kShownOccupied = 95;
constexpr uint8_t kShownFree = 255;
constexpr uint8_t kShownUnknown = 222;

Eigen::Vector2d SiteFromSession(const Session& session,
                                const Eigen::Vector2d& point) {
  return Eigen::Rotation2Dd(session.site_from_session_yaw) * point +
         session.site_from_session_translation;
}

// The centre of map pixel (column, row) in the session's map frame.
Eigen::Vector2d PixelCentre(const SessionMap& map, int rows, double column,
                            double row) {
  return map.origin +
         map.resolution * Eigen::Vector2d(column + 0.5, rows - row - 0.5);
}

struct DecodedMap {
  const SessionMap* map;
  const Session* session;
  cv::Mat grey;
};

// Occupied wins over free, free over unknown.
void Combine(const cv::Mat& layer, cv::Mat* canvas) {
  for (int r = 0; r < canvas->rows; ++r) {
    const uint8_t* in = layer.ptr<uint8_t>(r);
    uint8_t* out = canvas->ptr<uint8_t>(r);
    for (int c = 0; c < canvas->cols; ++c) {
      if (in[c] == kUnknown) continue;
      out[c] = out[c] == kUnknown ? in[c] : std::min(out[c], in[c]);
    }
  }
}

// Map values to the plan's greys (intermediate probabilities in between).
cv::Mat ShownGreys(const cv::Mat& grey) {
  cv::Mat shown(grey.size(), CV_8UC1);
  for (int r = 0; r < grey.rows; ++r) {
    for (int c = 0; c < grey.cols; ++c) {
      const uint8_t v = grey.at<uint8_t>(r, c);
      shown.at<uint8_t>(r, c) =
          v == kUnknown ? kShownUnknown
          : v >= kFree
              ? kShownFree
              : static_cast<uint8_t>(kShownOccupied +
                                     (kShownFree - kShownOccupied) * v / kFree);
    }
  }
  return shown;
}

// "3" for the third wall.
std::string Number(size_t index) { return absl::StrCat(index + 1); }

}  // namespace

Eigen::Vector2d SiteMapImage::ToImage(const Eigen::Vector2d& site_point) const {
  return Eigen::Vector2d((site_point.x() - min_corner.x()) / resolution,
                         (max_corner.y() - site_point.y()) / resolution);
}

absl::StatusOr<SiteMapImage> ComposeSiteMap(const SiteSeries& site,
                                            int max_side) {
  std::map<int64_t, const Session*> session_of_id;
  for (const Session& session : site.sessions) {
    session_of_id[session.id] = &session;
  }
  std::vector<DecodedMap> maps;
  for (const SessionMap& map : site.maps) {
    const auto session = session_of_id.find(map.session_id);
    if (session == session_of_id.end()) continue;
    const std::vector<unsigned char> bytes(map.png.begin(), map.png.end());
    cv::Mat grey = cv::imdecode(bytes, cv::IMREAD_GRAYSCALE);
    if (grey.empty() || !(map.resolution > 0.)) {
      return absl::DataLossError(
          absl::StrCat("the stored occupancy map of session ", map.session_id,
                       " does not decode as a PNG with a positive resolution"));
    }
    maps.push_back({&map, session->second, std::move(grey)});
  }

  // The extent: the walls (laser rays through a door can map far beyond
  // the building, which would shrink it on a phone); the maps' corners only
  // for a site without walls.
  Eigen::AlignedBox2d box;
  for (const Wall& wall : site.walls) {
    box.extend(wall.start);
    box.extend(wall.end);
  }
  const bool from_walls = !box.isEmpty();
  double resolution = kDefaultResolution;
  for (size_t k = 0; k < maps.size(); ++k) {
    const DecodedMap& m = maps[k];
    resolution =
        k == 0 ? m.map->resolution : std::min(resolution, m.map->resolution);
    if (from_walls) continue;
    for (const double c : {0., static_cast<double>(m.grey.cols)}) {
      for (const double r : {0., static_cast<double>(m.grey.rows)}) {
        box.extend(SiteFromSession(
            *m.session, PixelCentre(*m.map, m.grey.rows, c - 0.5, r - 0.5)));
      }
    }
  }
  if (box.isEmpty()) box.extend(Eigen::Vector2d::Zero());
  SiteMapImage image;
  image.min_corner = box.min() - Eigen::Vector2d::Constant(kMargin);
  image.max_corner = box.max() + Eigen::Vector2d::Constant(kMargin);
  const Eigen::Vector2d size = image.max_corner - image.min_corner;
  // Composed at the finest map resolution, at most 4x the final size, then
  // shrunk by area so one-pixel laser walls stay visible.
  resolution = std::max(resolution, size.maxCoeff() / (4. * max_side));
  image.resolution = resolution;
  cv::Mat canvas(static_cast<int>(std::ceil(size.y() / resolution)),
                 static_cast<int>(std::ceil(size.x() / resolution)), CV_8UC1,
                 cv::Scalar(kUnknown));
  for (const DecodedMap& m : maps) {
    // Three pixel centres of the map to the canvas: the affine warp.
    cv::Point2f from[3], to[3];
    const double corners[3][2] = {{0., 0.}, {1., 0.}, {0., 1.}};
    for (int k = 0; k < 3; ++k) {
      from[k] = cv::Point2f(corners[k][0], corners[k][1]);
      const Eigen::Vector2d p = image.ToImage(SiteFromSession(
          *m.session,
          PixelCentre(*m.map, m.grey.rows, corners[k][0], corners[k][1])));
      to[k] = cv::Point2f(p.x() - 0.5, p.y() - 0.5);
    }
    cv::Mat layer;
    cv::warpAffine(m.grey, layer, cv::getAffineTransform(from, to),
                   canvas.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT,
                   cv::Scalar(kUnknown));
    Combine(layer, &canvas);
  }
  const int longest = std::max(canvas.cols, canvas.rows);
  if (longest > max_side) {
    const double shrink = static_cast<double>(max_side) / longest;
    // Occupied pixels darken their area; unknown stays unknown where most of
    // the area is.
    cv::resize(canvas, canvas, cv::Size(), shrink, shrink, cv::INTER_AREA);
    image.resolution = resolution / shrink;
    image.max_corner.x() =
        image.min_corner.x() + canvas.cols * image.resolution;
    image.min_corner.y() =
        image.max_corner.y() - canvas.rows * image.resolution;
  }
  image.grey = canvas;
  return image;
}

absl::StatusOr<std::string> SitePlanHtml(const SiteSeries& site,
                                         const SiteForecast& forecast,
                                         int max_side) {
  const absl::StatusOr<SiteMapImage> map = ComposeSiteMap(site, max_side);
  if (!map.ok()) return map.status();
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", ShownGreys(map->grey), png)) {
    return absl::InternalError("could not encode the site plan as PNG");
  }
  const double width = map->grey.cols;
  const double height = map->grey.rows;
  // Line width and labels in image pixels, sized for the plan's width so
  // they stay legible when a 412 px phone shows the whole plan.
  const double stroke = std::max(0.25 / map->resolution, width / 110.);
  const double radius = std::max(width / 50., 1.6 * stroke);
  std::string svg = absl::StrFormat(
      "<svg class=\"plan\" viewBox=\"0 0 %.0f %.0f\" "
      "xmlns=\"http://www.w3.org/2000/svg\" role=\"img\" "
      "aria-label=\"site plan\">\n<image x=\"0\" y=\"0\" width=\"%.0f\" "
      "height=\"%.0f\" href=\"data:image/png;base64,%s\"/>\n",
      width, height, width, height,
      absl::Base64Escape(absl::string_view(
          reinterpret_cast<const char*>(png.data()), png.size())));
  std::map<WallStatus, int> counts;
  std::string labels;
  for (size_t w = 0; w < site.walls.size(); ++w) {
    const Wall& wall = site.walls[w];
    const WallForecast& readiness = forecast.walls[w];
    ++counts[readiness.status];
    const Eigen::Vector2d a = map->ToImage(wall.start);
    const Eigen::Vector2d b = map->ToImage(wall.end);
    // The number sits on the room side (the normal), off the line.
    const Eigen::Vector2d normal(wall.normal.x(), -wall.normal.y());
    const Eigen::Vector2d label =
        0.5 * (a + b) + (0.5 * stroke + 1.3 * radius) * normal.normalized();
    const std::string colour = StatusColour(readiness.status);
    absl::StrAppendFormat(
        &svg,
        "<a class=\"plan-wall\" href=\"#wall-%d\"><title>%s %s: %s (%s)"
        "</title><line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" "
        "stroke=\"%s\" stroke-width=\"%.1f\" stroke-linecap=\"round\"/>",
        wall.id, Number(w), HtmlEscape(wall.name),
        WallStatusName(readiness.status), HtmlEscape(readiness.reason), a.x(),
        a.y(), b.x(), b.y(), colour, stroke);
    // Labels last (drawn above every line), each in its wall's link.
    absl::StrAppendFormat(
        &labels,
        "<a class=\"plan-wall\" href=\"#wall-%d\"><circle cx=\"%.1f\" "
        "cy=\"%.1f\" r=\"%.1f\" fill=\"%s\" stroke=\"#fff\" "
        "stroke-width=\"%.1f\"/><text x=\"%.1f\" y=\"%.1f\" "
        "font-size=\"%.1f\" text-anchor=\"middle\" "
        "dominant-baseline=\"central\" "
        "fill=\"#fff\" font-weight=\"700\">%s</text></a>\n",
        wall.id, label.x(), label.y(), radius, colour, 0.15 * radius, label.x(),
        label.y(), 1.1 * radius, Number(w));
    absl::StrAppend(&svg, "</a>\n");
  }
  absl::StrAppend(&svg, labels, "</svg>\n");

  std::string legend = "<div class=\"plan-legend\">";
  for (const WallStatus status :
       {WallStatus::kReady, WallStatus::kOnTrack, WallStatus::kAtRisk,
        WallStatus::kAlert, WallStatus::kNoData}) {
    if (counts[status] == 0 && status == WallStatus::kNoData) continue;
    absl::StrAppendFormat(
        &legend, "<span><i style=\"background:%s\"></i>%s: %d</span>",
        StatusColour(status), WallStatusName(status), counts[status]);
  }
  absl::StrAppend(&legend, "</div>\n");
  return absl::StrCat(
      "<section id=\"plan\"><h2>Site plan</h2>\n", svg, legend,
      absl::StrFormat(
          "<p class=\"note\">Walls coloured by readiness for %s; tap a wall "
          "or its number for its section. Grey: the laser map of the "
          "sessions (dark: walls and obstacles it saw); %.0f m across.</p>"
          "</section>\n",
          HtmlEscape(forecast.required_strength),
          map->max_corner.x() - map->min_corner.x()));
}

}  // namespace curing
}  // namespace thermal_slam
