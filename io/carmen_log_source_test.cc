#include "io/carmen_log_source.h"

#include <zlib.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "common/lua_configuration.h"
#include "common/math.h"
#include "common/testing/shared_data.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace io {
namespace {

using common::testing::DataFileExists;

const std::string kData = common::testing::SharedDataPath("");
const std::string kMitCsail = kData + "mit-csail/mit-csail.clf";
const std::string kRadish = kData + "radish-corrected/";

proto::ThermalSlamOptions MakeOptions(const std::string& laser_topic,
                                      const std::string& odometry_topic,
                                      const bool order_by_line = true) {
  proto::ThermalSlamOptions options;
  options.mutable_sensors()->mutable_laser()->set_topic(laser_topic);
  options.mutable_sensors()->mutable_laser()->set_min_range(0.);
  options.mutable_sensors()->mutable_laser()->set_max_range(80.);
  options.mutable_sensors()->mutable_odometry()->set_topic(odometry_topic);
  options.mutable_source()->set_type("carmen");
  proto::CarmenSourceOptions* carmen =
      options.mutable_source()->mutable_carmen();
  carmen->set_laser_message("FLASER");
  carmen->set_order_by_line(order_by_line);
  carmen->set_stamp_step_seconds(0.001);
  carmen->set_max_stamp_jump_seconds(60.);
  return options;
}

struct ReadResult {
  std::vector<sensor::SensorMessage> messages;
  absl::Status end;  // OK at a clean end of the input
};

ReadResult ReadAll(sensor::SensorSource* source) {
  ReadResult result;
  double last_progress = 0.;
  while (true) {
    absl::StatusOr<std::optional<sensor::SensorMessage>> next = source->Next();
    EXPECT_GE(source->Progress(), last_progress);
    last_progress = source->Progress();
    if (!next.ok()) {
      result.end = next.status();
      // The error stays.
      EXPECT_EQ(source->Next().status(), next.status());
      return result;
    }
    if (!next->has_value()) return result;
    result.messages.push_back(std::move(**next));
  }
}

std::unique_ptr<CarmenLogSource> MakeSource(
    const proto::ThermalSlamOptions& options,
    const std::vector<std::string>& paths) {
  absl::StatusOr<std::unique_ptr<CarmenLogSource>> source =
      CarmenLogSource::Create(options, paths);
  EXPECT_TRUE(source.ok()) << source.status();
  return source.ok() ? std::move(*source) : nullptr;
}

// Counts computed without our parser, by the shell.
int64_t ShellCount(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  EXPECT_NE(pipe, nullptr) << command;
  if (pipe == nullptr) return -1;
  char buffer[64] = {0};
  const bool got = std::fgets(buffer, sizeof(buffer), pipe) != nullptr;
  pclose(pipe);
  EXPECT_TRUE(got) << command;
  return got ? std::stoll(buffer) : -1;
}

int64_t CountLines(const std::string& path, const std::string& prefix) {
  return ShellCount(
      absl::StrCat("zcat -f '", path, "' | grep -c '^", prefix, "'"));
}

std::vector<std::string> AllLogs() {
  std::vector<std::string> logs = {kMitCsail};
  std::vector<std::string> radish;
  std::error_code error;  // a missing folder gives no logs
  for (const auto& entry :
       std::filesystem::directory_iterator(kRadish, error)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 7 && name.substr(name.size() - 7) == ".log.gz") {
      radish.push_back(entry.path().string());
    }
  }
  std::sort(radish.begin(), radish.end());
  logs.insert(logs.end(), radish.begin(), radish.end());
  return logs;
}

std::string TempPath(const std::string& name) {
  return absl::StrCat(::testing::TempDir(), "/carmen_log_source_test_", name);
}

std::string WriteFile(const std::string& name, const std::string& contents) {
  const std::string path = TempPath(name);
  std::ofstream(path, std::ios::binary) << contents;
  return path;
}

// Checks every sensor's stamps strictly increase.
void ExpectStrictlyIncreasingPerSensor(const ReadResult& result) {
  std::map<std::string, common::Time> last;
  int64_t violations = 0;
  for (const sensor::SensorMessage& message : result.messages) {
    const common::Time time = sensor::GetTime(message);
    auto it = last.find(message.sensor_id);
    if (it != last.end() && time <= it->second) ++violations;
    last[message.sensor_id] = time;
  }
  EXPECT_EQ(violations, 0);
}

