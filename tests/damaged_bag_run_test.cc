// `thermal_slam run` on a simulated corridor bag with one chunk in its middle
// flipped: every message outside that chunk is read (the source's table
// against the intact run's), the summary lists the damaged part, the outputs
// are written and the exit code says the input was damaged.

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

#include "absl/strings/str_cat.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/rosbag_file.h"
#include "io/testing/chunked_test_bag.h"
#include "tests/testing/run_program.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// Topic -> messages delivered plus rejected, from the source's table.
std::map<std::string, int64_t> TopicCounts(const std::string& output) {
  std::map<std::string, int64_t> counts;
  const std::regex line(R"((/\S+)\s+(\d+) messages, (\d+) rejected)");
  for (auto it = std::sregex_iterator(output.begin(), output.end(), line);
       it != std::sregex_iterator(); ++it) {
    counts[(*it)[1]] = std::stoll((*it)[2]) + std::stoll((*it)[3]);
  }
  return counts;
}

testing::ProgramResult RunOn(const std::string& config, const std::string& bag,
                             const std::string& out) {
  return testing::RunThermalSlam(
      "run --progress=false --configuration_directory=" + config +
      " --configuration_basename=robot.lua --input=" + bag +
      " --output_dir=" + out);
}

TEST(DamagedBagRunTest, OnlyTheFlippedChunkIsLost) {
  const std::string dir = testing::MakeTemporaryDirectory("damaged_bag");
  testing::ProgramResult result = testing::RunThermalSlam(
      "simulate --scenario=corridor --seed=2 --duration_s=20 --output_dir=" +
      dir);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const std::string intact = dir + "/corridor.bag";
  std::ofstream(dir + "/robot.lua") << "include \"sim_robot.lua\"\n"
                                    << "options.thermal.enabled = false\n"
                                    << "return options\n";
  const testing::ProgramResult clean = RunOn(dir, intact, dir + "/clean");
  ASSERT_EQ(clean.exit_code, 0) << clean.output;
  EXPECT_THAT(clean.output, Not(HasSubstr("damaged input")));

  absl::StatusOr<io::BagFileScan> scan = io::ScanBagFile(intact);
  ASSERT_TRUE(scan.ok()) << scan.status();
  ASSERT_GE(scan->chunks.size(), 5u);
  const io::BagChunk& chunk = scan->chunks[scan->chunks.size() / 2];
  std::map<std::string, int64_t> lost;
  for (const io::BagMessageRecord& message : chunk.messages) {
    ++lost[scan->connections.at(message.connection).topic];
  }
  std::string bytes = io::testing::ReadWholeFile(intact);
  io::testing::FlipChunkData(&bytes, chunk.data_position,
                             chunk.compressed_size);
  const std::string damaged = dir + "/damaged.bag";
  io::testing::WriteWholeFile(damaged, bytes);

  result = RunOn(dir, damaged, dir + "/out");
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_THAT(result.output,
              HasSubstr(absl::StrCat(
                  "damaged input: 1 part skipped, ",
                  chunk.data_position + chunk.compressed_size - chunk.position,
                  " bytes, ", chunk.messages.size(), " messages lost:\n  ",
                  damaged, ": byte ", chunk.position)))
      << result.output;
  EXPECT_THAT(result.output, HasSubstr("run: input ended with an error"));
  for (const char* name :
       {"state.pbstream", "trajectory.tum", "map.png", "map.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/out/" + name)) << name;
  }
  const std::map<std::string, int64_t> before = TopicCounts(clean.output);
  const std::map<std::string, int64_t> after = TopicCounts(result.output);
  ASSERT_FALSE(before.empty()) << clean.output;
  ASSERT_EQ(after.size(), before.size()) << result.output;
  for (const auto& [topic, count] : before) {
    EXPECT_EQ(after.at(topic), count - lost[topic]) << topic;
  }
}

}  // namespace
}  // namespace thermal_slam
