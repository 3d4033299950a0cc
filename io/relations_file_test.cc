#include "io/relations_file.h"

#include <filesystem>
#include <fstream>

#include "common/testing/shared_data.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace io {
namespace {

TEST(RelationsFileTest, ReadsTheMitCsailRelations) {
  const std::string path =
      common::testing::SharedDataPath("mit-csail/mit-csail.relations");
  ASSERT_TRUE(common::testing::DataFileExists(path));
  const auto relations = ReadRelationsFile(path);
  ASSERT_TRUE(relations.ok()) << relations.status();
  EXPECT_EQ(relations->size(), 1172u);  // as the data README says
  for (const Relation& relation : *relations) {
    EXPECT_LT(relation.time1, relation.time2);
  }
}

TEST(RelationsFileTest, ParsesValuesAndNamesBadLines) {
  const std::string path =
      (std::filesystem::path(::testing::TempDir()) / "relations_test.txt")
          .string();
  std::ofstream(path)
      << "# comment\n10.5 11.25 1 2 0 0 0 0.5\n\n10 x 1 2 3 4 5 6\n";
  const auto relations = ReadRelationsFile(path);
  ASSERT_FALSE(relations.ok());
  EXPECT_THAT(std::string(relations.status().message()),
              ::testing::HasSubstr("relations_test.txt:4:"));
  std::ofstream(path) << "10.5 11.25 1 2 0 0 0 0.5\n";
  const auto good = ReadRelationsFile(path);
  ASSERT_TRUE(good.ok());
  ASSERT_EQ(good->size(), 1u);
  EXPECT_NEAR(common::ToSeconds((*good)[0].time2), 11.25, 1e-9);
  EXPECT_NEAR((*good)[0].relative_pose.yaw(), 0.5, 1e-12);
  EXPECT_NEAR((*good)[0].relative_pose.translation().y(), 2., 1e-12);
  EXPECT_FALSE(ReadRelationsFile("/nonexistent/relations").ok());
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
