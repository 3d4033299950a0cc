#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_SITE_PLAN_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_SITE_PLAN_H_

#include <string>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "opencv2/core/mat.hpp"
#include "thermal_slam/curing/forecast.h"
#include "thermal_slam/curing/site_series.h"

namespace thermal_slam {
namespace curing {

// The site's occupancy map in the site frame: every session's map placed with
// its site_from_session (occupied wins over free, free over unknown), cut to
// the walls with a 1.5 m margin (to the maps on a site without walls), no
// side longer than 'max_side' pixels.
struct SiteMapImage {
  cv::Mat grey;  // CV_8UC1: 254 free, 0 occupied, 205 unknown; row 0 on top
  double resolution = 0.;                                // m per pixel
  Eigen::Vector2d min_corner = Eigen::Vector2d::Zero();  // site frame, m
  Eigen::Vector2d max_corner = Eigen::Vector2d::Zero();

  // Image coordinates (pixels, x right, y down) of a site point.
  Eigen::Vector2d ToImage(const Eigen::Vector2d& site_point) const;
};

// Errors: a stored map that does not decode (naming its session).
absl::StatusOr<SiteMapImage> ComposeSiteMap(const SiteSeries& site,
                                            int max_side);

// The report's site plan, inline SVG over the composed map: every wall a
// thick line in its status colour, numbered (its place in site.walls, 1
// first), a link to its section (#wall-ID) with its status as tooltip, and a
// legend. Scales to its container (viewBox), so it fits a 412 px phone.
absl::StatusOr<std::string> SitePlanHtml(const SiteSeries& site,
                                         const SiteForecast& forecast,
                                         int max_side);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_SITE_PLAN_H_
