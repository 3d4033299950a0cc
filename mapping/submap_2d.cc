#include "mapping/submap_2d.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "absl/strings/str_cat.h"
#include "common/transform_proto.h"
#include "glog/logging.h"

namespace thermal_slam {
namespace mapping {

Submap2D::Submap2D(const Eigen::Vector2f& origin,
                   std::unique_ptr<ProbabilityGrid> grid)
    : local_pose_(common::Rigid3d::Translation(
          Eigen::Vector3d(origin.x(), origin.y(), 0.))),
      grid_(std::move(grid)) {
  CHECK(grid_ != nullptr);
}

bool Submap2D::InsertRangeData(
    const sensor::RangeData& range_data_in_local,
    const ProbabilityGridRangeDataInserter2D& inserter,
    const int max_side_in_cells) {
  CHECK(!insertion_finished_);
  ++num_range_data_;
  return inserter.Insert(range_data_in_local, max_side_in_cells, grid_.get());
}

void Submap2D::Finish() {
  CHECK(!insertion_finished_);
  grid_ = std::make_unique<ProbabilityGrid>(grid_->ComputeCroppedGrid());
  insertion_finished_ = true;
}

proto::Submap2D Submap2D::ToProto() const {
  proto::Submap2D result;
  *result.mutable_local_pose() = common::ToProto(local_pose_);
  result.set_num_range_data(num_range_data_);
  result.set_finished(insertion_finished_);
  *result.mutable_grid() = grid_->ToProto();
  return result;
}

absl::StatusOr<std::unique_ptr<Submap2D>> Submap2D::FromProto(
    const proto::Submap2D& proto) {
  const common::Rigid3d local_pose = common::ToRigid3(proto.local_pose());
  const Eigen::Vector3d& translation = local_pose.translation();
  if (!std::isfinite(translation.x()) || !std::isfinite(translation.y()) ||
      translation.z() != 0. ||
      !local_pose.rotation().isApprox(Eigen::Quaterniond::Identity())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "Submap2D.local_pose: expected a finite planar translation and the "
        "identity rotation, got ",
        common::ToString(local_pose)));
  }
  if (proto.num_range_data() < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("Submap2D.num_range_data: expected >= 0, got ",
                     proto.num_range_data()));
  }
  absl::StatusOr<ProbabilityGrid> grid =
      ProbabilityGrid::FromProto(proto.grid());
  if (!grid.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("Submap2D.grid: ", grid.status().message()));
  }
  auto submap = std::make_unique<Submap2D>(
      translation.head<2>().cast<float>(),
      std::make_unique<ProbabilityGrid>(*std::move(grid)));
  submap->local_pose_ = common::Rigid3d::Translation(
      Eigen::Vector3d(translation.x(), translation.y(), 0.));
  submap->num_range_data_ = proto.num_range_data();
  submap->insertion_finished_ = proto.finished();
  return submap;
}

absl::Status ValidateSubmapsOptions(const proto::SubmapsOptions& options) {
  if (options.num_range_data() < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("submaps.num_range_data: expected >= 1, got ",
                     options.num_range_data()));
  }
  if (!(options.resolution() > 0.) || !std::isfinite(options.resolution())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "submaps.resolution: expected a positive number of metres, got ",
        options.resolution()));
  }
  if (options.initial_size_in_cells() < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("submaps.initial_size_in_cells: expected >= 1, got ",
                     options.initial_size_in_cells()));
  }
  if (!std::isfinite(options.max_grid_side_length()) ||
      !(options.max_grid_side_length() >=
        options.initial_size_in_cells() * options.resolution())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "submaps.max_grid_side_length: expected a finite number of metres of "
        "at least initial_size_in_cells * resolution (",
        options.initial_size_in_cells() * options.resolution(), "), got ",
        options.max_grid_side_length()));
  }
  if (!std::isfinite(options.max_travel_distance()) ||
      !(options.max_travel_distance() >= 0.)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "submaps.max_travel_distance: expected a finite number of metres >= 0 "
        "(0: no bound), got ",
        options.max_travel_distance()));
  }
  const absl::Status inserter_status =
      ValidateRangeDataInserterOptions(options.range_data_inserter());
  if (!inserter_status.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("submaps.", inserter_status.message()));
  }
  return absl::OkStatus();
}

