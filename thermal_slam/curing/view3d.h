#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_VIEW3D_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_VIEW3D_H_

#include <optional>
#include <string>

#include "proto/curing_options.pb.h"
#include "thermal_slam/curing/site_analysis.h"
#include "thermal_slam/curing/site_series.h"

namespace thermal_slam {
namespace curing {

// The report's interactive 3D view: the measurement points in the site frame
// (WebGL through three.js, inlined, so it works offline), coloured by the
// latest temperature, the maturity or the strength with a colour bar, the
// values of the point under the pointer, drag to turn, wheel or pinch to
// zoom. At most report.view3d_max_points points (a voxel grid thins them
// evenly); positions and values travel as 16-bit integers.

// Where three.js's module file is: $THERMAL_SLAM_WEB_DIR/three.module.min.js
// when set, else the npm package scripts/install_dependencies.sh installs
// into thermal_slam/curing/web/.
std::string ThreeModulePath();

// The text of that file; nullopt when it cannot be read.
std::optional<std::string> ReadThreeModule();

// The section. Without 'three_module' (not installed) it says so and how to
// install it instead of showing the view. After the first frame the page
// writes data-webgl ("ok", "blank", "unavailable" or "error: ...") and
// data-webgl-pixels (pixels that differ from the background) on <body>;
// report.html#view3d-only shows the view alone.
std::string View3dSection(const SiteSeries& site, const SiteAnalysis& analysis,
                          const proto::CuringOptions& options,
                          const std::optional<std::string>& three_module);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_VIEW3D_H_
