#include "thermal_slam/thermal/compact_thermal_cloud.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "glog/logging.h"

namespace thermal_slam {
namespace thermal {
namespace {

bool SameBits(const float a, const float b) {
  return std::memcmp(&a, &b, sizeof(float)) == 0;
}

bool SamePoint(const ThermalPoint& a, const ThermalPoint& b) {
  return SameBits(a.position.x(), b.position.x()) &&
         SameBits(a.position.y(), b.position.y()) &&
         SameBits(a.position.z(), b.position.z()) &&
         SameBits(a.normal.x(), b.normal.x()) &&
         SameBits(a.normal.y(), b.normal.y()) &&
         SameBits(a.temperature, b.temperature) && SameBits(a.range, b.range) &&
         SameBits(a.incidence, b.incidence) &&
         SameBits(a.footprint, b.footprint) && a.column == b.column;
}

}  // namespace

CompactThermalCloud CompactThermalCloud::Create(
    const ThermalCloud& cloud, const std::vector<WallColumn>& columns,
    std::shared_ptr<const std::vector<float>> heights,
    const common::Rigid3d& camera_from_node, const double fx) {
  CHECK(heights != nullptr);
  CompactThermalCloud result;
  result.node_time_ = cloud.node_time;
  result.image_time_ = cloud.image_time;
  result.camera_position_ = cloud.camera_position;
  result.rotation_ = camera_from_node.rotation().matrix();
  result.translation_ = camera_from_node.translation();
  result.fx_ = fx;
  result.heights_ = std::move(heights);
  const std::vector<float>& height_table = *result.heights_;
  const size_t n = cloud.points.size();
  result.column_slot_.reserve(n);
  result.height_index_.reserve(n);
  result.temperature_.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const ThermalPoint& point = cloud.points[i];
    result.temperature_.push_back(point.temperature);
    // Points come column by column: the slot is the last one or a new one.
    int slot = -1;
    if (!result.columns_.empty() &&
        result.columns_.back().index == point.column) {
      slot = static_cast<int>(result.columns_.size()) - 1;
    } else if (point.column >= 0 &&
               point.column < static_cast<int>(columns.size()) &&
               result.columns_.size() < kVerbatim) {
      result.columns_.push_back(Column{point.column, columns[point.column]});
      slot = static_cast<int>(result.columns_.size()) - 1;
    }
    const auto height = std::find_if(
        height_table.begin(), height_table.end(),
        [&point](float h) { return SameBits(h, point.position.z()); });
    const size_t height_index = height - height_table.begin();
    if (slot < 0 || height == height_table.end() ||
        height_index > std::numeric_limits<uint8_t>::max()) {
      result.column_slot_.push_back(kVerbatim);
      result.height_index_.push_back(0);
      result.verbatim_.emplace_back(static_cast<uint32_t>(i), point);
      continue;
    }
    result.column_slot_.push_back(static_cast<uint16_t>(slot));
    result.height_index_.push_back(static_cast<uint8_t>(height_index));
    if (!SamePoint(result.Recompute(i, /*view_attributes=*/true), point)) {
      result.column_slot_.back() = kVerbatim;
      result.verbatim_.emplace_back(static_cast<uint32_t>(i), point);
    }
  }
  result.columns_.shrink_to_fit();
  result.verbatim_.shrink_to_fit();
  return result;
}

ThermalPoint CompactThermalCloud::Recompute(const size_t i,
                                            const bool view_attributes) const {
  const Column& column = columns_[column_slot_[i]];
  const float height = (*heights_)[height_index_[i]];
  ThermalPoint point{};
  point.position = Eigen::Vector3f(column.column.position.x(),
                                   column.column.position.y(), height);
  point.normal = column.column.normal;
  point.temperature = temperature_[i];
  point.column = column.index;
  if (!view_attributes) return point;
  const Eigen::Vector3d in_camera =
      WallPointInCamera(rotation_, translation_, column.column, height);
  point.range = static_cast<float>(in_camera.norm());
  const float depth = static_cast<float>(in_camera.z());
  point.incidence = IncidenceAngle(CosIncidence(point.position, point.normal,
                                                camera_position_, point.range));
  point.footprint = PixelFootprint(depth, fx_);
  return point;
}

Eigen::Vector3f CompactThermalCloud::position(const size_t i) const {
  if (column_slot_[i] == kVerbatim) {
    const auto it = std::lower_bound(
        verbatim_.begin(), verbatim_.end(), static_cast<uint32_t>(i),
        [](const std::pair<uint32_t, ThermalPoint>& entry, uint32_t index) {
          return entry.first < index;
        });
    return it->second.position;
  }
  const WallColumn& column = columns_[column_slot_[i]].column;
  return Eigen::Vector3f(column.position.x(), column.position.y(),
                         (*heights_)[height_index_[i]]);
}

Eigen::Vector2f CompactThermalCloud::normal(const size_t i) const {
  if (column_slot_[i] == kVerbatim) {
    const auto it = std::lower_bound(
        verbatim_.begin(), verbatim_.end(), static_cast<uint32_t>(i),
        [](const std::pair<uint32_t, ThermalPoint>& entry, uint32_t index) {
          return entry.first < index;
        });
    return it->second.normal;
  }
  return columns_[column_slot_[i]].column.normal;
}

ThermalCloud CompactThermalCloud::Decode() const {
  return DecodeWith(/*view_attributes=*/true);
}

ThermalCloud CompactThermalCloud::DecodeForMatching() const {
  return DecodeWith(/*view_attributes=*/false);
}

ThermalCloud CompactThermalCloud::DecodeWith(const bool view_attributes) const {
  ThermalCloud cloud;
  cloud.node_time = node_time_;
  cloud.image_time = image_time_;
  cloud.camera_position = camera_position_;
  const size_t n = size();
  cloud.points.reserve(n);
  auto verbatim = verbatim_.begin();
  for (size_t i = 0; i < n; ++i) {
    if (column_slot_[i] == kVerbatim) {
      cloud.points.push_back(verbatim->second);
      ++verbatim;
    } else {
      cloud.points.push_back(Recompute(i, view_attributes));
    }
  }
  return cloud;
}

size_t CompactThermalCloud::MemoryBytes() const {
  return columns_.capacity() * sizeof(Column) +
         column_slot_.capacity() * sizeof(uint16_t) +
         height_index_.capacity() * sizeof(uint8_t) +
         temperature_.capacity() * sizeof(float) +
         verbatim_.capacity() * sizeof(verbatim_[0]);
}

}  // namespace thermal
}  // namespace thermal_slam