TEST(CarmenLogSourceTest, EveryLogParsesWithTheCountsOfTheShell) {
  ASSERT_TRUE(DataFileExists(kMitCsail));
  ASSERT_TRUE(DataFileExists(kRadish));
  ASSERT_EQ(AllLogs().size(), 14u);
  double total_seconds = 0.;
  double total_cpu_seconds = 0.;
  int64_t total_bytes = 0;
  for (const std::string& path : AllLogs()) {
    SCOPED_TRACE(path);
    const int64_t flaser = CountLines(path, "FLASER ");
    const int64_t odom = CountLines(path, "ODOM ");
    const int64_t comments = CountLines(path, "#");
    ASSERT_GT(flaser, 0);
    std::unique_ptr<CarmenLogSource> source =
        MakeSource(MakeOptions("FLASER", "ODOM"), {path});
    ASSERT_NE(source, nullptr);
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    const ReadResult result = ReadAll(source.get());
    total_cpu_seconds +=
        static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    total_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count();
    total_bytes += static_cast<int64_t>(std::filesystem::file_size(path));
    EXPECT_TRUE(result.end.ok()) << result.end;
    EXPECT_DOUBLE_EQ(source->Progress(), 1.);
    int64_t scans = 0, odometry = 0;
    for (const sensor::SensorMessage& message : result.messages) {
      if (std::holds_alternative<sensor::LaserScan>(message.data)) {
        EXPECT_EQ(message.sensor_id, "FLASER");
        ++scans;
      } else if (std::holds_alternative<sensor::OdometryData>(message.data)) {
        EXPECT_EQ(message.sensor_id, "ODOM");
        ++odometry;
      }
    }
    EXPECT_EQ(scans, flaser);
    EXPECT_EQ(odometry, odom);
    EXPECT_EQ(scans + odometry, static_cast<int64_t>(result.messages.size()));
    EXPECT_EQ(source->report().topics.at("FLASER").messages, flaser);
    EXPECT_EQ(source->report().topics.at("FLASER").rejected, 0);
    EXPECT_EQ(source->stats().malformed_lines, 0);
    EXPECT_EQ(source->stats().comment_lines, comments);
    ExpectStrictlyIncreasingPerSensor(result);
    int64_t replaced = 0;
    for (const auto& [id, count] : source->stats().replaced_stamps) {
      replaced += count;
    }
    std::printf(
        "%-36s %5lld FLASER %6lld ODOM %9.3f s, %lld stamps replaced\n",
        std::filesystem::path(path).filename().c_str(),
        static_cast<long long>(scans), static_cast<long long>(odometry),
        result.messages.empty()
            ? 0.
            : common::ToSeconds(sensor::GetTime(result.messages.back()) -
                                sensor::GetTime(result.messages.front())),
        static_cast<long long>(replaced));
  }
  std::printf("parsed 14 logs (%.1f MB on disk) in %.3f s wall, %.3f s CPU\n",
              total_bytes / 1e6, total_seconds, total_cpu_seconds);
}

TEST(CarmenLogSourceTest, MitCsailHas1988ScansOver424SecondsWithExactStamps) {
  ASSERT_TRUE(DataFileExists(kMitCsail));
  std::unique_ptr<CarmenLogSource> source =
      MakeSource(MakeOptions("FLASER", "FLASER/odometry"), {kMitCsail});
  ASSERT_NE(source, nullptr);
  const ReadResult result = ReadAll(source.get());
  ASSERT_TRUE(result.end.ok()) << result.end;
  std::vector<const sensor::LaserScan*> scans;
  std::vector<const sensor::OdometryData*> odometry;
  for (const sensor::SensorMessage& message : result.messages) {
    if (const auto* scan = std::get_if<sensor::LaserScan>(&message.data)) {
      scans.push_back(scan);
    } else {
      EXPECT_EQ(message.sensor_id, "FLASER/odometry");
      odometry.push_back(&std::get<sensor::OdometryData>(message.data));
    }
  }
  ASSERT_EQ(scans.size(), 1988u);
  ASSERT_EQ(odometry.size(), 1988u);
  // The stamps are kept to the microsecond, as the relations file needs.
  EXPECT_EQ(common::ToNanoseconds(scans.front()->time),
            int64_t{1134864629895182000});
  EXPECT_EQ(common::ToNanoseconds(scans[1]->time),
            int64_t{1134864630105179000});
  EXPECT_EQ(common::ToNanoseconds(scans.back()->time),
            int64_t{1134865053892206000});
  EXPECT_NEAR(common::ToSeconds(scans.back()->time - scans.front()->time),
              424.0, 0.05);
  EXPECT_EQ(source->stats().replaced_stamps.count("FLASER"), 0u);
  // The odometry of a laser line has the scan's stamp and the line's pose.
  EXPECT_EQ(odometry.front()->time, scans.front()->time);
  EXPECT_NEAR(odometry.front()->pose.translation().x(), 576.536523, 1e-9);
  EXPECT_NEAR(odometry.front()->pose.translation().y(), 0.106594, 1e-9);
  EXPECT_NEAR(odometry.front()->pose.yaw(), -2.255213, 1e-9);
  // Beams at 81.91 m (no return) are beyond the 80 m max range and dropped.
  const sensor::TopicReport& report = source->report().topics.at("FLASER");
  EXPECT_GT(report.dropped_beams.at("at or beyond the max range"), 20000);
  int64_t beams = 0;
  for (const auto* scan : scans) beams += scan->beams.size();
  EXPECT_EQ(beams + report.dropped_beams.at("at or beyond the max range"),
            1988 * 361);
  EXPECT_EQ(source->stats().comment_lines, 3);
}

