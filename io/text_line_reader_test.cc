#include "io/text_line_reader.h"

#include <zlib.h>

#include <fstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace io {
namespace {

std::string TempPath(const std::string& name) {
  return absl::StrCat(::testing::TempDir(), "/text_line_reader_test_", name);
}

std::vector<std::string> ReadLines(const std::string& path, absl::Status* end) {
  auto reader = TextLineReader::Open(path);
  EXPECT_TRUE(reader.ok()) << reader.status();
  std::vector<std::string> lines;
  if (!reader.ok()) return lines;
  std::string line;
  while (true) {
    const absl::StatusOr<bool> got = (*reader)->ReadLine(&line);
    if (!got.ok()) {
      *end = got.status();
      return lines;
    }
    if (!*got) break;
    lines.push_back(line);
    EXPECT_EQ((*reader)->line_number(), static_cast<int64_t>(lines.size()));
  }
  EXPECT_EQ((*reader)->file_offset(), (*reader)->file_size());
  *end = absl::OkStatus();
  return lines;
}

TEST(TextLineReaderTest, PlainTextWithCrLfAndNoFinalNewline) {
  const std::string path = TempPath("plain.txt");
  std::ofstream(path, std::ios::binary) << "a b\r\n\nc\nlast";
  absl::Status end;
  const std::vector<std::string> lines = ReadLines(path, &end);
  EXPECT_TRUE(end.ok()) << end;
  EXPECT_EQ(lines, (std::vector<std::string>{"a b", "", "c", "last"}));
}

TEST(TextLineReaderTest, GzipAcrossManyBuffers) {
  const std::string path = TempPath("many.txt.gz");
  gzFile file = gzopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  std::string expected_last;
  for (int i = 0; i < 50000; ++i) {
    const std::string line =
        absl::StrCat("LINE ", i, " ", std::string(i % 97, 'x'));
    gzputs(file, (line + "\n").c_str());
    expected_last = line;
  }
  gzclose(file);
  absl::Status end;
  const std::vector<std::string> lines = ReadLines(path, &end);
  EXPECT_TRUE(end.ok()) << end;
  ASSERT_EQ(lines.size(), 50000u);
  EXPECT_EQ(lines[12345],
            absl::StrCat("LINE 12345 ", std::string(12345 % 97, 'x')));
  EXPECT_EQ(lines.back(), expected_last);
  auto reader = TextLineReader::Open(path);
  ASSERT_TRUE(reader.ok());
  EXPECT_TRUE((*reader)->compressed());
}

TEST(TextLineReaderTest, EmptyFileAndDirectoryAndMissingFile) {
  const std::string path = TempPath("empty.txt");
  std::ofstream(path, std::ios::binary) << "";
  absl::Status end;
  EXPECT_TRUE(ReadLines(path, &end).empty());
  EXPECT_TRUE(end.ok());
  EXPECT_EQ(TextLineReader::Open(::testing::TempDir()).status().code(),
            absl::StatusCode::kInvalidArgument);
  const auto missing = TextLineReader::Open(TempPath("missing.txt"));
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kNotFound);
  EXPECT_NE(std::string(missing.status().message()).find("missing.txt"),
            std::string::npos);
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
