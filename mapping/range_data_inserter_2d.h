#ifndef THERMAL_SLAM_MAPPING_RANGE_DATA_INSERTER_2D_H_
#define THERMAL_SLAM_MAPPING_RANGE_DATA_INSERTER_2D_H_

#include <cstdint>
#include <vector>

#include "mapping/probability_grid.h"
#include "proto/submaps_options.pb.h"
#include "sensor/range_data.h"

namespace thermal_slam {
namespace mapping {

// Inserts a scan into a probability grid: the cell of each return is a hit, the
// cells crossed by each beam before it (and by each miss) are misses. Every
// cell changes at most once per scan, hits taking precedence (Hess et al. 2016,
// Sec. III-B).
class ProbabilityGridRangeDataInserter2D {
 public:
  explicit ProbabilityGridRangeDataInserter2D(
      const proto::RangeDataInserterOptions2D& options);

  // 'range_data' in the grid's frame (x, y used). Grows 'grid' as needed.
  void Insert(const sensor::RangeData& range_data, ProbabilityGrid* grid) const;

 private:
  proto::RangeDataInserterOptions2D options_;
  std::vector<uint16_t> hit_table_;
  std::vector<uint16_t> miss_table_;
};

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_RANGE_DATA_INSERTER_2D_H_