TEST(CarmenLogSourceTest, LowPrecisionStampsBecomeStrictlyIncreasing) {
  // csail-corrected has 3 distinct stamps (1.13486e+09, ...) over 2800
  // messages.
  const std::string path = kRadish + "csail-corrected.log.gz";
  ASSERT_TRUE(DataFileExists(path));
  std::unique_ptr<CarmenLogSource> source =
      MakeSource(MakeOptions("FLASER", "ODOM"), {path});
  ASSERT_NE(source, nullptr);
  const ReadResult result = ReadAll(source.get());
  ASSERT_TRUE(result.end.ok()) << result.end;
  ASSERT_EQ(result.messages.size(), 2800u);
  // Line order, one step (1 ms) apart: the clock never jumps.
  for (size_t i = 1; i < result.messages.size(); ++i) {
    ASSERT_EQ(sensor::GetTime(result.messages[i]) -
                  sensor::GetTime(result.messages[i - 1]),
              common::Duration(1000000))
        << i;
  }
  EXPECT_EQ(common::ToNanoseconds(sensor::GetTime(result.messages[0])),
            int64_t{1134860000000000000});
  EXPECT_EQ(source->stats().replaced_stamps.at("FLASER") +
                source->stats().replaced_stamps.at("ODOM"),
            2800 - 1);
}

TEST(CarmenLogSourceTest, WithoutLineOrderStampsAreExactAndBackwardsRejected) {
  const std::string path =
      WriteFile("backwards.log",
                "ODOM 0 0 0 0 0 0 1.000001 h 1\n"
                "ODOM 1 0 0 0 0 0 1.000002 h 1\n"
                "ODOM 2 0 0 0 0 0 0 h 1\n"  // the marker lines of Radish logs
                "ODOM 3 0 0 0 0 0 1.000002 h 1\n"  // not after the previous one
                "ODOM 4 0 0 0 0 0 1.5 h 1\n");
  std::unique_ptr<CarmenLogSource> source =
      MakeSource(MakeOptions("FLASER", "ODOM", false), {path});
  ASSERT_NE(source, nullptr);
  const ReadResult result = ReadAll(source.get());
  ASSERT_TRUE(result.end.ok());
  ASSERT_EQ(result.messages.size(), 3u);
  EXPECT_EQ(common::ToNanoseconds(sensor::GetTime(result.messages[1])),
            1000002000);
  EXPECT_EQ(common::ToNanoseconds(sensor::GetTime(result.messages[2])),
            1500000000);
  const sensor::TopicReport& report = source->report().topics.at("ODOM");
  EXPECT_EQ(report.messages, 3);
  EXPECT_EQ(report.rejected, 2);
  EXPECT_EQ(report.rejected_reasons.at(
                "stamp not after the previous message of this sensor"),
            2);
}

