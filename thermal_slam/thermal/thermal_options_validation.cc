#include "thermal_slam/thermal/thermal_options_validation.h"

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "common/options_checks.h"

namespace thermal_slam {
namespace thermal {
namespace {

using common::CheckAtLeast;
using common::CheckFinite;
using common::FirstError;

// Keys below are relative to "thermal." (ValidateThermalOptions adds it).

absl::Status ValidateExtrusion(const proto::WallExtrusionOptions& o) {
  if (absl::Status status = FirstError(
          {CheckFinite("extrusion.",
                       {{"vertical_spacing", o.vertical_spacing()}},
                       /*positive=*/true),
           CheckFinite("extrusion.",
                       {{"floor_ceiling_margin", o.floor_ceiling_margin()},
                        {"min_range", o.min_range()}},
                       /*positive=*/false)});
      !status.ok()) {
    return status;
  }
  if (!(o.max_range() > o.min_range()) || !std::isfinite(o.max_range())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "extrusion.max_range: expected a finite number of metres > "
        "thermal.extrusion.min_range (",
        o.min_range(), "), got ", o.max_range()));
  }
  return absl::OkStatus();
}

absl::Status ValidateProjection(const proto::ThermalProjectionOptions& o) {
  if (!(o.max_incidence_angle() > 0. && o.max_incidence_angle() <= M_PI / 2.)) {
    return absl::InvalidArgumentError(
        absl::StrCat("projection.max_incidence_angle: expected radians in (0, "
                     "pi/2], got ",
                     o.max_incidence_angle()));
  }
  const proto::ColumnContinuityOptions& c = o.column_continuity();
  return FirstError(
      {CheckFinite("projection.",
                   {{"max_viewing_range", o.max_viewing_range()},
                    {"normal_estimation_radius", o.normal_estimation_radius()}},
                   /*positive=*/true),
       CheckFinite(
           "projection.",
           {{"max_image_time_offset_s", o.max_image_time_offset_s()},
            {"border_pixels", o.border_pixels()},
            {"occlusion_splat_size", o.occlusion_splat_size()},
            {"occlusion_depth_tolerance", o.occlusion_depth_tolerance()},
            {"occlusion_relative_depth_tolerance",
             o.occlusion_relative_depth_tolerance()}},
           /*positive=*/false),
       CheckAtLeast("projection.normal_estimation_half_window",
                    o.normal_estimation_half_window(), 1),
       CheckFinite(
           "projection.column_continuity.",
           {{"max_step", c.max_step()}, {"max_gradient", c.max_gradient()}},
           /*positive=*/false),
       CheckAtLeast("projection.column_continuity.min_resume_points",
                    c.min_resume_points(), 1)});
}

absl::Status ValidateNonWallFilter(const proto::NonWallFilterOptions& o) {
  if (!(o.max_inconsistent_fraction() >= 0. &&
        o.max_inconsistent_fraction() <= 1.)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "non_wall_filter.max_inconsistent_fraction: expected a number "
        "in [0, 1], got ",
        o.max_inconsistent_fraction()));
  }
  return FirstError(
      {CheckFinite("non_wall_filter.",
                   {{"max_temperature_stddev", o.max_temperature_stddev()},
                    {"min_viewpoint_baseline", o.min_viewpoint_baseline()},
                    {"min_segment_length", o.min_segment_length()}},
                   /*positive=*/false),
       CheckFinite(
           "non_wall_filter.",
           {{"segment_connection_distance", o.segment_connection_distance()}},
           /*positive=*/true)});
}

