#include "common/lua_configuration.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "gmock/gmock.h"
#include "google/protobuf/util/message_differencer.h"
#include "gtest/gtest.h"
#include "proto/testing/lua_test_options.pb.h"

namespace thermal_slam {
namespace common {
namespace {

using proto::testing::LuaTestOptions;
using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr char kComplete[] = R"(
options = {
  num_range_data = 90,
  big_count = 2^40,
  small_unsigned = 7,
  big_unsigned = 123456789012,
  resolution = 0.05,
  weight = 2.5,
  enabled = true,
  topic = "/scan",
  mode = "ACCURATE",
  inner = { value = 1.5, name = "a \"quoted\"\nname" },
  values = { 1., 2, -3.25 },
  inners = { { value = 1., name = "x" }, { value = 2., name = "y" } },
  names = {},
  topic_remapping = { ["/scan"] = "laser", imu = "/imu/data" },
  blob = "bytes",
}
return options
)";

class LuaConfigurationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ =
        std::filesystem::path(::testing::TempDir()) /
        ("lua_configuration_test_" +
         std::string(
             ::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(directory_);
  }

  void Write(const std::string& name, const std::string& code) {
    std::ofstream(directory_ / name) << code;
  }

  absl::Status Load(const std::string& code, LuaTestOptions* options) {
    return LoadLuaConfigurationFromString(Resolver(), code, "test.lua",
                                          options);
  }

  ConfigurationFileResolver Resolver() const {
    return ConfigurationFileResolver({directory_.string()});
  }

  std::filesystem::path directory_;
};

TEST_F(LuaConfigurationTest, LoadsEveryFieldKind) {
  LuaTestOptions options;
  ASSERT_TRUE(Load(kComplete, &options).ok()) << Load(kComplete, &options);
  EXPECT_EQ(options.num_range_data(), 90);
  EXPECT_EQ(options.big_count(), int64_t{1} << 40);
  EXPECT_EQ(options.small_unsigned(), 7u);
  EXPECT_EQ(options.big_unsigned(), 123456789012u);
  EXPECT_DOUBLE_EQ(options.resolution(), 0.05);
  EXPECT_FLOAT_EQ(options.weight(), 2.5f);
  EXPECT_TRUE(options.enabled());
  EXPECT_EQ(options.topic(), "/scan");
  EXPECT_EQ(options.mode(), LuaTestOptions::ACCURATE);
  EXPECT_EQ(options.inner().name(), "a \"quoted\"\nname");
  ASSERT_EQ(options.values_size(), 3);
  EXPECT_DOUBLE_EQ(options.values(2), -3.25);
  ASSERT_EQ(options.inners_size(), 2);
  EXPECT_EQ(options.inners(1).name(), "y");
  EXPECT_EQ(options.topic_remapping().at("/scan"), "laser");
  EXPECT_EQ(options.topic_remapping().at("imu"), "/imu/data");
  EXPECT_FALSE(options.has_maybe());
  EXPECT_FALSE(options.has_maybe_inner());
  EXPECT_EQ(options.blob(), "bytes");
}

TEST_F(LuaConfigurationTest, UnknownKeySuggestsNearest) {
  LuaTestOptions options;
  const std::string code = std::string(kComplete).replace(
      std::string(kComplete).find("return options"), 14,
      "options.num_rangedata = 3\nreturn options");
  const absl::Status status = Load(code, &options);
  ASSERT_FALSE(status.ok());
  EXPECT_THAT(
      std::string(status.message()),
      AllOf(HasSubstr("test.lua"), HasSubstr("unknown key 'num_rangedata'"),
            HasSubstr("did you mean 'num_range_data'")));
}

TEST_F(LuaConfigurationTest, UnknownNestedKeyNamesFullPath) {
  LuaTestOptions options;
  const std::string code = std::string(kComplete).replace(
      std::string(kComplete).find("return options"), 14,
      "options.inner.nmae = 'x'\nreturn options");
  const absl::Status status = Load(code, &options);
  EXPECT_THAT(
      std::string(status.message()),
      AllOf(HasSubstr("'inner.nmae'"), HasSubstr("did you mean 'inner.name'")));
}

TEST_F(LuaConfigurationTest, WrongTypeNamesKeyAndBothTypes) {
  LuaTestOptions options;
  const std::string code = std::string(kComplete).replace(
      std::string(kComplete).find("resolution = 0.05"), 17,
      "resolution = \"0.05\"");
  const absl::Status status = Load(code, &options);
  EXPECT_THAT(std::string(status.message()),
              AllOf(HasSubstr("'resolution'"), HasSubstr("a number (double)"),
                    HasSubstr("a string")));
}

TEST_F(LuaConfigurationTest, NonIntegralIntegerIsRejected) {
  LuaTestOptions options;
  const std::string code = std::string(kComplete).replace(
      std::string(kComplete).find("num_range_data = 90"), 19,
      "num_range_data = 9.5");
  EXPECT_THAT(
      std::string(Load(code, &options).message()),
      AllOf(HasSubstr("'num_range_data'"), HasSubstr("an integer (int32)")));
}

TEST_F(LuaConfigurationTest, OutOfRangeIntegerIsRejected) {
  LuaTestOptions options;
  const std::string code = std::string(kComplete).replace(
      std::string(kComplete).find("small_unsigned = 7"), 18,
      "small_unsigned = -1");
  EXPECT_THAT(std::string(Load(code, &options).message()),
              HasSubstr("'small_unsigned' expects an integer (uint32) in [0,"));
}

TEST_F(LuaConfigurationTest, MissingKeyIsAnError) {
  LuaTestOptions options;
  const std::string code = std::string(kComplete).replace(
      std::string(kComplete).find("enabled = true,"), 15, "");
  EXPECT_THAT(
      std::string(Load(code, &options).message()),
      AllOf(HasSubstr("missing key 'enabled'"), HasSubstr("a boolean")));
}

TEST_F(LuaConfigurationTest, MissingNestedKeyNamesPath) {
  LuaTestOptions options;
  const std::string code = std::string(kComplete).replace(
      std::string(kComplete).find("value = 1.5, "), 13, "");
  EXPECT_THAT(std::string(Load(code, &options).message()),
              HasSubstr("missing key 'inner.value'"));
}

TEST_F(LuaConfigurationTest, BadEnumNameSuggests) {
  LuaTestOptions options;
  const std::string code = std::string(kComplete).replace(
      std::string(kComplete).find("\"ACCURATE\""), 10, "\"ACURATE\"");
  EXPECT_THAT(
      std::string(Load(code, &options).message()),
      AllOf(HasSubstr("'mode'"), HasSubstr("did you mean \"ACCURATE\"")));
}

TEST_F(LuaConfigurationTest, ListWithHolesOrKeysIsRejected) {
  LuaTestOptions options;
  const std::string code = std::string(kComplete).replace(
      std::string(kComplete).find("values = { 1., 2, -3.25 }"), 25,
      "values = { a = 1. }");
  EXPECT_THAT(std::string(Load(code, &options).message()),
              HasSubstr("'values' expects a list"));
}

TEST_F(LuaConfigurationTest, ElementOfListNamesIndex) {
  LuaTestOptions options;
  const std::string code = std::string(kComplete).replace(
      std::string(kComplete).find("values = { 1., 2, -3.25 }"), 25,
      "values = { 1., 'two' }");
  EXPECT_THAT(std::string(Load(code, &options).message()),
              HasSubstr("'values[2]'"));
}

TEST_F(LuaConfigurationTest, MissingReturnIsExplained) {
  LuaTestOptions options;
  EXPECT_THAT(std::string(Load("options = {}", &options).message()),
              HasSubstr("must end with `return options`"));
}

TEST_F(LuaConfigurationTest, SyntaxErrorNamesFileAndLine) {
  LuaTestOptions options;
  EXPECT_THAT(std::string(Load("options = {\n  x = = 1 }", &options).message()),
              HasSubstr("test.lua:2:"));
}

TEST_F(LuaConfigurationTest, IncludeRunsOnceAndResolvesInSearchPaths) {
  Write("defaults.lua",
        "COUNT = (COUNT or 0) + 1\nDEFAULTS = { value = 4., name = 'd' }");
  Write("robot.lua",
        std::string("include 'defaults.lua'\ninclude 'defaults.lua'\n") +
            kComplete);
  LuaTestOptions options;
  ASSERT_TRUE(LoadLuaConfiguration(Resolver(), "robot.lua", &options).ok());
  const std::string code =
      std::string("include 'defaults.lua'\ninclude 'defaults.lua'\n") +
      kComplete;
  const std::string with_check = std::string(code).replace(
      code.find("return options"), 14,
      "assert(COUNT == 1)\noptions.inner = DEFAULTS\nreturn options");
  ASSERT_TRUE(Load(with_check, &options).ok()) << Load(with_check, &options);
  EXPECT_EQ(options.inner().name(), "d");
}

TEST_F(LuaConfigurationTest, IncludeOfMissingFileNamesFileAndPathsTried) {
  LuaTestOptions options;
  const absl::Status status =
      Load("include 'nowhere.lua'\nreturn {}", &options);
  EXPECT_THAT(std::string(status.message()),
              AllOf(HasSubstr("nowhere.lua"), HasSubstr("tried: "),
                    HasSubstr(directory_.string())));
}

// A failed include is a Lua error the configuration may catch. Each one leaked
// the lookup's strings and status (the error longjmped past their destructors;
// found by tests/fuzz/lua_configuration_fuzzer, seen with AddressSanitizer):
// many caught in a row leave a working load and keep the include's position.
TEST_F(LuaConfigurationTest, FailedIncludeIsACatchableErrorWithItsPosition) {
  Write("broken.lua", "x = = 1");
  LuaTestOptions options;
  const std::string code =
      std::string(
          "for i = 1, 1000 do\n"
          "  assert(not pcall(function() include 'nowhere.lua' end))\n"
          "end\n"
          "assert(not pcall(function() include 'broken.lua' end))\n"
          "local ok, message = pcall(function() include 'nowhere.lua' end)\n"
          "assert(message:find('test.lua:5: include \"nowhere.lua\": ', 1,\n"
          "                    true), message)\n") +
      kComplete;
  const absl::Status status = Load(code, &options);
  EXPECT_TRUE(status.ok()) << status;
}

// Every way an include can fail: the error unwinds through `include` (a
// longjmp), which must leave no C++ object behind (scripts/sanitize.sh's leak
// check found the message and status of a missing file leaked).
TEST_F(LuaConfigurationTest, FailingIncludesNameTheFile) {
  Write("bad_syntax.lua", "x = = 1");
  Write("raises.lua", "error('raised in raises.lua')");
  Write("includes_missing.lua", "include 'nowhere.lua'");
  const std::pair<std::string, std::string> cases[] = {
      {"nowhere.lua", "include \"nowhere.lua\""},
      {"bad_syntax.lua", "bad_syntax.lua:1:"},
      {"raises.lua", "raised in raises.lua"},
      {"includes_missing.lua",
       "includes_missing.lua:1: include \"nowhere.lua\""},
  };
  for (const auto& [file, expected] : cases) {
    LuaTestOptions options;
    const absl::Status status =
        Load("include '" + file + "'\nreturn {}", &options);
    EXPECT_THAT(std::string(status.message()), HasSubstr(expected)) << file;
  }
}

TEST_F(LuaConfigurationTest, UserDirectoryComesFirst) {
  const std::filesystem::path second = directory_ / "second";
  std::filesystem::create_directories(second);
  Write("x.lua", "return 1");
  std::ofstream(second / "x.lua") << "return 2";
  std::ofstream(second / "only_second.lua") << "return 3";
  const ConfigurationFileResolver resolver(
      {directory_.string(), second.string()});
  EXPECT_EQ(*resolver.Resolve("x.lua"), (directory_ / "x.lua").string());
  EXPECT_EQ(*resolver.Resolve("only_second.lua"),
            (second / "only_second.lua").string());
  EXPECT_FALSE(resolver.Resolve("none.lua").ok());
}

TEST_F(LuaConfigurationTest, PrintedLuaLoadsBackToEqualMessage) {
  LuaTestOptions options;
  ASSERT_TRUE(Load(kComplete, &options).ok());
  options.set_maybe(1e-300);
  options.mutable_maybe_inner()->set_value(0.1);
  options.add_values(std::numeric_limits<double>::infinity());
  const std::string lua = ToLuaConfiguration(options);
  LuaTestOptions reloaded;
  ASSERT_TRUE(Load(lua, &reloaded).ok()) << Load(lua, &reloaded) << "\n" << lua;
  EXPECT_TRUE(
      google::protobuf::util::MessageDifferencer::Equals(options, reloaded))
      << lua;
}

}  // namespace
}  // namespace common
}  // namespace thermal_slam