// Beam i of a 5-beam FLASER line is at -90 + 45 i degrees.
TEST(CarmenLogSourceTest, BeamGeometryOfASyntheticFlaserLine) {
  const std::string path =
      WriteFile("geometry.log",
                "FLASER 5 1.0 2.0 3.0 4.0 5.0 0 0 0 0 0 0 10.5 host 10.5\n");
  std::unique_ptr<CarmenLogSource> source =
      MakeSource(MakeOptions("FLASER", ""), {path});
  ASSERT_NE(source, nullptr);
  const ReadResult result = ReadAll(source.get());
  ASSERT_TRUE(result.end.ok()) << result.end;
  ASSERT_EQ(result.messages.size(), 1u);
  const auto& scan = std::get<sensor::LaserScan>(result.messages[0].data);
  EXPECT_EQ(scan.frame_id, "FLASER");
  EXPECT_EQ(common::ToNanoseconds(scan.time), int64_t{10500000000});
  ASSERT_EQ(scan.beams.size(), 5u);
  const double expected_x[] = {0., 2. * std::sqrt(0.5), 3., 4. * std::sqrt(0.5),
                               0.};
  const double expected_y[] = {-1., -2. * std::sqrt(0.5), 0.,
                               4. * std::sqrt(0.5), 5.};
  for (int i = 0; i < 5; ++i) {
    const sensor::LaserBeam& beam = scan.beams[i];
    EXPECT_NEAR(beam.angle, common::DegToRad(-90. + 45. * i), 1e-6);
    EXPECT_FLOAT_EQ(beam.range, 1.f + i);
    EXPECT_NEAR(beam.range * std::cos(beam.angle), expected_x[i], 1e-5) << i;
    EXPECT_NEAR(beam.range * std::sin(beam.angle), expected_y[i], 1e-5) << i;
  }
}

std::string FlaserLine(const int n, const double stamp) {
  std::string line = absl::StrCat("FLASER ", n);
  for (int i = 0; i < n; ++i) absl::StrAppend(&line, " 2.0");
  absl::StrAppend(&line, " 0 0 0 0 0 0 ", stamp, " host ", stamp, "\n");
  return line;
}

TEST(CarmenLogSourceTest, BeamGeometryOfTheSickCounts) {
  // 181/361 beams: -90..+90 degrees; 180/360 beams: one step short of +90.
  const std::string path =
      WriteFile("sick.log", FlaserLine(181, 1) + FlaserLine(180, 2) +
                                FlaserLine(361, 3) + FlaserLine(360, 4));
  std::unique_ptr<CarmenLogSource> source =
      MakeSource(MakeOptions("FLASER", ""), {path});
  ASSERT_NE(source, nullptr);
  const ReadResult result = ReadAll(source.get());
  ASSERT_EQ(result.messages.size(), 4u);
  const double expected_last[] = {90., 89., 90., 89.5};
  const double expected_step[] = {1., 1., 0.5, 0.5};
  for (int k = 0; k < 4; ++k) {
    const auto& beams =
        std::get<sensor::LaserScan>(result.messages[k].data).beams;
    EXPECT_NEAR(beams.front().angle, common::DegToRad(-90.), 1e-6) << k;
    EXPECT_NEAR(beams.back().angle, common::DegToRad(expected_last[k]), 1e-5)
        << k;
    EXPECT_NEAR(beams[1].angle - beams[0].angle,
                common::DegToRad(expected_step[k]), 1e-6)
        << k;
  }
}

TEST(CarmenLogSourceTest, RobotLaserGeometryRangeLimitAndIntensities) {
  // start -1 rad, 0.5 rad apart; the line's own max range (4 m) drops beam 3.
  const std::string path = WriteFile(
      "robotlaser.log",
      "ROBOTLASER1 0 -1.0 1.5 0.5 4.0 0.01 1 4 1 2 3 4 4 10 20 30 40 "
      "1.1 2.1 0.1 1.0 2.0 0.3 0.3 0.1 0.5 0.4 100000 42.000001 host 42.1\n");
  proto::ThermalSlamOptions options =
      MakeOptions("/scan", "ROBOTLASER1/odometry");
  options.mutable_source()->mutable_carmen()->set_laser_message("ROBOTLASER1");
  std::unique_ptr<CarmenLogSource> source = MakeSource(options, {path});
  ASSERT_NE(source, nullptr);
  EXPECT_EQ(source->laser_sensor_id(), "/scan");
  const ReadResult result = ReadAll(source.get());
  ASSERT_TRUE(result.end.ok()) << result.end;
  ASSERT_EQ(result.messages.size(), 2u);
  // The line's odometry first, so that the scan's prediction has it.
  EXPECT_EQ(result.messages[0].sensor_id, "ROBOTLASER1/odometry");
  EXPECT_EQ(result.messages[1].sensor_id, "/scan");
  const auto& scan = std::get<sensor::LaserScan>(result.messages[1].data);
  EXPECT_EQ(scan.frame_id, "ROBOTLASER1");
  EXPECT_TRUE(scan.has_intensities);
  ASSERT_EQ(scan.beams.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(scan.beams[i].angle, -1.0 + 0.5 * i, 1e-6);
    EXPECT_FLOAT_EQ(scan.beams[i].intensity, 10.f * (i + 1));
  }
  EXPECT_EQ(common::ToNanoseconds(scan.time), int64_t{42000001000});
  const auto& odometry =
      std::get<sensor::OdometryData>(result.messages[0].data);
  EXPECT_EQ(odometry.time, scan.time);
  EXPECT_NEAR(odometry.pose.translation().x(), 1.0, 1e-12);
  EXPECT_NEAR(odometry.pose.yaw(), 0.3, 1e-12);
  EXPECT_EQ(source->report().topics.at("/scan").dropped_beams.at(
                "at or beyond the max range"),
            1);
}

