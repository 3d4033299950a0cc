#include "mapping/submap_2d.h"

#include <limits>
#include <vector>

#include "common/lua_configuration.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace mapping {
namespace {

proto::SubmapsOptions Options(int num_range_data) {
  proto::SubmapsOptions options;
  options.set_num_range_data(num_range_data);
  options.set_resolution(0.05);
  options.set_initial_size_in_cells(20);
  options.set_max_grid_side_length(50.);
  options.mutable_range_data_inserter()->set_hit_probability(0.55);
  options.mutable_range_data_inserter()->set_miss_probability(0.49);
  options.mutable_range_data_inserter()->set_insert_free_space(true);
  return options;
}

sensor::RangeData ScanAt(float x) {
  sensor::RangeData range_data;
  range_data.origin = Eigen::Vector3f(x, 0.f, 0.f);
  for (int i = 0; i < 36; ++i) {
    const float angle = i * 10.f * 3.14159265f / 180.f;
    range_data.returns.push_back(
        range_data.origin +
        2.f * Eigen::Vector3f(std::cos(angle), std::sin(angle), 0.f));
  }
  return range_data;
}

TEST(Submap2DTest, TwoActiveSubmapsLifeCycle) {
  constexpr int kNumRangeData = 3;
  ActiveSubmaps2D active_submaps(Options(kNumRangeData));
  EXPECT_TRUE(active_submaps.submaps().empty());
  std::vector<std::shared_ptr<const Submap2D>> all;
  for (int i = 0; i < 10; ++i) {
    const auto inserted = active_submaps.InsertRangeData(ScanAt(0.1f * i));
    ASSERT_FALSE(inserted.empty());
    if (all.empty() || all.back() != inserted.back()) {
      all.push_back(inserted.back());
      // A new submap starts at the scan's origin.
      EXPECT_NEAR(inserted.back()->local_pose().translation().x(), 0.1 * i,
                  1e-6);
      EXPECT_EQ(inserted.back()->local_pose().rotation().w(), 1.);
    }
    if (i < kNumRangeData) {
      EXPECT_EQ(inserted.size(), 1u);
    } else {
      EXPECT_EQ(inserted.size(), 2u);
    }
    // The oldest submap finishes with 2 * num_range_data scans, in the call
    // that inserts its last scan.
    EXPECT_EQ(inserted.front()->insertion_finished(),
              inserted.front()->num_range_data() == 2 * kNumRangeData);
  }
  // Scans 0..9: submaps start at 0, 3, 6, 9.
  ASSERT_EQ(all.size(), 4u);
  EXPECT_TRUE(all[0]->insertion_finished());
  EXPECT_EQ(all[0]->num_range_data(), 6);
  EXPECT_TRUE(all[1]->insertion_finished());
  EXPECT_FALSE(all[2]->insertion_finished());
  EXPECT_EQ(all[2]->num_range_data(), 4);
  EXPECT_EQ(all[3]->num_range_data(), 1);
  EXPECT_EQ(active_submaps.submaps().size(), 2u);
  EXPECT_EQ(active_submaps.submaps().front(), all[2]);
}

// With max_travel_distance, a submap is half full once its scans have come
// that far, however few they are: scans 1 m apart, 2.5 m, start a submap every
// 4 scans though num_range_data is 100.
TEST(Submap2DTest, TravelledDistanceBoundsASubmap) {
  proto::SubmapsOptions options = Options(/*num_range_data=*/100);
  options.set_max_travel_distance(2.5);
  ActiveSubmaps2D active_submaps(options);
  std::vector<std::shared_ptr<const Submap2D>> all;
  for (int i = 0; i < 10; ++i) {
    const auto inserted = active_submaps.InsertRangeData(ScanAt(1.f * i));
    if (all.empty() || all.back() != inserted.back()) {
      all.push_back(inserted.back());
    }
    // The oldest one finishes in the call that makes the newer one half full
    // (scans 7: 4..7 have come 3 m).
    EXPECT_EQ(inserted.front()->insertion_finished(), i == 7) << i;
  }
  ASSERT_EQ(all.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(all[k]->local_pose().translation().x(), 4. * k, 1e-6) << k;
  }
  EXPECT_EQ(all[0]->num_range_data(), 8);  // scans 0..7
  EXPECT_EQ(all[1]->num_range_data(), 6);  // 4..9
  EXPECT_EQ(all[2]->num_range_data(), 2);  // 8, 9
  // A robot standing still fills submaps by count as before.
  ActiveSubmaps2D standing(options);
  for (int i = 0; i < 150; ++i) standing.InsertRangeData(ScanAt(0.f));
  ASSERT_EQ(standing.submaps().size(), 2u);
  EXPECT_EQ(standing.submaps().front()->num_range_data(), 150);
  EXPECT_EQ(standing.submaps().back()->num_range_data(), 50);
}

// StartAfresh: the active submaps stay for matching until the next insertion,
// which finishes them without inserting and goes into one new submap.
TEST(Submap2DTest, StartAfreshFinishesTheActiveSubmapsAtTheNextInsertion) {
  ActiveSubmaps2D active_submaps(Options(/*num_range_data=*/3));
  for (int i = 0; i < 4; ++i) active_submaps.InsertRangeData(ScanAt(0.1f * i));
  const auto old_submaps = active_submaps.submaps();
  ASSERT_EQ(old_submaps.size(), 2u);
  active_submaps.StartAfresh();
  EXPECT_EQ(active_submaps.submaps(), old_submaps);
  const auto inserted = active_submaps.InsertRangeData(ScanAt(5.f));
  ASSERT_EQ(inserted.size(), 1u);
  EXPECT_EQ(inserted.front()->num_range_data(), 1);
  EXPECT_NEAR(inserted.front()->local_pose().translation().x(), 5., 1e-6);
  EXPECT_EQ(active_submaps.submaps(), inserted);
  for (const auto& submap : old_submaps) {
    EXPECT_TRUE(submap->insertion_finished());
  }
  EXPECT_EQ(old_submaps[0]->num_range_data(), 4);
  EXPECT_EQ(old_submaps[1]->num_range_data(), 1);
  // Then the usual life cycle again.
  active_submaps.InsertRangeData(ScanAt(5.1f));
  active_submaps.InsertRangeData(ScanAt(5.2f));
  EXPECT_EQ(active_submaps.InsertRangeData(ScanAt(5.3f)).size(), 2u);
}

TEST(Submap2DTest, RangeDataBeyondTheMaxSideIsCountedNotInserted) {
  // 50 m at 5 cm: grids of 20, 40, ..., 640 cells, not 1280.
  ActiveSubmaps2D active_submaps(Options(3));
  active_submaps.InsertRangeData(ScanAt(0.f));
  active_submaps.InsertRangeData(ScanAt(10.f));  // 20 -> 640 cells: fits
  EXPECT_EQ(active_submaps.num_range_data_beyond_max_side(), 0);
  const std::shared_ptr<const Submap2D> first =
      active_submaps.submaps().front();
  EXPECT_EQ(first->grid().limits().cell_limits().num_x_cells, 640);
  const std::vector<uint16_t> before =
      first->grid().correspondence_cost_cells();
  // 10 km off (a bad prior): the grid would need 2^19 cells a side.
  active_submaps.InsertRangeData(ScanAt(1e4f));
  EXPECT_EQ(active_submaps.num_range_data_beyond_max_side(), 1);
  EXPECT_EQ(first->grid().correspondence_cost_cells(), before);
  // It still counts: the second submap starts with the next scan, and the
  // first one finishes after 6.
  EXPECT_EQ(first->num_range_data(), 3);
  for (int i = 0; i < 3; ++i) active_submaps.InsertRangeData(ScanAt(10.f));
  EXPECT_TRUE(first->insertion_finished());
  EXPECT_EQ(active_submaps.num_range_data_beyond_max_side(), 1);
  // Far away again: the second submap (at 10 m) refuses, the third one starts
  // at the far scan's origin and maps there.
  active_submaps.InsertRangeData(ScanAt(1e4f));
  active_submaps.InsertRangeData(ScanAt(1e4f));
  EXPECT_EQ(active_submaps.num_range_data_beyond_max_side(), 3);
  const std::shared_ptr<const Submap2D> far = active_submaps.submaps().back();
  EXPECT_NEAR(far->local_pose().translation().x(), 1e4, 1e-3);
  EXPECT_EQ(far->num_range_data(), 2);
  EXPECT_GT(far->grid().GetProbability(far->grid().limits().GetCellIndex(
                Eigen::Vector2f(1e4f + 2.f, 0.f))),
            0.5f);
}

TEST(Submap2DTest, FinishedSubmapIsCroppedAndKeepsItsCells) {
  ActiveSubmaps2D active_submaps(Options(1));
  active_submaps.InsertRangeData(ScanAt(0.f));
  const auto unfinished = active_submaps.submaps().front();
  const float before = unfinished->grid().GetProbability(
      unfinished->grid().limits().GetCellIndex(Eigen::Vector2f(2.f, 0.f)));
  const auto inserted = active_submaps.InsertRangeData(ScanAt(0.f));
  const Submap2D& finished = *inserted.front();
  ASSERT_TRUE(finished.insertion_finished());
  // The ring of radius 2 m at 5 cm: about 81 x 81 cells.
  const CellLimits& limits = finished.grid().limits().cell_limits();
  EXPECT_LE(limits.num_x_cells, 82);
  EXPECT_GE(limits.num_x_cells, 80);
  const float after = finished.grid().GetProbability(
      finished.grid().limits().GetCellIndex(Eigen::Vector2f(2.f, 0.f)));
  EXPECT_GT(after, before);  // two hits now
}

TEST(Submap2DTest, ProtoRoundTrip) {
  ActiveSubmaps2D active_submaps(Options(2));
  for (int i = 0; i < 4; ++i) active_submaps.InsertRangeData(ScanAt(0.2f));
  const auto submaps = active_submaps.submaps();
  for (const auto& submap : submaps) {
    const absl::StatusOr<std::unique_ptr<Submap2D>> restored =
        Submap2D::FromProto(submap->ToProto());
    ASSERT_TRUE(restored.ok()) << restored.status();
    EXPECT_EQ((*restored)->num_range_data(), submap->num_range_data());
    EXPECT_EQ((*restored)->insertion_finished(), submap->insertion_finished());
    EXPECT_EQ((*restored)->local_pose().translation(),
              submap->local_pose().translation());
    EXPECT_EQ((*restored)->grid().correspondence_cost_cells(),
              submap->grid().correspondence_cost_cells());
  }
  proto::Submap2D bad = submaps.front()->ToProto();
  bad.mutable_grid()->mutable_cells()->RemoveLast();
  const auto result = Submap2D::FromProto(bad);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.status().message().find("Submap2D.grid"), std::string::npos);
  bad = submaps.front()->ToProto();
  bad.mutable_local_pose()->mutable_rotation()->set_z(0.5);
  bad.mutable_local_pose()->mutable_rotation()->set_w(0.8);
  EXPECT_FALSE(Submap2D::FromProto(bad).ok());
}

