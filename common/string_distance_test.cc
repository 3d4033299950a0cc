#include "common/string_distance.h"

#include "gtest/gtest.h"

namespace thermal_slam {
namespace common {
namespace {

TEST(StringDistanceTest, EditDistance) {
  EXPECT_EQ(EditDistance("", ""), 0);
  EXPECT_EQ(EditDistance("abc", ""), 3);
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3);
  EXPECT_EQ(EditDistance("num_rangedata", "num_range_data"), 1);
}

TEST(StringDistanceTest, NearestOnlyWhenPlausible) {
  const std::vector<std::string> names = {"num_range_data", "resolution",
                                          "topic"};
  EXPECT_EQ(NearestString("num_rangedata", names), "num_range_data");
  EXPECT_EQ(NearestString("resolutoin", names), "resolution");
  EXPECT_EQ(NearestString("completely_different", names), "");
}

}  // namespace
}  // namespace common
}  // namespace thermal_slam