TEST(CarmenLogSourceTest, InvalidBeamsAreDroppedAndCounted) {
  const std::string path =
      WriteFile("beams.log",
                "FLASER 7 nan inf -inf 0 -1 0.05 1.0 0 0 0 0 0 0 1 h 1\n"
                "FLASER 3 80 81.91 79.9 0 0 0 0 0 0 2 h 2\n"
                "FLASER 2 nan NaN 0 0 0 0 0 0 3 h 3\n");
  proto::ThermalSlamOptions options = MakeOptions("FLASER", "");
  options.mutable_sensors()->mutable_laser()->set_min_range(0.1);
  std::unique_ptr<CarmenLogSource> source = MakeSource(options, {path});
  ASSERT_NE(source, nullptr);
  const ReadResult result = ReadAll(source.get());
  ASSERT_TRUE(result.end.ok()) << result.end;
  ASSERT_EQ(result.messages.size(), 3u);
  const auto& first = std::get<sensor::LaserScan>(result.messages[0].data);
  ASSERT_EQ(first.beams.size(), 1u);
  EXPECT_FLOAT_EQ(first.beams[0].range, 1.0f);
  // Beam 6 of 7 (1 degree apart is not the rule for 7 beams: 30 degrees).
  EXPECT_NEAR(first.beams[0].angle, common::DegToRad(90.), 1e-6);
  const auto& second = std::get<sensor::LaserScan>(result.messages[1].data);
  ASSERT_EQ(second.beams.size(), 1u);
  EXPECT_FLOAT_EQ(second.beams[0].range, 79.9f);
  // An all-NaN scan is still delivered, with no beams.
  EXPECT_TRUE(
      std::get<sensor::LaserScan>(result.messages[2].data).beams.empty());
  const auto& dropped = source->report().topics.at("FLASER").dropped_beams;
  EXPECT_EQ(dropped.at("NaN or inf"), 5);
  EXPECT_EQ(dropped.at("zero or negative"), 2);
  EXPECT_EQ(dropped.at("below sensors.laser.min_range"), 1);
  EXPECT_EQ(dropped.at("at or beyond the max range"), 2);
}

TEST(CarmenLogSourceTest, NoReturnCodesAreDroppedAndCounted) {
  // A SICK LMS in millimetre mode: 32.767 and 32.763 are error codes, 32.76
  // (a centimetre-mode reading) and 32.5 are distances.
  const std::string path = WriteFile(
      "codes.log", "FLASER 4 32.767 32.76 32.763 32.5 0 0 0 0 0 0 1 h 1\n");
  proto::ThermalSlamOptions options = MakeOptions("FLASER", "");
  proto::LaserOptions& laser = *options.mutable_sensors()->mutable_laser();
  laser.add_no_return_codes(32.763);
  laser.add_no_return_codes(32.767);
  laser.set_no_return_code_tolerance(0.0005);
  std::unique_ptr<CarmenLogSource> source = MakeSource(options, {path});
  ASSERT_NE(source, nullptr);
  const ReadResult result = ReadAll(source.get());
  ASSERT_TRUE(result.end.ok()) << result.end;
  ASSERT_EQ(result.messages.size(), 1u);
  const auto& scan = std::get<sensor::LaserScan>(result.messages[0].data);
  ASSERT_EQ(scan.beams.size(), 2u);
  EXPECT_FLOAT_EQ(scan.beams[0].range, 32.76f);
  EXPECT_FLOAT_EQ(scan.beams[1].range, 32.5f);
  EXPECT_EQ(source->report().topics.at("FLASER").dropped_beams.at(
                "a no-return code (sensors.laser.no_return_codes)"),
            2);
}

