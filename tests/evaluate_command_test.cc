// `thermal_slam evaluate relations|ate` and the older flag form on small
// hand-made files whose errors are known exactly.

#include <fstream>
#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/testing/run_program.h"

namespace thermal_slam {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::RunThermalSlam;

// The hand-made ground truth has a pose per second: let the ATE interpolate
// between them.
constexpr char kTruthSpacing[] = " --max_interpolation_gap_s=1.5";

struct Files {
  std::string estimate;
  std::string ground_truth;
  std::string relations;
};

// The estimate moves 1 m in x per second along a straight line; the truth
// moves 1.1 m per second; the relations claim steps of 1 m except one of
// 0.7 m. So the relations' translational errors are 0, 0 and 0.3 m (mean 0.1,
// squared mean 0.03), rotational errors 0.
Files WriteFiles(const std::string& name) {
  const std::string directory = testing::MakeTemporaryDirectory(name);
  Files files{directory + "/estimate.tum", directory + "/truth.tum",
              directory + "/truth.relations"};
  std::ofstream estimate(files.estimate);
  std::ofstream truth(files.ground_truth);
  for (int i = 0; i <= 3; ++i) {
    estimate << 100 + i << " " << i << " 0 0 0 0 0 1\n";
    truth << 100 + i << " " << 1.1 * i << " 0 0 0 0 0 1\n";
  }
  std::ofstream relations(files.relations);
  relations << "100 101 1 0 0 0 0 0\n"
            << "101 102 1 0 0 0 0 0\n"
            << "102 103 0.7 0 0 0 0 0\n";
  return files;
}

TEST(EvaluateCommandTest, RelationsSubcommandPrintsMeanAndStd) {
  const Files files = WriteFiles("evaluate_relations");
  const auto result =
      RunThermalSlam("evaluate relations --estimate=" + files.estimate +
                     " --relations=" + files.relations);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  // std of {0, 0, 0.3} = sqrt(0.02) = 0.1414; of {0, 0, 0.09} = 0.0424.
  EXPECT_THAT(result.output,
              AllOf(HasSubstr("relations |translation|"),
                    HasSubstr("n=3  mean 0.1000 +- 0.1414 m"),
                    HasSubstr("mean 0.0300 +- 0.0424 m^2"),
                    HasSubstr("mean 0.0000 +- 0.0000 deg"),
                    HasSubstr("relations without a matching pose: 0")));
}

TEST(EvaluateCommandTest, AteSubcommandAlignsRigidly) {
  const Files files = WriteFiles("evaluate_ate");
  const auto result =
      RunThermalSlam("evaluate ate --estimate=" + files.estimate +
                     " --ground_truth=" + files.ground_truth + kTruthSpacing);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  // Rigid alignment centres both: residuals x_i - 1.1 x_i about the mean,
  // i.e. 0.15, 0.05, 0.05, 0.15 (mean 0.1, std 0.05; squares mean 0.0125).
  EXPECT_THAT(result.output, AllOf(HasSubstr("ATE |translation|"),
                                   HasSubstr("n=4  mean 0.1000 +- 0.0500 m"),
                                   HasSubstr("ATE translation^2"),
                                   HasSubstr("mean 0.0125 +- 0.0100 m^2")));
}

TEST(EvaluateCommandTest, FlagFormStillWorks) {
  const Files files = WriteFiles("evaluate_flag_form");
  const auto result =
      RunThermalSlam("evaluate --trajectory=" + files.estimate +
                     " --relations=" + files.relations +
                     " --ground_truth=" + files.ground_truth + kTruthSpacing);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_THAT(result.output, AllOf(HasSubstr("mean 0.1000 +- 0.1414 m"),
                                   HasSubstr("mean 0.1000 +- 0.0500 m")));
}

TEST(EvaluateCommandTest, ClearErrors) {
  const Files files = WriteFiles("evaluate_errors");
  auto result =
      RunThermalSlam("evaluate relations --estimate=" + files.estimate);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr("--relations=FILE is required"));
  result = RunThermalSlam("evaluate ate --estimate=" + files.estimate);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr("--ground_truth=FILE is required"));
  result = RunThermalSlam("evaluate rpe --estimate=" + files.estimate);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr("unknown metric 'rpe'"));
  result = RunThermalSlam("evaluate relations --relations=" + files.relations);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output, HasSubstr("--estimate=FILE is required"));
  // A damaged relations file names the file and the line.
  std::ofstream(files.relations, std::ios::app) << "103 104 x 0 0 0 0 0\n";
  result = RunThermalSlam("evaluate relations --estimate=" + files.estimate +
                          " --relations=" + files.relations);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_THAT(result.output,
              AllOf(HasSubstr("truth.relations"),
                    HasSubstr("truth.relations:4: expected 8 numbers")));
}

}  // namespace
}  // namespace thermal_slam
