#include "mapping/map_limits.h"

#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "common/transform_proto.h"
#include "glog/logging.h"

namespace thermal_slam {
namespace mapping {
namespace {

// Larger grids (over a billion cells) are certainly damaged data.
constexpr int64_t kMaxNumCells = int64_t{1} << 30;

// Cell indices of points far outside any grid saturate here: well clear of
// every grid, with room to add search offsets without overflowing an int.
constexpr double kMaxCellIndex = double{1 << 29};

// floor(value) as an int, saturated to +-kMaxCellIndex (NaN to the low end):
// casting an out-of-range double to int is undefined behaviour.
int SaturatedFloor(const double value) {
  if (!(value > -kMaxCellIndex)) return -static_cast<int>(kMaxCellIndex);
  if (value >= kMaxCellIndex) return static_cast<int>(kMaxCellIndex);
  return static_cast<int>(std::floor(value));
}

}  // namespace

MapLimits::MapLimits(const double resolution, const Eigen::Vector2d& max,
                     const CellLimits& cell_limits)
    : resolution_(resolution),
      max_(max),
      min_(max - resolution * Eigen::Vector2d(cell_limits.num_x_cells,
                                              cell_limits.num_y_cells)),
      cell_limits_(cell_limits) {
  CHECK_GT(resolution_, 0.);
  CHECK_GE(cell_limits.num_x_cells, 0);
  CHECK_GE(cell_limits.num_y_cells, 0);
}

Eigen::Array2i MapLimits::GetCellIndex(const Eigen::Vector2f& point) const {
  return Eigen::Array2i(SaturatedFloor((point.x() - min_.x()) / resolution_),
                        SaturatedFloor((point.y() - min_.y()) / resolution_));
}

Eigen::Vector2f MapLimits::GetCellCenter(const Eigen::Array2i& cell) const {
  return Eigen::Vector2f(
      static_cast<float>(min_.x() + resolution_ * (cell.x() + 0.5)),
      static_cast<float>(min_.y() + resolution_ * (cell.y() + 0.5)));
}

bool MapLimits::Contains(const Eigen::Array2i& cell) const {
  return cell.x() >= 0 && cell.y() >= 0 &&
         cell.x() < cell_limits_.num_x_cells &&
         cell.y() < cell_limits_.num_y_cells;
}

proto::MapLimits2D MapLimits::ToProto() const {
  proto::MapLimits2D result;
  result.set_resolution(resolution_);
  *result.mutable_max() = common::ToProto(max_);
  result.mutable_cell_limits()->set_num_x_cells(cell_limits_.num_x_cells);
  result.mutable_cell_limits()->set_num_y_cells(cell_limits_.num_y_cells);
  return result;
}

absl::StatusOr<MapLimits> MapLimits::FromProto(
    const proto::MapLimits2D& proto) {
  if (!std::isfinite(proto.resolution()) || proto.resolution() <= 0.) {
    return absl::InvalidArgumentError(
        absl::StrCat("MapLimits2D.resolution: expected a positive finite "
                     "number, got ",
                     proto.resolution()));
  }
  if (!std::isfinite(proto.max().x()) || !std::isfinite(proto.max().y())) {
    return absl::InvalidArgumentError(
        absl::StrCat("MapLimits2D.max: expected finite coordinates, got (",
                     proto.max().x(), ", ", proto.max().y(), ")"));
  }
  const int num_x = proto.cell_limits().num_x_cells();
  const int num_y = proto.cell_limits().num_y_cells();
  if (num_x < 0 || num_y < 0 ||
      static_cast<int64_t>(num_x) * num_y > kMaxNumCells) {
    return absl::InvalidArgumentError(absl::StrCat(
        "MapLimits2D.cell_limits: expected non-negative cell counts with at "
        "most ",
        kMaxNumCells, " cells, got ", num_x, " x ", num_y));
  }
  return MapLimits(proto.resolution(), common::ToEigen(proto.max()),
                   CellLimits{num_x, num_y});
}

}  // namespace mapping
}  // namespace thermal_slam