TEST(CarmenLogSourceTest, MalformedLinesAreRejectedWithFileAndLine) {
  const std::string path =
      WriteFile("malformed.log",
                "# a comment\n"
                "PARAM robot_front_laser_max 80.99 nohost 0\n"
                "FLASER 3 1 2 3 0 0 0 0 0 0 1 h 1\n"
                "FLASER 3 1 2 0 0 0 0 0 0 2 h 2\n"  // a range missing
                "ODOM 1 2 x 0 0 0 3 h 3\n"          // theta not a number
                "\n"
                "SYNC tag 3.5 h 3.5\n"
                "lowercase 1 2 3\n"  // not a message name
                "FLASER 3 1 2 3 0 0 0 0 0 0 4 h 4\n"
                "ODOM 1 2 0.5 0 0 0 5 h 5\n"
                "RLASER 3 1 2 3 0 0 0 0 0 0 6 h 6\n"
                "FLASER 3 1 2 3 0 0 0 0 0 0 seven h 7");  // no final newline
  std::unique_ptr<CarmenLogSource> source =
      MakeSource(MakeOptions("FLASER", "ODOM"), {path});
  ASSERT_NE(source, nullptr);
  const ReadResult result = ReadAll(source.get());
  ASSERT_TRUE(result.end.ok()) << result.end;
  ASSERT_EQ(result.messages.size(), 3u);  // lines 3, 9, 10
  const sensor::SourceReport& report = source->report();
  EXPECT_EQ(report.topics.at("FLASER").messages, 2);
  EXPECT_EQ(report.topics.at("FLASER").rejected, 2);
  EXPECT_EQ(report.topics.at("ODOM").messages, 1);
  EXPECT_EQ(report.topics.at("ODOM").rejected, 1);
  const auto& reasons = report.topics.at("FLASER").rejected_reasons;
  bool line_4 = false, line_12 = false;
  for (const auto& [reason, count] : reasons) {
    if (reason.find(path + ":4: FLASER has 13 fields, expected 14") !=
        std::string::npos) {
      line_4 = true;
    }
    if (reason.find(path + ":12: FLASER field 11 (ipc_timestamp) is 'seven'") !=
        std::string::npos) {
      line_12 = true;
    }
  }
  EXPECT_TRUE(line_4) << sensor::ToString(report);
  EXPECT_TRUE(line_12) << sensor::ToString(report);
  EXPECT_NE(report.topics.at("ODOM").rejected_reasons.begin()->first.find(
                path + ":5: ODOM field 3 (pose theta) is 'x'"),
            std::string::npos)
      << sensor::ToString(report);
  EXPECT_EQ(report.topics.at("(unknown)").rejected, 1);
  EXPECT_EQ(source->stats().malformed_lines, 4);
  EXPECT_EQ(source->stats().comment_lines, 1);
  EXPECT_EQ(source->stats().blank_lines, 1);
  EXPECT_EQ(source->stats().skipped_by_message.at("PARAM"), 1);
  EXPECT_EQ(source->stats().skipped_by_message.at("SYNC"), 1);
  EXPECT_EQ(source->stats().skipped_by_message.at("RLASER"), 1);
  EXPECT_EQ(report.topics.at("#").rejected, 1);
  EXPECT_EQ(source->stats().lines, 12);
}

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(CarmenLogSourceTest, TruncatedGzipEndsWithAnErrorAndKeepsWhatCameBefore) {
  const std::string original = kRadish + "intel-corrected.log.gz";
  ASSERT_TRUE(DataFileExists(original));
  const std::string bytes = ReadBytes(original);
  ASSERT_GT(bytes.size(), 100000u);
  const std::string path =
      WriteFile("truncated.log.gz", bytes.substr(0, bytes.size() * 6 / 10));
  std::unique_ptr<CarmenLogSource> source =
      MakeSource(MakeOptions("FLASER", "ODOM"), {path});
  ASSERT_NE(source, nullptr);
  const ReadResult result = ReadAll(source.get());
  ASSERT_FALSE(result.end.ok());
  EXPECT_EQ(result.end.code(), absl::StatusCode::kDataLoss);
  const std::string message(result.end.message());
  EXPECT_NE(message.find(path), std::string::npos) << message;
  const size_t at = message.find("after line ");
  ASSERT_NE(at, std::string::npos) << message;
  const int64_t last_line = std::stoll(message.substr(at + 11));
  EXPECT_GT(last_line, 1000);
  // Everything up to that line was delivered: compare with the shell's counts
  // over the same lines of the intact file.
  const auto count_before = [&](const std::string& prefix) {
    return ShellCount(absl::StrCat("zcat '", original, "' | head -n ",
                                   last_line, " | grep -c '^", prefix, "'"));
  };
  int64_t scans = 0;
  for (const auto& m : result.messages) {
    scans += std::holds_alternative<sensor::LaserScan>(m.data);
  }
  EXPECT_EQ(scans, count_before("FLASER "));
  EXPECT_EQ(static_cast<int64_t>(result.messages.size()) - scans,
            count_before("ODOM "));
  EXPECT_EQ(source->stats().malformed_lines, 0);
  EXPECT_EQ(source->stats().lines, last_line);
}