absl::Status ValidateResiduals(const proto::ThermalResidualOptions& o) {
  return FirstError(
      {CheckFinite(
           "residuals.",
           {{"max_node_distance", o.max_node_distance()},
            {"temperature_scale", o.temperature_scale()},
            {"normal_weight", o.normal_weight()},
            {"tangential_weight", o.tangential_weight()},
            {"temperature_weight", o.temperature_weight()},
            {"correspondence_reuse_max_translation",
             o.correspondence_reuse_max_translation()},
            {"correspondence_reuse_max_rotation",
             o.correspondence_reuse_max_rotation()},
            {"max_point_range", o.max_point_range()},
            {"unconstrained_search_window", o.unconstrained_search_window()}},
           /*positive=*/false),
       // The search's step and points matter only when it is on.
       o.unconstrained_search_window() > 0.
           ? CheckFinite(
                 "residuals.",
                 {{"unconstrained_search_step", o.unconstrained_search_step()},
                  {"unconstrained_search_radius",
                   o.unconstrained_search_radius()}},
                 /*positive=*/true)
           : absl::OkStatus(),
       o.unconstrained_search_window() > 0.
           ? CheckAtLeast("residuals.unconstrained_search_points",
                          o.unconstrained_search_points(), 1)
           : absl::OkStatus(),
       CheckFinite(
           "residuals.",
           {{"max_correspondence_distance", o.max_correspondence_distance()},
            {"huber_scale", o.huber_scale()}},
           /*positive=*/true),
       CheckAtLeast("residuals.min_node_index_separation",
                    o.min_node_index_separation(), 1),
       CheckAtLeast("residuals.max_pairs_per_node", o.max_pairs_per_node(), 0),
       CheckAtLeast("residuals.max_correspondences_per_pair",
                    o.max_correspondences_per_pair(), 1),
       CheckAtLeast("residuals.min_correspondences", o.min_correspondences(),
                    1),
       CheckAtLeast("residuals.gradient_neighbours", o.gradient_neighbours(),
                    0),
       CheckAtLeast("residuals.num_search_threads", o.num_search_threads(),
                    1)});
}

absl::Status ValidateOutput(const proto::ThermalOutputOptions& o) {
  if (absl::Status status = FirstError(
          {CheckFinite("output.",
                       {{"elevation_resolution", o.elevation_resolution()},
                        {"top_view_resolution", o.top_view_resolution()},
                        {"wall_line_tolerance", o.wall_line_tolerance()}},
                       /*positive=*/true),
           CheckFinite("output.", {{"min_wall_length", o.min_wall_length()}},
                       /*positive=*/false)});
      !status.ok()) {
    return status;
  }
  if (!std::isfinite(o.colour_scale_min()) ||
      !std::isfinite(o.colour_scale_max()) ||
      !(o.colour_scale_max() > o.colour_scale_min())) {
    return absl::InvalidArgumentError(
        absl::StrCat("output.colour_scale_max: expected finite degC with "
                     "colour_scale_max > colour_scale_min, got min ",
                     o.colour_scale_min(), ", max ", o.colour_scale_max()));
  }
  return absl::OkStatus();
}

absl::Status ValidateOdometry(const proto::ThermalOdometryOptions& o) {
  if (!o.enabled()) return absl::OkStatus();
  return FirstError(
      {CheckFinite("odometry.",
                   {{"voxel_size", o.voxel_size()},
                    {"max_range", o.max_range()},
                    {"search_half_width", o.search_half_width()},
                    {"max_shift_stddev", o.max_shift_stddev()}},
                   /*positive=*/true),
       o.voxel_size() <= o.search_half_width()
           ? absl::OkStatus()
           : absl::InvalidArgumentError(absl::StrCat(
                 "odometry.search_half_width: expected metres >= "
                 "thermal.odometry.voxel_size (the search's step, ",
                 o.voxel_size(), "), got ", o.search_half_width())),
       CheckAtLeast("odometry.max_voxels", o.max_voxels(), 1),
       CheckAtLeast("odometry.min_points", o.min_points(), 1),
       CheckAtLeast("odometry.max_points", o.max_points(), o.min_points())});
}

}  // namespace

absl::Status ValidateThermalOptions(const proto::ThermalOptions& options) {
  return common::Prefixed(
      "thermal.",
      FirstError(
          {ValidateExtrusion(options.extrusion()),
           ValidateProjection(options.projection()),
           ValidateNonWallFilter(options.non_wall_filter()),
           CheckFinite("map.",
                       {{"voxel_size", options.map().voxel_size()},
                        {"reference_range", options.map().reference_range()}},
                       /*positive=*/true),
           CheckAtLeast("map.min_views", options.map().min_views(), 1),
           ValidateResiduals(options.residuals()),
           ValidateOutput(options.output()),
           CheckAtLeast("num_cloud_threads", options.num_cloud_threads(), 0),
           ValidateOdometry(options.odometry())}));
}

}  // namespace thermal
}  // namespace thermal_slam
