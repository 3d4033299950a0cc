#include "scripts/configuration_doc/configuration_doc.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_split.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace configuration_doc {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

constexpr char kTestFile[] =
    "proto/testing/configuration_doc_test_options.proto";

const DescriptorSet& Descriptors() {
  static const DescriptorSet* set = [] {
    absl::StatusOr<DescriptorSet> loaded =
        LoadDescriptorSet(THERMAL_SLAM_CONFIGURATION_DOC_DESCRIPTOR_SET);
    EXPECT_TRUE(loaded.ok()) << loaded.status();
    return new DescriptorSet(std::move(loaded).value());
  }();
  return *set;
}

Spec TestSpec() {
  Spec spec;
  spec.preamble = "# Test\n";
  Root root;
  root.message = "thermal_slam.proto.testing.DocTestOptions";
  root.lua_variable = "options";
  root.description = "The test root.";
  root.defaults_code = R"lua(
    return {
      name = "placeholder",
      min_range = 0.1,
      max_range = 30.,
      uncommented = 3,
      mode = "ACCURATE",
      local_window = { linear = 0.1, angular = 0.5 },
      global_window = { linear = 7., angular = 0.5 },
      distances = { 0.5, 0.25 },
      aliases = { a = "b" },
    })lua";
  root.defaults_description = "Defaults: the test's Lua.";
  root.keys_without_default = {"name"};
  spec.roots.push_back(root);
  spec.option_files = {kTestFile};
  return spec;
}

std::string Generate(const Spec& spec) {
  const absl::StatusOr<std::string> text = GenerateConfigurationDoc(
      *Descriptors().pool, spec, common::ConfigurationFileResolver({}));
  EXPECT_TRUE(text.ok()) << text.status();
  return text.ok() ? *text : "";
}

TEST(ConfigurationDoc, FieldsHaveTypeDefaultAndComment) {
  const std::string text = Generate(TestSpec());
  EXPECT_THAT(text, HasSubstr("## DocTestOptions: options\n\nThe test root."));
  EXPECT_THAT(text,
              HasSubstr("### DocTestOptions\n\nIn `" + std::string(kTestFile) +
                        "`. Lua key: `options`.\n"));
  EXPECT_THAT(text, HasSubstr("| `name` | string | none: every file sets it | "
                              "The robot's name. |\n"));
  EXPECT_THAT(text, HasSubstr("| `min_range` | double | `0.1` | Beams outside "
                              "[min_range, max_range] are dropped. |\n"));
  EXPECT_THAT(text, HasSubstr("| `mode` | enum `DocTestOptions.Mode` | "
                              "`ACCURATE` |  |\n"));
  EXPECT_THAT(text, HasSubstr("| `local_window` | "
                              "[DocTestWindow](#doctestwindow) |  |  |\n"));
  EXPECT_THAT(text, HasSubstr("| `distances` | repeated double | "
                              "`{0.5, 0.25}` |  |\n"));
  EXPECT_THAT(text, HasSubstr("| `extra_windows` | repeated "
                              "[DocTestWindow](#doctestwindow) | `{}` |  |\n"));
  EXPECT_THAT(text, HasSubstr("| `aliases` | `map<string, string>` | "
                              "`{[\"a\"] = \"b\"}` |  |\n"));
  EXPECT_THAT(text, HasSubstr("| `maybe` | optional double | unset |  |\n"));
}

TEST(ConfigurationDoc, UncommentedFieldRightAfterACommentedOnePointsToIt) {
  const std::string text = Generate(TestSpec());
  EXPECT_THAT(
      text,
      HasSubstr("| `max_range` | double | `30` | "
                "No comment of its own; declared under `min_range`'s. |\n"));
  // After a blank line, and after a same-line comment: no group.
  EXPECT_THAT(text, HasSubstr("| `uncommented` | int32 | `3` |  |\n"));
  EXPECT_THAT(text, HasSubstr("| `angular` |"));
  EXPECT_THAT(text, HasSubstr("| radians |\n"));
}

TEST(ConfigurationDoc, MessageUnderSeveralKeysListsEachKeysDefault) {
  const std::string text = Generate(TestSpec());
  EXPECT_THAT(text, HasSubstr("### DocTestWindow\n\nA search window around a "
                              "guess.\n\nIn `" +
                              std::string(kTestFile) +
                              "`. Lua keys: `options.local_window`, "
                              "`options.global_window`, "
                              "`options.extra_windows[i]`, "
                              "`options.maybe_window`.\n"));
  EXPECT_THAT(text, HasSubstr("| `linear` | double | "
                              "`options.local_window`: `0.1`<br>"
                              "`options.global_window`: `7` | "
                              "Half width (m). |\n"));
}