TEST(CarmenLogSourceTest, FlippedBytesInGzipEndWithAnError) {
  ASSERT_TRUE(DataFileExists(kRadish + "aces-corrected.log.gz"));
  const std::string bytes = ReadBytes(kRadish + "aces-corrected.log.gz");
  std::string damaged = bytes;
  for (size_t i = damaged.size() / 2; i < damaged.size() / 2 + 64; ++i) {
    damaged[i] = static_cast<char>(~damaged[i]);
  }
  const std::string path = WriteFile("flipped.log.gz", damaged);
  std::unique_ptr<CarmenLogSource> source =
      MakeSource(MakeOptions("FLASER", "ODOM"), {path});
  ASSERT_NE(source, nullptr);
  const ReadResult result = ReadAll(source.get());
  // gzip checks its CRC only at the end of the stream, so the damaged text
  // before it is parsed (lines that do not parse are rejected one by one); the
  // input then ends with an error naming the file and the last line.
  ASSERT_FALSE(result.end.ok());
  EXPECT_EQ(result.end.code(), absl::StatusCode::kDataLoss);
  const std::string message(result.end.message());
  EXPECT_NE(message.find(path + "' is damaged after line "), std::string::npos)
      << message;
  EXPECT_EQ(message.find(path + ": "), std::string::npos) << message;
  EXPECT_GT(source->stats().malformed_lines, 0);
  EXPECT_GT(result.messages.size(), 1000u);
}

TEST(CarmenLogSourceTest, BinaryFileIsAClearError) {
  const std::string path = WriteFile(
      "binary.log",
      std::string("ODOM 0 0 0 0 0 0 1 h 1\n#ROSBAG V2.0\nE\0\0\0op=\x03\n",
                  45));
  std::unique_ptr<CarmenLogSource> source =
      MakeSource(MakeOptions("FLASER", "ODOM"), {path});
  ASSERT_NE(source, nullptr);
  const ReadResult result = ReadAll(source.get());
  ASSERT_EQ(result.messages.size(), 1u);
  ASSERT_FALSE(result.end.ok());
  EXPECT_NE(std::string(result.end.message()).find(path + ":3: a NUL byte"),
            std::string::npos)
      << result.end;
}

TEST(CarmenLogSourceTest, NonExistentFileIsNotFound) {
  const std::string path = TempPath("does_not_exist.log");
  const auto source =
      CarmenLogSource::Create(MakeOptions("FLASER", ""), {path});
  ASSERT_FALSE(source.ok());
  EXPECT_EQ(source.status().code(), absl::StatusCode::kNotFound);
  EXPECT_NE(std::string(source.status().message()).find(path),
            std::string::npos);
  // A file that vanishes after Create(): the error comes from Next().
  const std::string vanishing =
      WriteFile("vanishing.log", "ODOM 0 0 0 0 0 0 1 h 1\n");
  auto later = MakeSource(MakeOptions("FLASER", "ODOM"), {vanishing});
  ASSERT_NE(later, nullptr);
  std::filesystem::remove(vanishing);
  const ReadResult result = ReadAll(later.get());
  EXPECT_EQ(result.end.code(), absl::StatusCode::kNotFound) << result.end;
}

