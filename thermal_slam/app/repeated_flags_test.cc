#include "thermal_slam/app/repeated_flags.h"

#include "gtest/gtest.h"

namespace thermal_slam {
namespace app {
namespace {

TEST(RepeatedFlagsTest, TakesEveryOccurrenceInOrder) {
  std::vector<std::string> arguments = {"--input=a.bag", "--output_dir=out",
                                        "--input",       "b.bag",
                                        "--inputs=x",    "--input=c,d.bag"};
  EXPECT_EQ(TakeRepeatedFlag("input", &arguments),
            (std::vector<std::string>{"a.bag", "b.bag", "c,d.bag"}));
  EXPECT_EQ(arguments,
            (std::vector<std::string>{"--output_dir=out", "--inputs=x"}));
}

}  // namespace
}  // namespace app
}  // namespace thermal_slam
