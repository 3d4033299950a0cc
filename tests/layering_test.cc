// Dependencies flow one way (DESIGN.md): proto <- common <- sensor <- {mapping,
// io}
// <- thermal_slam. An include against that direction fails this test, even
// where it would compile.

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace {

TEST(LayeringTest, IncludesFollowTheDependencyOrder) {
  const std::map<std::string, std::set<std::string>> allowed = {
      {"common", {"common", "proto"}},
      {"sensor", {"sensor", "common", "proto"}},
      {"mapping", {"mapping", "sensor", "common", "proto"}},
      {"io", {"io", "sensor", "common", "proto"}},
      {"thermal_slam",
       {"thermal_slam", "mapping", "io", "sensor", "common", "proto"}},
  };
  const std::set<std::string> project_folders = {
      "proto", "common", "sensor", "mapping", "io", "thermal_slam", "tests"};
  const std::regex include_line(R"re(^\s*#\s*include\s+"([^"/]+)/)re");
  const std::filesystem::path root(THERMAL_SLAM_SOURCE_DIR);
  int files_checked = 0;
  for (const auto& [folder, may_include] : allowed) {
    for (const auto& entry :
         std::filesystem::recursive_directory_iterator(root / folder)) {
      const std::string extension = entry.path().extension().string();
      if (extension != ".h" && extension != ".cc") continue;
      ++files_checked;
      std::ifstream stream(entry.path());
      std::string line;
      int line_number = 0;
      while (std::getline(stream, line)) {
        ++line_number;
        std::smatch match;
        if (!std::regex_search(line, match, include_line)) continue;
        const std::string target = match[1];
        if (project_folders.count(target) == 0) continue;  // a library header
        EXPECT_TRUE(may_include.count(target) != 0)
            << entry.path().string() << ":" << line_number << " includes "
            << target << "/ against the dependency order";
      }
    }
  }
  EXPECT_GT(files_checked, 10);
}

}  // namespace
}  // namespace thermal_slam