TEST(CarmenLogSourceTest, SeveralLogsAreReadInSequence) {
  const std::string radish = kRadish + "orebro-corrected.log.gz";
  ASSERT_TRUE(DataFileExists(radish));
  ASSERT_TRUE(DataFileExists(kMitCsail));
  std::unique_ptr<CarmenLogSource> source =
      MakeSource(MakeOptions("FLASER", "ODOM"), {radish, kMitCsail, radish});
  ASSERT_NE(source, nullptr);
  const ReadResult result = ReadAll(source.get());
  ASSERT_TRUE(result.end.ok()) << result.end;
  const int64_t expected =
      2 * (CountLines(radish, "FLASER ") + CountLines(radish, "ODOM ")) + 1988;
  EXPECT_EQ(static_cast<int64_t>(result.messages.size()), expected);
  ExpectStrictlyIncreasingPerSensor(result);
  // MIT CSAIL's stamps are after orebro's and kept exactly.
  bool found = false;
  for (const auto& message : result.messages) {
    if (common::ToNanoseconds(sensor::GetTime(message)) ==
        int64_t{1134864629895182000}) {
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

TEST(CarmenLogSourceTest, OptionsAreChecked) {
  ASSERT_TRUE(DataFileExists(kMitCsail));
  // The robot file's laser topic selects the laser; laser_message may agree...
  proto::ThermalSlamOptions options = MakeOptions("RLASER", "");
  options.mutable_source()->mutable_carmen()->set_laser_message("");
  EXPECT_TRUE(CarmenLogSource::Create(options, {kMitCsail}).ok());
  // ... but not contradict it.
  options.mutable_source()->mutable_carmen()->set_laser_message("FLASER");
  const auto conflict = CarmenLogSource::Create(options, {kMitCsail});
  ASSERT_FALSE(conflict.ok());
  EXPECT_NE(
      std::string(conflict.status().message()).find("sensors.laser.topic"),
      std::string::npos);
  // A non-CARMEN topic needs a laser_message.
  options = MakeOptions("/scan", "");
  options.mutable_source()->mutable_carmen()->set_laser_message("LASER5");
  EXPECT_FALSE(CarmenLogSource::Create(options, {kMitCsail}).ok());
  // An odometry topic the log cannot offer.
  const auto odometry =
      CarmenLogSource::Create(MakeOptions("FLASER", "/odom"), {kMitCsail});
  ASSERT_FALSE(odometry.ok());
  EXPECT_NE(std::string(odometry.status().message()).find("FLASER/odometry"),
            std::string::npos);
  options = MakeOptions("FLASER", "");
  options.mutable_source()->mutable_carmen()->set_stamp_step_seconds(0.);
  EXPECT_FALSE(CarmenLogSource::Create(options, {kMitCsail}).ok());
  EXPECT_FALSE(CarmenLogSource::Create(MakeOptions("FLASER", ""), {}).ok());
}

TEST(CarmenLogSourceTest, RegisteredAsCarmen) {
  RegisterCarmenLogSource();
  RegisterCarmenLogSource();  // twice is harmless
  ASSERT_TRUE(DataFileExists(kRadish + "aces-corrected.log.gz"));
  const auto types = sensor::RegisteredSensorSources();
  EXPECT_NE(std::find(types.begin(), types.end(), "carmen"), types.end());
  auto source = sensor::CreateSensorSource(MakeOptions("FLASER", ""),
                                           {kRadish + "aces-corrected.log.gz"});
  ASSERT_TRUE(source.ok()) << source.status();
  const ReadResult result = ReadAll(source->get());
  EXPECT_TRUE(result.end.ok());
  EXPECT_EQ(result.messages.size(), 440u);
}

TEST(CarmenLogSourceTest, ShippedDefaultsLoadAndWork) {
  const common::ConfigurationFileResolver resolver(
      {std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files"});
  proto::ThermalSlamOptions options;
  const absl::Status status = common::LoadLuaConfigurationFromString(
      resolver,
      "include \"sim_robot.lua\"\n"
      "options.source.type = \"carmen\"\n"
      "options.sensors.laser.topic = \"FLASER\"\n"
      "options.sensors.laser.max_range = 50.\n"
      "options.sensors.odometry.topic = \"ODOM\"\n"
      "return options\n",
      "carmen_robot.lua", &options);
  ASSERT_TRUE(status.ok()) << status;
  EXPECT_EQ(options.source().carmen().laser_message(), "FLASER");
  EXPECT_TRUE(options.source().carmen().order_by_line());
  EXPECT_DOUBLE_EQ(options.source().carmen().stamp_step_seconds(), 0.001);
  EXPECT_DOUBLE_EQ(options.source().carmen().max_stamp_jump_seconds(), 60.);
  ASSERT_TRUE(DataFileExists(kRadish + "freiburg-101-corrected.log.gz"));
  std::unique_ptr<CarmenLogSource> source =
      MakeSource(options, {kRadish + "freiburg-101-corrected.log.gz"});
  ASSERT_NE(source, nullptr);
  const ReadResult result = ReadAll(source.get());
  EXPECT_TRUE(result.end.ok()) << result.end;
  EXPECT_EQ(source->report().topics.at("FLASER").messages, 292);
  EXPECT_EQ(source->report().topics.at("ODOM").messages, 4569);
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