TEST(Submap2DTest, ValidatesOptions) {
  EXPECT_TRUE(ValidateSubmapsOptions(Options(3)).ok());
  proto::SubmapsOptions options = Options(0);
  EXPECT_NE(ValidateSubmapsOptions(options).message().find("num_range_data"),
            std::string::npos);
  options = Options(3);
  options.mutable_range_data_inserter()->set_hit_probability(1.5);
  EXPECT_NE(ValidateSubmapsOptions(options).message().find(
                "submaps.range_data_inserter.hit_probability"),
            std::string::npos);
  for (const double side : {0.5, std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::quiet_NaN()}) {
    options = Options(3);
    options.set_max_grid_side_length(side);  // the initial grid is 1 m
    EXPECT_NE(ValidateSubmapsOptions(options).message().find(
                  "submaps.max_grid_side_length"),
              std::string::npos)
        << side;
  }
  for (const double distance : {-1., std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN()}) {
    options = Options(3);
    options.set_max_travel_distance(distance);
    EXPECT_NE(ValidateSubmapsOptions(options).message().find(
                  "submaps.max_travel_distance"),
              std::string::npos)
        << distance;
  }
}

TEST(Submap2DTest, ShippedDefaultsLoadAndAreValid) {
  const common::ConfigurationFileResolver resolver(
      {std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files"});
  proto::SubmapsOptions options;
  const absl::Status status = common::LoadLuaConfigurationFromString(
      resolver, "include \"mapping_2d.lua\"\nreturn SUBMAPS_2D", "test.lua",
      &options);
  ASSERT_TRUE(status.ok()) << status;
  EXPECT_TRUE(ValidateSubmapsOptions(options).ok());
}

}  // namespace
}  // namespace mapping
}  // namespace thermal_slam
