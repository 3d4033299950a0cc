#include "io/ply_writer.h"

#include <filesystem>
#include <fstream>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace io {
namespace {

using ::testing::HasSubstr;

PlyVertices Example() {
  PlyVertices vertices;
  EXPECT_TRUE(vertices.AddFloatProperty("x", {1.f, -2.5f, 3.25f}).ok());
  EXPECT_TRUE(
      vertices.AddFloatProperty("temperature", {20.f, 21.5f, -3.f}).ok());
  EXPECT_TRUE(vertices.AddUcharProperty("red", {0, 128, 255}).ok());
  return vertices;
}

TEST(PlyWriterTest, HeaderAndLittleEndianBody) {
  const std::string bytes = SerializePly(Example(), "a comment");
  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment a comment\nelement vertex "
      "3\n"
      "property float x\nproperty float temperature\nproperty uchar red\n"
      "end_header\n";
  ASSERT_EQ(bytes.substr(0, header.size()), header);
  EXPECT_EQ(bytes.size(), header.size() + 3 * 9);
  // 1.0f is 00 00 80 3f little-endian.
  EXPECT_EQ(static_cast<unsigned char>(bytes[header.size() + 3]), 0x3f);
  EXPECT_EQ(static_cast<unsigned char>(bytes[header.size() + 8]), 0);
}

TEST(PlyWriterTest, EveryLineOfTheCommentIsACommentLine) {
  const std::string bytes = SerializePly(Example(), "first\nsecond\r\nthird");
  EXPECT_THAT(bytes, HasSubstr("format binary_little_endian 1.0\ncomment "
                               "first\ncomment second \ncomment third\n"
                               "element vertex 3\n"));
  const std::string path = ::testing::TempDir() + "/ply_comments.ply";
  ASSERT_TRUE(WritePly(path, Example(), "first\nsecond").ok());
  const absl::StatusOr<PlyVertices> read = ReadPly(path);
  ASSERT_TRUE(read.ok()) << read.status();
  EXPECT_EQ(read->num_vertices(), 3u);
}

TEST(PlyWriterTest, RoundTripsThroughAFile) {
  const std::string path = ::testing::TempDir() + "/ply_round_trip.ply";
  ASSERT_TRUE(WritePly(path, Example(), "").ok());
  const absl::StatusOr<PlyVertices> read = ReadPly(path);
  ASSERT_TRUE(read.ok()) << read.status();
  EXPECT_EQ(read->num_vertices(), 3u);
  EXPECT_THAT(*read->FloatProperty("temperature"),
              ::testing::ElementsAre(20.f, 21.5f, -3.f));
  EXPECT_THAT(*read->UcharProperty("red"), ::testing::ElementsAre(0, 128, 255));
  EXPECT_EQ(read->FloatProperty("red"), nullptr);
}

TEST(PlyWriterTest, RejectsBadColumns) {
  PlyVertices vertices;
  ASSERT_TRUE(vertices.AddFloatProperty("x", {1.f, 2.f}).ok());
  EXPECT_THAT(vertices.AddFloatProperty("y", {1.f}).message(),
              HasSubstr("has 1 values"));
  EXPECT_THAT(vertices.AddFloatProperty("x", {1.f, 2.f}).message(),
              HasSubstr("twice"));
  EXPECT_FALSE(vertices.AddUcharProperty("bad name", {1, 2}).ok());
}

TEST(PlyReaderTest, TruncatedAndForeignFilesAreClearErrors) {
  const std::string bytes = SerializePly(Example(), "");
  const auto truncated = ParsePly(bytes.substr(0, bytes.size() - 5), "t.ply");
  ASSERT_FALSE(truncated.ok());
  EXPECT_THAT(truncated.status().message(),
              AllOf(HasSubstr("t.ply"), HasSubstr("truncated"),
                    HasSubstr("need 27 bytes")));
  const auto ascii = ParsePly(
      "ply\nformat ascii 1.0\nelement vertex 0\nend_header\n", "a.ply");
  ASSERT_FALSE(ascii.ok());
  EXPECT_THAT(ascii.status().message(),
              AllOf(HasSubstr("a.ply: PLY header line 2"),
                    HasSubstr("binary_little_endian")));
  const auto type = ParsePly(
      "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty int "
      "x\nend_header\n",
      "i.ply");
  ASSERT_FALSE(type.ok());
  EXPECT_THAT(type.status().message(),
              AllOf(HasSubstr("line 4"), HasSubstr("'int'")));
  EXPECT_FALSE(ParsePly("not a ply", "n.ply").ok());
  EXPECT_EQ(ReadPly("/nonexistent/x.ply").status().code(),
            absl::StatusCode::kNotFound);
}

// Found by tests/fuzz/ply_fuzzer: 4.5e15 vertices without a property passed
// the size check (0 bytes) and the reader looped over them; a count whose size
// does not fit into 64 bits wrapped around the size check.
TEST(PlyReaderTest, HugeVertexCountsAreClearErrors) {
  const std::string header = "ply\nformat binary_little_endian 1.0\n";
  const auto no_property = ParsePly(
      header + "element vertex 4499999999999999\nend_header\n", "p.ply");
  ASSERT_FALSE(no_property.ok());
  EXPECT_THAT(no_property.status().message(),
              AllOf(HasSubstr("p.ply: PLY header line 4"),
                    HasSubstr("'element vertex 4499999999999999' has no "
                              "property")));
  // 2^62 vertices of 4 bytes: 2^64 bytes, 0 after a wrap-around.
  const auto wrapped = ParsePly(
      header +
          "element vertex 4611686018427387904\nproperty float x\nend_header\n",
      "w.ply");
  ASSERT_FALSE(wrapped.ok());
  EXPECT_THAT(wrapped.status().message(),
              AllOf(HasSubstr("w.ply: PLY data truncated"),
                    HasSubstr("need 18446744073709551616 bytes"),
                    HasSubstr("the file has 0")));
  // No vertices and no properties (what WritePly writes for an empty set).
  const auto empty =
      ParsePly(header + "element vertex 0\nend_header\n", "e.ply");
  ASSERT_TRUE(empty.ok()) << empty.status();
  EXPECT_EQ(empty->num_vertices(), 0u);
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
