#ifndef THERMAL_SLAM_MAPPING_SUBMAP_2D_H_
#define THERMAL_SLAM_MAPPING_SUBMAP_2D_H_

#include <memory>
#include <vector>

#include "Eigen/Core"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "common/rigid_transform.h"
#include "mapping/probability_grid.h"
#include "mapping/range_data_inserter_2d.h"
#include "proto/grid_2d.pb.h"
#include "proto/submaps_options.pb.h"
#include "sensor/range_data.h"

namespace thermal_slam {
namespace mapping {

// A 2D submap: a probability grid in the trajectory's local frame, built from a
// bounded number (or path length) of consecutive scans, frozen once finished.
class Submap2D {
 public:
  Submap2D(const Eigen::Vector2f& origin,
           std::unique_ptr<ProbabilityGrid> grid);

  // Translation = origin, identity rotation.
  const common::Rigid3d& local_pose() const { return local_pose_; }
  const ProbabilityGrid& grid() const { return *grid_; }
  int num_range_data() const { return num_range_data_; }
  bool insertion_finished() const { return insertion_finished_; }

  // 'range_data_in_local' in the trajectory's local frame. Not after Finish().
  // If the grid would have to grow beyond 'max_side_in_cells' cells in x or y,
  // it is left unchanged and false is returned; the range data counts towards
  // num_range_data() either way, so that the submap still finishes.
  bool InsertRangeData(const sensor::RangeData& range_data_in_local,
                       const ProbabilityGridRangeDataInserter2D& inserter,
                       int max_side_in_cells);
  // Freezes the submap and crops its grid to the known cells.
  void Finish();

  proto::Submap2D ToProto() const;
  static absl::StatusOr<std::unique_ptr<Submap2D>> FromProto(
      const proto::Submap2D& proto);

 private:
  common::Rigid3d local_pose_;
  std::unique_ptr<ProbabilityGrid> grid_;
  int num_range_data_ = 0;
  bool insertion_finished_ = false;
};

// OK if num_range_data >= 1, resolution > 0, initial_size_in_cells >= 1,
// max_grid_side_length is finite and at least the initial grid's side, and the
// inserter options are valid; otherwise an error naming the field.
absl::Status ValidateSubmapsOptions(const proto::SubmapsOptions& options);

// The (up to) two submaps scans are inserted into. The newest one is half full
// once it holds 'num_range_data' scans or (if max_travel_distance > 0) its
// scans' origins have travelled max_travel_distance; then the older one is
// finished and the next scan starts a new one. So each finished submap holds
// at most 2 * num_range_data scans and consecutive submaps overlap by half.
class ActiveSubmaps2D {
 public:
  // Dies on invalid options (see ValidateSubmapsOptions).
  explicit ActiveSubmaps2D(const proto::SubmapsOptions& options);

  ActiveSubmaps2D(const ActiveSubmaps2D&) = delete;
  ActiveSubmaps2D& operator=(const ActiveSubmaps2D&) = delete;

  // Inserts into the active submaps (starting a new one at the scan's origin
  // when needed, finishing the old one when the new one is half full).
  // Returns the submaps inserted into, oldest first; a submap finished by this
  // call is among them (insertion_finished() is then true).
  std::vector<std::shared_ptr<const Submap2D>> InsertRangeData(
      const sensor::RangeData& range_data_in_local);

  // The next InsertRangeData finishes the active submaps without inserting
  // into them and starts a new one at its origin; until then they stay
  // active (for matching). The pose graph is not told that they finished, so
  // they are no loop closure targets. Used where local SLAM's submaps hold
  // poses it could not fix along a corridor: the scans that follow must not
  // be tied rigidly to them.
  void StartAfresh() { start_afresh_ = true; }

  // The active submaps, oldest first (0, 1 or 2).
  std::vector<std::shared_ptr<const Submap2D>> submaps() const;

  // Range data left out of at least one submap because its grid would have
  // grown beyond options.max_grid_side_length().
  int num_range_data_beyond_max_side() const {
    return num_range_data_beyond_max_side_;
  }

 private:
  bool NewestSubmapIsHalfFull() const;
  void AddSubmap(const Eigen::Vector2f& origin);

  const proto::SubmapsOptions options_;
  const ProbabilityGridRangeDataInserter2D inserter_;
  // options.max_grid_side_length() in cells.
  const int max_side_in_cells_;
  std::vector<std::shared_ptr<Submap2D>> submaps_;
  int num_range_data_beyond_max_side_ = 0;
  bool start_afresh_ = false;
  // Path length between the origins of the scans in the newest submap (m),
  // and the last scan's origin.
  double travel_in_newest_submap_ = 0.;
  Eigen::Vector2f last_origin_ = Eigen::Vector2f::Zero();
};

}  // namespace mapping
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_MAPPING_SUBMAP_2D_H_
