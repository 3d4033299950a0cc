#include "mapping/static_return_filter_2d.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "glog/logging.h"

namespace thermal_slam {
namespace mapping {

void StaticReturnFilter2D::ForgetCells(const std::vector<int64_t>& cells,
                                       NodesByCell* const nodes_by_cell) {
  for (const int64_t cell : cells) {
    auto it = nodes_by_cell->find(cell);
    // The oldest node has the smallest sequence number: first in the list.
    it->second.erase(it->second.begin());
    if (it->second.empty()) nodes_by_cell->erase(it);
  }
}

StaticReturnFilter2D::StaticReturnFilter2D(
    const proto::StaticReturnFilterOptions& options)
    : options_(options) {
  CHECK_GT(options_.match_radius(), 0.);
  CHECK_GE(options_.min_baseline(), 0.);
  CHECK_GE(options_.min_confirming_nodes(), 1);
  CHECK_GT(options_.max_history_travel(), 0.);
  CHECK_GE(options_.max_history_nodes(), 1);
}

int64_t StaticReturnFilter2D::CellOf(const Eigen::Vector2f& point, const int dx,
                                     const int dy) const {
  const double inverse_cell = 1. / options_.match_radius();
  const int ix = static_cast<int>(std::floor(point.x() * inverse_cell)) + dx;
  const int iy = static_cast<int>(std::floor(point.y() * inverse_cell)) + dy;
  // ix in the high 32 bits, iy in the low ones, shifted unsigned: a left shift
  // of a negative signed value is undefined (UBSan on any negative x).
  return static_cast<int64_t>(
      (static_cast<uint64_t>(static_cast<uint32_t>(ix)) << 32) |
      static_cast<uint64_t>(static_cast<uint32_t>(iy)));
}

bool StaticReturnFilter2D::IsConfirmed(const NodesByCell& nodes_by_cell,
                                       const Eigen::Vector2f& point,
                                       const std::vector<char>& far_enough,
                                       std::vector<int64_t>* confirming) const {
  const int64_t first_sequence = nodes_.front().sequence;
  confirming->clear();
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      const auto it = nodes_by_cell.find(CellOf(point, dx, dy));
      if (it == nodes_by_cell.end()) continue;
      for (const int64_t sequence : it->second) {
        if (!far_enough[sequence - first_sequence]) continue;
        if (std::find(confirming->begin(), confirming->end(), sequence) !=
            confirming->end()) {
          continue;
        }
        confirming->push_back(sequence);
        if (static_cast<int>(confirming->size()) >=
            options_.min_confirming_nodes()) {
          return true;
        }
      }
    }
  }
  return false;
}

bool StaticReturnFilter2D::FarEnoughNodes(
    const Eigen::Vector2f& origin, std::vector<char>* const far_enough) const {
  far_enough->assign(nodes_.size(), 0);
  bool any_far_enough = false;
  for (size_t i = 0; i < nodes_.size(); ++i) {
    (*far_enough)[i] =
        (nodes_[i].origin - origin).norm() >= options_.min_baseline();
    any_far_enough = any_far_enough || (*far_enough)[i];
  }
  return any_far_enough;
}

std::vector<int> StaticReturnFilter2D::IndicesNear(
    const NodesByCell& nodes_by_cell, const common::Rigid2d& local_from_points,
    const sensor::PointCloud& points, const bool all_if_none_far) const {
  std::vector<char> far_enough;
  const bool any_far_enough = FarEnoughNodes(
      local_from_points.translation().cast<float>(), &far_enough);
  std::vector<int> indices;
  if (!any_far_enough && !all_if_none_far) return indices;
  indices.reserve(points.size());
  const common::Rigid2f transform = local_from_points.cast<float>();
  std::vector<int64_t> confirming;
  for (size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;
    if (!any_far_enough ||
        IsConfirmed(nodes_by_cell, transform * points[i].head<2>(), far_enough,
                    &confirming)) {
      indices.push_back(static_cast<int>(i));
    }
  }
  return indices;
}

std::vector<int> StaticReturnFilter2D::ConfirmedIndices(
    const common::Rigid2d& local_from_points,
    const sensor::PointCloud& points) const {
  return IndicesNear(nodes_by_cell_, local_from_points, points,
                     /*all_if_none_far=*/true);
}

std::vector<int> StaticReturnFilter2D::OnStructureIndices(
    const common::Rigid2d& local_from_points,
    const sensor::PointCloud& points) const {
  return IndicesNear(nodes_by_structure_cell_, local_from_points, points,
                     /*all_if_none_far=*/false);
}

std::vector<int64_t> StaticReturnFilter2D::DistinctCells(
    const sensor::PointCloud& returns, const std::vector<char>& low,
    const bool only_not_low) const {
  std::vector<int64_t> cells;
  cells.reserve(returns.size());
  for (size_t i = 0; i < returns.size(); ++i) {
    if (!returns[i].allFinite()) continue;
    if (only_not_low && !low.empty() && low[i]) continue;
    cells.push_back(CellOf(returns[i].head<2>(), 0, 0));
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

void StaticReturnFilter2D::Remember(const Eigen::Vector2f& origin,
                                    const sensor::PointCloud& returns,
                                    const std::vector<char>& low) {
  CHECK(low.empty() || low.size() == returns.size());
  RememberedNode node;
  node.sequence = next_sequence_++;
  node.origin = origin;
  node.travel = nodes_.empty() ? 0.
                               : nodes_.back().travel +
                                     (origin - nodes_.back().origin).norm();
  node.cells = DistinctCells(returns, low, /*only_not_low=*/false);
  node.structure_cells = DistinctCells(returns, low, /*only_not_low=*/true);
  for (const int64_t cell : node.cells) {
    nodes_by_cell_[cell].push_back(node.sequence);
  }
  for (const int64_t cell : node.structure_cells) {
    nodes_by_structure_cell_[cell].push_back(node.sequence);
  }
  nodes_.push_back(std::move(node));
  Forget();
}

void StaticReturnFilter2D::Forget() {
  while (static_cast<int>(nodes_.size()) > options_.max_history_nodes() ||
         nodes_.back().travel - nodes_.front().travel >
             options_.max_history_travel()) {
    const RememberedNode& oldest = nodes_.front();
    ForgetCells(oldest.cells, &nodes_by_cell_);
    ForgetCells(oldest.structure_cells, &nodes_by_structure_cell_);
    nodes_.pop_front();
  }
}

}  // namespace mapping
}  // namespace thermal_slam
