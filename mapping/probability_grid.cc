#include "mapping/probability_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "glog/logging.h"

namespace thermal_slam {
namespace mapping {
namespace {

Eigen::Array2i EmptyBoxMin() {
  return Eigen::Array2i::Constant(std::numeric_limits<int>::max());
}
Eigen::Array2i EmptyBoxMax() {
  return Eigen::Array2i::Constant(std::numeric_limits<int>::min());
}

}  // namespace

ProbabilityGrid::ProbabilityGrid(const MapLimits& limits)
    : limits_(limits),
      cells_(static_cast<size_t>(limits.cell_limits().num_x_cells) *
                 limits.cell_limits().num_y_cells,
             kUnknownValue),
      known_min_(EmptyBoxMin()),
      known_max_(EmptyBoxMax()) {}

float ProbabilityGrid::GetCorrespondenceCost(const Eigen::Array2i& cell) const {
  if (!limits_.Contains(cell)) return kMaxCorrespondenceCost;
  return ValueToCorrespondenceCostTable()[cells_[ToFlatIndex(cell)]];
}

float ProbabilityGrid::GetProbability(const Eigen::Array2i& cell) const {
  return 1.f - GetCorrespondenceCost(cell);
}

bool ProbabilityGrid::IsKnown(const Eigen::Array2i& cell) const {
  return limits_.Contains(cell) &&
         (cells_[ToFlatIndex(cell)] & ~kUpdateMarker) != kUnknownValue;
}

void ProbabilityGrid::SetProbability(const Eigen::Array2i& cell,
                                     const float probability) {
  Eigen::Array2i grown_cell = cell;
  if (!limits_.Contains(cell)) {
    grown_cell += GrowLimits(limits_.GetCellCenter(cell));
  }
  uint16_t& value = cells_[ToFlatIndex(grown_cell)];
  value = (value & kUpdateMarker) |
          CorrespondenceCostToValue(1.f - ClampProbability(probability));
  GrowKnownBox(grown_cell);
}

void ProbabilityGrid::FinishUpdate() {
  for (const int flat_index : update_indices_) {
    DCHECK_GE(cells_[flat_index], kUpdateMarker);
    cells_[flat_index] -= kUpdateMarker;
  }
  update_indices_.clear();
}

Eigen::Array2i ProbabilityGrid::GrowLimits(const Eigen::Vector2f& point) {
  CHECK(std::isfinite(point.x()) && std::isfinite(point.y()))
      << point.transpose();
  Eigen::Array2i total_offset = Eigen::Array2i::Zero();
  while (!limits_.Contains(limits_.GetCellIndex(point))) {
    const CellLimits& old_cell_limits = limits_.cell_limits();
    Eigen::Array2i offset;
    const MapLimits new_limits = DoubledAboutCentre(limits_, &offset);
    const CellLimits& new_cell_limits = new_limits.cell_limits();
    std::vector<uint16_t> new_cells(
        static_cast<size_t>(new_cell_limits.num_x_cells) *
            new_cell_limits.num_y_cells,
        kUnknownValue);
    for (int y = 0; y < old_cell_limits.num_y_cells; ++y) {
      std::copy_n(cells_.begin() + y * old_cell_limits.num_x_cells,
                  old_cell_limits.num_x_cells,
                  new_cells.begin() + offset.x() +
                      (y + offset.y()) * new_cell_limits.num_x_cells);
    }
    for (int& flat_index : update_indices_) {
      const int x = flat_index % old_cell_limits.num_x_cells;
      const int y = flat_index / old_cell_limits.num_x_cells;
      flat_index =
          x + offset.x() + (y + offset.y()) * new_cell_limits.num_x_cells;
    }
    cells_ = std::move(new_cells);
    limits_ = new_limits;
    if (known_min_.x() <= known_max_.x()) {
      known_min_ += offset;
      known_max_ += offset;
    }
    total_offset += offset;
  }
  return total_offset;
}

CellLimits ProbabilityGrid::GrownCellLimits(const Eigen::Vector2f& min,
                                            const Eigen::Vector2f& max) const {
  CHECK(min.allFinite() && max.allFinite())
      << min.transpose() << " " << max.transpose();
  MapLimits limits = limits_;
  Eigen::Array2i unused_offset;
  // The same doublings GrowLimits(min) then GrowLimits(max) make.
  for (const Eigen::Vector2f* point : {&min, &max}) {
    while (!limits.Contains(limits.GetCellIndex(*point))) {
      limits = DoubledAboutCentre(limits, &unused_offset);
    }
  }
  return limits.cell_limits();
}

MapLimits ProbabilityGrid::DoubledAboutCentre(const MapLimits& limits,
                                              Eigen::Array2i* offset) {
  const CellLimits& old_cell_limits = limits.cell_limits();
  const int old_num_x = std::max(old_cell_limits.num_x_cells, 1);
  const int old_num_y = std::max(old_cell_limits.num_y_cells, 1);
  // Old cell (i, j) becomes (i + num_x / 2, j + num_y / 2).
  *offset = Eigen::Array2i(old_num_x / 2, old_num_y / 2);
  const CellLimits new_cell_limits{2 * old_num_x, 2 * old_num_y};
  const double resolution = limits.resolution();
  const Eigen::Vector2d new_min =
      limits.min() - resolution * offset->cast<double>().matrix();
  return MapLimits(
      resolution,
      new_min + resolution * Eigen::Vector2d(new_cell_limits.num_x_cells,
                                             new_cell_limits.num_y_cells),
      new_cell_limits);
}

void ProbabilityGrid::ComputeCroppedLimits(Eigen::Array2i* offset,
                                           CellLimits* limits) const {
  if (known_min_.x() > known_max_.x()) {
    *offset = Eigen::Array2i::Zero();
    *limits = CellLimits{0, 0};
    return;
  }
  *offset = known_min_;
  *limits = CellLimits{known_max_.x() - known_min_.x() + 1,
                       known_max_.y() - known_min_.y() + 1};
}

ProbabilityGrid ProbabilityGrid::ComputeCroppedGrid() const {
  Eigen::Array2i offset;
  CellLimits cell_limits;
  ComputeCroppedLimits(&offset, &cell_limits);
  if (cell_limits.num_x_cells == 0) {
    offset = Eigen::Array2i::Zero();
    cell_limits = CellLimits{1, 1};
  }
  const double resolution = limits_.resolution();
  const Eigen::Vector2d min =
      limits_.min() + resolution * offset.cast<double>().matrix();
  ProbabilityGrid cropped(
      MapLimits(resolution,
                min + resolution * Eigen::Vector2d(cell_limits.num_x_cells,
                                                   cell_limits.num_y_cells),
                cell_limits));
  for (int y = 0; y < cell_limits.num_y_cells; ++y) {
    for (int x = 0; x < cell_limits.num_x_cells; ++x) {
      const Eigen::Array2i cell(x, y);
      if (!IsKnown(cell + offset)) continue;
      cropped.cells_[cropped.ToFlatIndex(cell)] =
          cells_[ToFlatIndex(cell + offset)] & ~kUpdateMarker;
      cropped.GrowKnownBox(cell);
    }
  }
  return cropped;
}

proto::ProbabilityGrid2D ProbabilityGrid::ToProto() const {
  proto::ProbabilityGrid2D result;
  *result.mutable_limits() = limits_.ToProto();
  result.mutable_cells()->Reserve(static_cast<int>(cells_.size()));
  for (const uint16_t value : cells_) {
    result.add_cells(value & ~kUpdateMarker);
  }
  return result;
}

absl::StatusOr<ProbabilityGrid> ProbabilityGrid::FromProto(
    const proto::ProbabilityGrid2D& proto) {
  absl::StatusOr<MapLimits> limits = MapLimits::FromProto(proto.limits());
  if (!limits.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("ProbabilityGrid2D.limits: ", limits.status().message()));
  }
  const CellLimits& cell_limits = limits->cell_limits();
  const int64_t expected_size =
      static_cast<int64_t>(cell_limits.num_x_cells) * cell_limits.num_y_cells;
  if (proto.cells_size() != expected_size) {
    return absl::InvalidArgumentError(absl::StrCat(
        "ProbabilityGrid2D.cells: expected ", expected_size, " values (",
        cell_limits.num_x_cells, " x ", cell_limits.num_y_cells,
        " cells), got ", proto.cells_size()));
  }
  ProbabilityGrid grid(*limits);
  for (int y = 0; y < cell_limits.num_y_cells; ++y) {
    for (int x = 0; x < cell_limits.num_x_cells; ++x) {
      const int flat_index = x + cell_limits.num_x_cells * y;
      const uint32_t value = proto.cells(flat_index);
      if (value >= static_cast<uint32_t>(kValueCount)) {
        return absl::InvalidArgumentError(absl::StrCat(
            "ProbabilityGrid2D.cells[", flat_index, "] (cell ", x, ", ", y,
            "): expected a value below ", kValueCount, ", got ", value));
      }
      grid.cells_[flat_index] = static_cast<uint16_t>(value);
      if (value != kUnknownValue) grid.GrowKnownBox(Eigen::Array2i(x, y));
    }
  }
  return grid;
}

}  // namespace mapping
}  // namespace thermal_slam