TEST(ConfigurationDoc, EnumValuesPipesAndUnreachedMessages) {
  const std::string text = Generate(TestSpec());
  EXPECT_THAT(text,
              HasSubstr("`DocTestOptions.Mode`: How hard to try. One of:\n\n"
                        "- `FAST`: Quick and rough.\n"
                        "- `ACCURATE`\n"));
  EXPECT_THAT(text, HasSubstr("| `maybe_window` | optional "
                              "[DocTestWindow](#doctestwindow) | unset | "
                              "Pipes \\| are escaped. |\n"));
  EXPECT_THAT(text, HasSubstr("## Messages no root reaches"));
  EXPECT_THAT(text,
              HasSubstr("### DocTestUnused\n\nReached from no root.\n\n"
                        "In `" +
                        std::string(kTestFile) + "`. No root reaches it"));
}

TEST(ConfigurationDoc, WithoutDefaultsTheColumnIsEmpty) {
  Spec spec = TestSpec();
  spec.roots[0].defaults_code.clear();
  const std::string text = Generate(spec);
  EXPECT_THAT(text, HasSubstr("| `min_range` | double |  | Beams outside"));
  EXPECT_THAT(text, Not(HasSubstr("`0.1`")));
}

TEST(ConfigurationDoc, ErrorsNameTheFileOrRoot) {
  const absl::StatusOr<DescriptorSet> missing =
      LoadDescriptorSet("/nonexistent/descriptors.pb");
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(std::string(missing.status().message()),
              HasSubstr("/nonexistent/descriptors.pb: cannot open"));

  const std::filesystem::path garbage =
      std::filesystem::path(::testing::TempDir()) / "not_a_descriptor_set.pb";
  std::ofstream(garbage) << "not a descriptor set";
  const absl::StatusOr<DescriptorSet> bad = LoadDescriptorSet(garbage.string());
  ASSERT_FALSE(bad.ok());
  EXPECT_THAT(std::string(bad.status().message()),
              HasSubstr(garbage.string() + ": not a FileDescriptorSet"));

  Spec spec = TestSpec();
  spec.roots[0].message = "thermal_slam.proto.testing.NoSuchOptions";
  absl::StatusOr<std::string> text = GenerateConfigurationDoc(
      *Descriptors().pool, spec, common::ConfigurationFileResolver({}));
  ASSERT_FALSE(text.ok());
  EXPECT_THAT(std::string(text.status().message()),
              HasSubstr("NoSuchOptions: no such message"));

  spec = TestSpec();
  spec.roots[0].defaults_code = "return { min_rang = 1 }";
  text = GenerateConfigurationDoc(*Descriptors().pool, spec,
                                  common::ConfigurationFileResolver({}));
  ASSERT_FALSE(text.ok());
  EXPECT_THAT(std::string(text.status().message()),
              HasSubstr("defaults of thermal_slam.proto.testing."
                        "DocTestOptions"));
}

// The first line where 'a' and 'b' differ, 1-based, with both lines.
std::string FirstDifference(const std::string& a, const std::string& b) {
  const std::vector<std::string> a_lines = absl::StrSplit(a, '\n');
  const std::vector<std::string> b_lines = absl::StrSplit(b, '\n');
  for (size_t i = 0; i < std::max(a_lines.size(), b_lines.size()); ++i) {
    const std::string a_line = i < a_lines.size() ? a_lines[i] : "(end)";
    const std::string b_line = i < b_lines.size() ? b_lines[i] : "(end)";
    if (a_line != b_line) {
      return "line " + std::to_string(i + 1) + ":\n  committed: " + a_line +
             "\n  generated: " + b_line;
    }
  }
  return "none";
}

// docs/configuration.md is what the tool writes now: a .proto comment or a
// shipped default changed without it fails here.
TEST(ConfigurationDoc, CommittedFileIsCurrent) {
  const std::string source_dir = THERMAL_SLAM_SOURCE_DIR;
  const absl::StatusOr<std::string> text = GenerateConfigurationDoc(
      *Descriptors().pool, ThermalSlamSpec(Descriptors().files),
      common::ConfigurationFileResolver({source_dir + "/configuration_files"}));
  ASSERT_TRUE(text.ok()) << text.status();
  const std::filesystem::path generated =
      std::filesystem::path(::testing::TempDir()) / "configuration_doc_test";
  std::filesystem::create_directories(generated);
  const std::filesystem::path generated_file = generated / "configuration.md";
  std::ofstream(generated_file, std::ios::binary) << *text;

  const std::string committed_path = source_dir + "/docs/configuration.md";
  std::ifstream stream(committed_path, std::ios::binary);
  ASSERT_TRUE(stream) << committed_path << " is missing: run `"
                      << kRegenerateCommand << "` and commit it";
  std::stringstream committed;
  committed << stream.rdbuf();
  EXPECT_TRUE(committed.str() == *text)
      << "docs/configuration.md is stale: run `" << kRegenerateCommand
      << "` (Bazel: `" << kBazelRegenerateCommand
      << "`) in the repository's top folder and commit the file. "
      << "Generated now: " << generated_file.string() << "; first difference "
      << FirstDifference(committed.str(), *text);
}

}  // namespace
}  // namespace configuration_doc
}  // namespace thermal_slam
