#include "common/options_checks.h"

#include <limits>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace common {
namespace {

TEST(OptionsChecksTest, CheckFiniteNamesTheFirstBadField) {
  EXPECT_TRUE(CheckFinite("g.", {{"a", 0.}, {"b", 1.}}, false).ok());
  const absl::Status zero = CheckFinite("g.", {{"a", 1.}, {"b", 0.}}, true);
  EXPECT_EQ(zero.message(), "g.b: expected a finite number > 0, got 0");
  const absl::Status infinite = CheckFinite(
      "g.", {{"a", std::numeric_limits<double>::infinity()}}, false);
  EXPECT_EQ(infinite.message(), "g.a: expected a finite number >= 0, got inf");
}

TEST(OptionsChecksTest, CheckAtLeastAndCheckRatio) {
  EXPECT_TRUE(CheckAtLeast("n", 3, 3).ok());
  EXPECT_EQ(CheckAtLeast("n", 2, 3).message(),
            "n: expected an integer >= 3, got 2");
  EXPECT_TRUE(CheckRatio("r", 1.).ok());
  EXPECT_EQ(CheckRatio("r", 1.5).message(),
            "r: expected a number in [0, 1], got 1.5");
}

TEST(OptionsChecksTest, FirstErrorAndPrefixed) {
  const absl::Status first =
      FirstError({absl::OkStatus(), absl::InvalidArgumentError("x: bad"),
                  absl::InvalidArgumentError("y: bad")});
  EXPECT_EQ(first.message(), "x: bad");
  EXPECT_EQ(Prefixed("p.", first).message(), "p.x: bad");
  EXPECT_EQ(Prefixed("p.", first).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_TRUE(Prefixed("p.", absl::OkStatus()).ok());
}

}  // namespace
}  // namespace common
}  // namespace thermal_slam
