#include "common/colour_map.h"

#include <cmath>
#include <limits>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace common {
namespace {

using Rgb = std::array<uint8_t, 3>;

TEST(ColourMapTest, EndsAndStopsAreTheStopsColours) {
  EXPECT_EQ(ColourOf(10., 10., 40.), (Rgb{35, 23, 110}));
  EXPECT_EQ(ColourOf(40., 10., 40.), (Rgb{170, 20, 30}));
  // 0.6 of the way: the yellow-green stop.
  EXPECT_EQ(ColourOf(28., 10., 40.), (Rgb{180, 214, 70}));
}

TEST(ColourMapTest, InterpolatesBetweenStops) {
  // 0.4 of the way from the stop at 0.2 to the one at 0.4.
  EXPECT_EQ(ColourOf(0.28, 0., 1.), (Rgb{33, 128, 167}));
}

TEST(ColourMapTest, ClampsAndHandlesBadInput) {
  EXPECT_EQ(ColourOf(-5., 10., 40.), ColourOf(10., 10., 40.));
  EXPECT_EQ(ColourOf(100., 10., 40.), ColourOf(40., 10., 40.));
  EXPECT_EQ(ColourOf(std::numeric_limits<double>::quiet_NaN(), 10., 40.),
            ColourOf(10., 10., 40.));
  // A scale that is not increasing: the middle colour.
  EXPECT_EQ(ColourOf(3., 5., 5.), ColourOf(0.5, 0., 1.));
}

}  // namespace
}  // namespace common
}  // namespace thermal_slam