namespace {

const proto::SubmapsOptions& CheckedOptions(
    const proto::SubmapsOptions& options) {
  const absl::Status status = ValidateSubmapsOptions(options);
  CHECK(status.ok()) << status;
  return options;
}

}  // namespace

ActiveSubmaps2D::ActiveSubmaps2D(const proto::SubmapsOptions& options)
    : options_(CheckedOptions(options)),
      inserter_(options.range_data_inserter()),
      max_side_in_cells_(static_cast<int>(std::min<double>(
          std::floor(options.max_grid_side_length() / options.resolution()),
          std::numeric_limits<int>::max()))) {}

std::vector<std::shared_ptr<const Submap2D>> ActiveSubmaps2D::InsertRangeData(
    const sensor::RangeData& range_data_in_local) {
  if (start_afresh_) {
    for (const std::shared_ptr<Submap2D>& submap : submaps_) {
      if (!submap->insertion_finished()) submap->Finish();
    }
    submaps_.clear();
    start_afresh_ = false;
  }
  const Eigen::Vector2f origin = range_data_in_local.origin.head<2>();
  if (submaps_.empty() || NewestSubmapIsHalfFull()) {
    AddSubmap(origin);
  } else {
    travel_in_newest_submap_ += (origin - last_origin_).cast<double>().norm();
  }
  last_origin_ = origin;
  bool inserted_everywhere = true;
  for (const std::shared_ptr<Submap2D>& submap : submaps_) {
    inserted_everywhere &= submap->InsertRangeData(
        range_data_in_local, inserter_, max_side_in_cells_);
  }
  if (!inserted_everywhere) {
    ++num_range_data_beyond_max_side_;
    LOG_FIRST_N(WARNING, 10)
        << "Range data at (" << range_data_in_local.origin.x() << ", "
        << range_data_in_local.origin.y()
        << ") left out of a submap: its grid would grow beyond "
           "submaps.max_grid_side_length = "
        << options_.max_grid_side_length()
        << " m (the pose is far from where the submap started).";
  }
  // The older one has now been inserted into for as long as the newer one and
  // its own first half: it is full.
  if (submaps_.size() == 2 && NewestSubmapIsHalfFull()) {
    submaps_.front()->Finish();
  }
  return submaps();
}

std::vector<std::shared_ptr<const Submap2D>> ActiveSubmaps2D::submaps() const {
  return std::vector<std::shared_ptr<const Submap2D>>(submaps_.begin(),
                                                      submaps_.end());
}

bool ActiveSubmaps2D::NewestSubmapIsHalfFull() const {
  return submaps_.back()->num_range_data() >= options_.num_range_data() ||
         (options_.max_travel_distance() > 0. &&
          travel_in_newest_submap_ >= options_.max_travel_distance());
}

void ActiveSubmaps2D::AddSubmap(const Eigen::Vector2f& origin) {
  if (submaps_.size() >= 2) {
    // The oldest one is finished (when the newer one became half full).
    CHECK(submaps_.front()->insertion_finished());
    submaps_.erase(submaps_.begin());
  }
  travel_in_newest_submap_ = 0.;
  const int size = options_.initial_size_in_cells();
  const double resolution = options_.resolution();
  // Centred on the origin.
  const Eigen::Vector2d max =
      origin.cast<double>() + 0.5 * size * resolution * Eigen::Vector2d::Ones();
  submaps_.push_back(std::make_shared<Submap2D>(
      origin, std::make_unique<ProbabilityGrid>(
                  MapLimits(resolution, max, CellLimits{size, size}))));
}

}  // namespace mapping
}  // namespace thermal_slam
