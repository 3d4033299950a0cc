#include "io/rosbag_source.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "common/testing/scratch_directory.h"
#include "common/testing/shared_data.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/rosbag_file.h"
#include "io/testing/chunked_test_bag.h"
#include "sensor_msgs/MultiEchoLaserScan.h"

namespace thermal_slam {
namespace io {
namespace {

using common::testing::DataFileExists;
using ::testing::HasSubstr;

const std::string kBags = common::testing::SharedDataPath("rosbags/");
const std::string kPython = "/usr/bin/python3";
const std::string kScripts =
    std::string(THERMAL_SLAM_SOURCE_DIR) + "/tests/python/";

// One folder per test process: CTest runs the tests of this binary in parallel
// processes, and they reuse file names ("counts.txt", "truncated.bag").
std::string TempDir() {
  return common::testing::ScratchDirectory("rosbag_source_test").string() + "/";
}

proto::ThermalSlamOptions Options() {
  proto::ThermalSlamOptions options;
  auto* sensors = options.mutable_sensors();
  sensors->mutable_laser()->set_topic("/scan");
  sensors->mutable_laser()->set_min_range(0.1);
  sensors->mutable_laser()->set_max_range(30.);
  sensors->mutable_imu()->set_topic("/imu");
  sensors->mutable_odometry()->set_topic("/odom");
  sensors->mutable_thermal_camera()->set_image_topic("/thermal/image_raw");
  sensors->mutable_thermal_camera()->set_camera_info_topic(
      "/thermal/camera_info");
  options.mutable_source()->set_type("rosbag");
  options.mutable_source()->mutable_rosbag()->set_ignore_unknown_topics(true);
  options.mutable_source()->mutable_rosbag()->set_orientation_norm_tolerance(
      0.01);
  return options;
}

struct ReadResult {
  std::vector<sensor::SensorMessage> messages;
  absl::Status status;  // OK at a clean end
  sensor::SourceReport report;
  std::map<std::string, int> counts;  // delivered per sensor id
};

ReadResult ReadAll(const proto::ThermalSlamOptions& options,
                   const std::vector<std::string>& paths) {
  ReadResult result;
  auto source = RosbagSource::Create(options, paths);
  if (!source.ok()) {
    result.status = source.status();
    return result;
  }
  double progress = 0.;
  while (true) {
    auto next = (*source)->Next();
    EXPECT_GE((*source)->Progress(), progress);
    progress = (*source)->Progress();
    if (!next.ok()) {
      result.status = next.status();
      // The error is sticky.
      EXPECT_EQ((*source)->Next().status(), next.status());
      break;
    }
    if (!next->has_value()) {
      EXPECT_EQ((*source)->Progress(), 1.);
      break;
    }
    ++result.counts[(*next)->sensor_id];
    result.messages.push_back(std::move(**next));
  }
  result.report = (*source)->report();
  return result;
}

std::string WriteTestBag(const std::string& name,
                         const std::string& compression,
                         double start_seconds = 100.) {
  const std::string path = TempDir() + name;
  const std::string command =
      absl::StrCat(kPython, " ", kScripts, "write_test_bag.py ", path, " ",
                   compression, " ", start_seconds);
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return path;
}

// Topic -> count, from Python's rosbag.
std::map<std::string, int64_t> PythonCounts(const std::string& bag) {
  const std::string out = TempDir() + "counts.txt";
  const std::string command = absl::StrCat(
      kPython, " ", kScripts, "count_bag_messages.py ", bag, " > ", out);
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream file(out);
  std::map<std::string, int64_t> counts;
  std::string topic;
  int64_t count;
  while (file >> topic >> count) counts[topic] = count;
  return counts;
}

std::string Slurp(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::stringstream buffer;
  buffer << file.rdbuf();
  return buffer.str();
}

void Spit(const std::string& path, const std::string& bytes) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file << bytes;
}

TEST(RosbagSourceTest, ReadsABagWrittenByPythonRosbag) {
  for (const std::string compression : {"none", "bz2", "lz4"}) {
    SCOPED_TRACE(compression);
    const std::string bag =
        WriteTestBag("test_" + compression + ".bag", compression);
    const ReadResult result = ReadAll(Options(), {bag});
    ASSERT_TRUE(result.status.ok()) << result.status;
    EXPECT_EQ(result.counts.at("/scan"), 5);
    EXPECT_EQ(result.counts.at("/imu"), 11);
    EXPECT_EQ(result.counts.at("/thermal/image_raw"), 1);
    EXPECT_EQ(result.counts.at("/thermal/camera_info"), 1);
    EXPECT_EQ(result.counts.at("/odom"), 2);
    EXPECT_EQ(result.counts.count("/chatter"), 0u);

    const auto& topics = result.report.topics;
    const sensor::TopicReport& scan = topics.at("/scan");
    EXPECT_EQ(scan.messages, 5);
    EXPECT_EQ(scan.rejected, 1);
    EXPECT_EQ(scan.rejected_reasons.at("no valid beams"), 1);  // all-NaN scan
    EXPECT_EQ(scan.dropped_beams.at("NaN"), 5 + 10);
    EXPECT_EQ(scan.dropped_beams.at("inf"), 5);
    EXPECT_EQ(scan.dropped_beams.at("below range_min"), 5);
    EXPECT_EQ(scan.dropped_beams.at("above range_max"), 5);
    const sensor::TopicReport& imu = topics.at("/imu");
    EXPECT_EQ(imu.messages, 11);
    EXPECT_EQ(imu.rejected, 1);
    EXPECT_EQ(imu.rejected_reasons.at("time went backwards"), 1);
    EXPECT_EQ(
        topics.at("/thermal/image_raw")
            .rejected_reasons.at(
                "unsupported encoding 'rgb8' (expected 16UC1, mono16, 32FC1, "
                "mono8 or 8UC1)"),
        1);
    EXPECT_EQ(topics.at("/thermal/camera_info")
                  .rejected_reasons.at("unsupported distortion model "
                                       "'rational_polynomial' (expected "
                                       "plumb_bob or equidistant)"),
              1);
    EXPECT_EQ(topics.at("/odom").messages, 2);
    EXPECT_EQ(topics.count("/chatter"), 0u);

    // Values.
    int scans = 0, imus = 0;
    common::Time last_imu;
    for (const sensor::SensorMessage& message : result.messages) {
      if (const auto* s = std::get_if<sensor::LaserScan>(&message.data)) {
        EXPECT_EQ(s->frame_id, "laser");
        EXPECT_TRUE(s->has_intensities);
        EXPECT_NEAR(common::ToSeconds(s->time), 100. + 0.1 * scans, 1e-6);
        ASSERT_EQ(s->beams.size(), 6u);
        const int index[] = {0, 1, 6, 7, 8, 9};
        const float range[] = {1.f, 2.f, 3.f, 4.f, 5.f, 6.f + scans};
        for (int b = 0; b < 6; ++b) {
          EXPECT_NEAR(s->beams[b].angle, -0.5 + 0.1 * index[b], 1e-6);
          EXPECT_FLOAT_EQ(s->beams[b].range, range[b]);
          EXPECT_FLOAT_EQ(s->beams[b].intensity, index[b]);
          EXPECT_NEAR(s->beams[b].time_offset, 0.001 * index[b], 1e-7);
        }
        ++scans;
      } else if (const auto* i = std::get_if<sensor::ImuData>(&message.data)) {
        EXPECT_GE(i->time, last_imu);
        last_imu = i->time;
        EXPECT_EQ(i->frame_id, "imu");
        EXPECT_NEAR(i->linear_acceleration.z(), 9.81, 1e-12);
        if (imus < 10) {
          EXPECT_FALSE(i->orientation.has_value());
          EXPECT_NEAR(i->linear_acceleration.x(), 0.1 * imus, 1e-12);
          EXPECT_NEAR(i->angular_velocity.z(), 0.01 * imus, 1e-12);
        } else {
          ASSERT_TRUE(i->orientation.has_value());
          EXPECT_NEAR(Eigen::AngleAxisd(*i->orientation).angle(),
                      30. * M_PI / 180., 1e-9);
        }
        ++imus;
      } else if (const auto* t =
                     std::get_if<sensor::ThermalImage>(&message.data)) {
        EXPECT_EQ(t->encoding, "16UC1");
        ASSERT_EQ(t->pixels.type(), CV_16UC1);
        ASSERT_EQ(t->pixels.rows, 3);
        ASSERT_EQ(t->pixels.cols, 4);
        EXPECT_EQ(t->pixels.at<uint16_t>(2, 3), 29815 + 23);
        EXPECT_EQ(t->pixels.at<uint16_t>(1, 0), 29815 + 10);
      } else if (const auto* c =
                     std::get_if<sensor::CameraCalibration>(&message.data)) {
        EXPECT_EQ(c->distortion_model, sensor::DistortionModel::kPlumbBob);
        EXPECT_EQ(c->width, 160);
        EXPECT_EQ(c->K(0, 0), 147.);
        EXPECT_EQ(c->K(1, 2), 59.5);
        EXPECT_EQ(c->distortion_coefficients.size(), 5u);
      } else if (const auto* o =
                     std::get_if<sensor::OdometryData>(&message.data)) {
        EXPECT_EQ(o->frame_id, "odom");
      }
    }
    EXPECT_EQ(scans, 5);
    EXPECT_EQ(imus, 11);
  }
}

TEST(RosbagSourceTest, UnknownTopicsAreCountedWhenNotIgnored) {
  const std::string bag = WriteTestBag("test_unknown.bag", "none");
  auto options = Options();
  options.mutable_source()->mutable_rosbag()->set_ignore_unknown_topics(false);
  const ReadResult result = ReadAll(options, {bag});
  ASSERT_TRUE(result.status.ok()) << result.status;
  EXPECT_EQ(result.report.topics.at("/chatter")
                .rejected_reasons.at("topic not in the sensor setup"),
            3);
  EXPECT_EQ(result.counts.at("/scan"), 5);
}

TEST(RosbagSourceTest, SeveralBagsInSequence) {
  const std::string first = WriteTestBag("seq_1.bag", "bz2", 100.);
  const std::string second = WriteTestBag("seq_2.bag", "lz4", 200.);
  const ReadResult result = ReadAll(Options(), {first, second});
  ASSERT_TRUE(result.status.ok()) << result.status;
  EXPECT_EQ(result.counts.at("/scan"), 10);
  EXPECT_EQ(result.counts.at("/imu"), 22);
  EXPECT_EQ(result.report.topics.at("/imu").rejected, 2);
  // In reverse order the second bag goes back in time: everything but the
  // camera info of the later-read bag is rejected.
  const ReadResult reversed = ReadAll(Options(), {second, first});
  ASSERT_TRUE(reversed.status.ok()) << reversed.status;
  EXPECT_EQ(reversed.counts.at("/scan"), 5);
  EXPECT_EQ(reversed.counts.at("/thermal/camera_info"), 2);
  EXPECT_EQ(reversed.report.topics.at("/scan").rejected_reasons.at(
                "time went backwards"),
            5);
}

TEST(RosbagSourceTest, HokuyoBagWithWrongIndexDataLengths) {
  const std::string bag = kBags + "laser_scan_matcher_demo.bag";
  ASSERT_TRUE(DataFileExists(bag));
  auto options = Options();
  const ReadResult result = ReadAll(options, {bag});
  ASSERT_TRUE(result.status.ok()) << result.status;
  EXPECT_EQ(result.counts.at("/scan"), 360);
  EXPECT_EQ(PythonCounts(bag).at("/scan"), 360);
  // Independent count (Python's rosbag): 231818 beams inside [0.02, 5.6] m
  // and 13342 below range_min, none NaN or inf.
  int64_t beams = 0;
  for (const auto& message : result.messages) {
    const auto& scan = std::get<sensor::LaserScan>(message.data);
    EXPECT_EQ(scan.frame_id, "/laser");
    EXPECT_LE(scan.beams.size(), 681u);
    EXPECT_GE(scan.beams.front().angle, -2.0862139f);
    EXPECT_LE(scan.beams.back().angle, 2.0862139f);
    beams += scan.beams.size();
  }
  EXPECT_EQ(beams, 231818);
  const auto& report = result.report.topics.at("/scan");
  EXPECT_EQ(report.dropped_beams.at("below range_min"), 13342);
  EXPECT_EQ(report.dropped_beams.size(), 1u);
  EXPECT_EQ(report.rejected, 0);
  const double duration =
      common::ToSeconds(sensor::GetTime(result.messages.back()) -
                        sensor::GetTime(result.messages.front()));
  EXPECT_NEAR(duration, 35.8, 0.1);
}

TEST(RosbagSourceTest, RealImuBags) {
  const struct {
    std::string file, topic;
    int64_t count;
    bool has_orientation;
  } bags[] = {
      {"ardrone_imu.bag", "/ardrone/imu", 4308, true},
      // Sends an all-zero quaternion without marking it absent.
      {"phidgets_imu_upside_down.bag", "/imu/data_raw", 13964, false},
      {"sparkfun_razor.bag", "/imu/data_raw", 2144, true},
  };
  for (const auto& bag : bags) {
    SCOPED_TRACE(bag.file);
    ASSERT_TRUE(DataFileExists(kBags + bag.file));
    auto options = Options();
    options.mutable_sensors()->mutable_imu()->set_topic(bag.topic);
    const ReadResult result = ReadAll(options, {kBags + bag.file});
    ASSERT_TRUE(result.status.ok()) << result.status;
    EXPECT_EQ(result.counts.at(bag.topic), bag.count);
    EXPECT_EQ(PythonCounts(kBags + bag.file).at(bag.topic), bag.count);
    EXPECT_EQ(result.report.topics.at(bag.topic).rejected, 0);
    EXPECT_EQ(result.counts.size(), 1u);  // magnetometer topics skipped
    double gravity = 0.;
    for (const auto& message : result.messages) {
      const auto& imu = std::get<sensor::ImuData>(message.data);
      EXPECT_EQ(imu.orientation.has_value(), bag.has_orientation);
      gravity += imu.linear_acceleration.norm();
    }
    // Specific force at (mostly) rest: about 1 g.
    EXPECT_NEAR(gravity / bag.count, 9.8, 0.5);
  }
}

TEST(RosbagSourceTest, OldFormatIsUnsupported) {
  const std::string bag = kBags + "laser_scan_sparsifier_demo.bag";
  ASSERT_TRUE(DataFileExists(bag));
  auto options = Options();
  options.mutable_sensors()->mutable_laser()->set_topic("scan");
  const ReadResult result = ReadAll(options, {bag});
  EXPECT_EQ(result.status.code(), absl::StatusCode::kUnimplemented);
  EXPECT_THAT(std::string(result.status.message()), HasSubstr("unsupported"));
  EXPECT_THAT(std::string(result.status.message()), HasSubstr("1.2"));
  EXPECT_THAT(std::string(result.status.message()), HasSubstr(bag));
  EXPECT_TRUE(result.messages.empty());
}

TEST(RosbagSourceTest, NotABag) {
  const std::string text = TempDir() + "not_a_bag.bag";
  Spit(text, "hello, this is a text file\n");
  const std::string empty = TempDir() + "empty.bag";
  Spit(empty, "");
  for (const std::string& path : {text, empty}) {
    const ReadResult result = ReadAll(Options(), {path});
    EXPECT_EQ(result.status.code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(std::string(result.status.message()), HasSubstr(path));
    EXPECT_THAT(std::string(result.status.message()),
                HasSubstr("not a ROS bag"));
  }
  const ReadResult missing = ReadAll(Options(), {TempDir() + "missing.bag"});
  EXPECT_EQ(missing.status.code(), absl::StatusCode::kNotFound);
  // A good bag before a bad file: its messages come first.
  const std::string good = WriteTestBag("before_text.bag", "none");
  const ReadResult both = ReadAll(Options(), {good, text});
  EXPECT_EQ(both.status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(both.counts.at("/scan"), 5);
}

TEST(RosbagSourceTest, TruncatedBagKeepsTheIntactChunks) {
  ASSERT_TRUE(DataFileExists(kBags + "laser_scan_matcher_demo.bag"));
  ASSERT_TRUE(DataFileExists(kBags + "sparkfun_razor.bag"));
  const std::string original = Slurp(kBags + "laser_scan_matcher_demo.bag");
  ASSERT_EQ(original.size(), 1031557u);
  // The file: bag header, chunk 1 (278 scans, bytes 4117..792650) and its
  // index, chunk 2 (82 scans, from byte 796041) and its index, the index
  // section from byte 1029025.
  const struct {
    size_t size;
    int scans;
  } cuts[] = {{13, 0},       {2000, 0},      {500000, 0},   {792700, 278},
              {900000, 278}, {1029025, 360}, {1031000, 360}};
  for (const auto& cut : cuts) {
    SCOPED_TRACE(cut.size);
    const std::string path = TempDir() + "truncated.bag";
    Spit(path, original.substr(0, cut.size));
    const ReadResult result = ReadAll(Options(), {path});
    EXPECT_EQ(result.status.code(), absl::StatusCode::kDataLoss)
        << result.status;
    EXPECT_THAT(std::string(result.status.message()), HasSubstr(path));
    EXPECT_THAT(std::string(result.status.message()), HasSubstr("truncated"));
    EXPECT_THAT(std::string(result.status.message()), HasSubstr("byte"));
    EXPECT_EQ(result.messages.size(), static_cast<size_t>(cut.scans));
  }
  // Compressed: a truncated bz2 bag keeps its complete chunks too.
  const std::string imu = Slurp(kBags + "sparkfun_razor.bag");
  const std::string path = TempDir() + "truncated_bz2.bag";
  Spit(path, imu.substr(0, 120000));  // inside the second chunk
  auto options = Options();
  options.mutable_sensors()->mutable_imu()->set_topic("/imu/data_raw");
  const ReadResult result = ReadAll(options, {path});
  EXPECT_EQ(result.status.code(), absl::StatusCode::kDataLoss);
  EXPECT_EQ(result.counts.at("/imu/data_raw"), 1467);  // the first chunk's
}

TEST(RosbagSourceTest, DamagedIndexEntryIsCaughtBeforeLibrosbag) {
  // Pointing an index entry outside its chunk made librosbag read out of
  // bounds (SIGBUS). It must not reach librosbag; the chunks' records are
  // intact, so every message is read, and the input ends with the error.
  ASSERT_TRUE(DataFileExists(kBags + "laser_scan_matcher_demo.bag"));
  std::string bytes = Slurp(kBags + "laser_scan_matcher_demo.bag");
  // Index record of chunk 1 at byte 792650: 4 + 47 header bytes + 4, then
  // entries of (sec, nsec, offset).
  const size_t first_offset = 792650 + 4 + 47 + 4 + 8;
  bytes[first_offset + 3] = static_cast<char>(0x7f);
  const std::string path = TempDir() + "bad_index.bag";
  Spit(path, bytes);
  const ReadResult result = ReadAll(Options(), {path});
  EXPECT_EQ(result.status.code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(std::string(result.status.message()), HasSubstr("index"));
  EXPECT_THAT(std::string(result.status.message()),
              HasSubstr("chunk at byte 4117"));
  EXPECT_EQ(result.messages.size(), 360u);
  ASSERT_EQ(result.report.damaged_parts.size(), 1u);
  const sensor::DamagedPart& part = result.report.damaged_parts[0];
  EXPECT_EQ(part.path, path);
  EXPECT_EQ(part.position, 792650);  // the chunk's index records
  EXPECT_EQ(part.messages_lost, 0);
}

// A bag of many chunks (io/testing/chunked_test_bag.h) with one chunk's data
// flipped, then an intact bag: only that chunk's messages are lost, the next
// bag is read, and the input ends with an error naming the damaged part.
TEST(RosbagSourceTest, DamagedChunkIsSkippedAndReadingGoesOn) {
  const std::string intact = TempDir() + "chunked.bag";
  testing::WriteChunkedTestBag(intact, rosbag::compression::LZ4, 1000, 4096);
  const std::string later = TempDir() + "chunked_later.bag";
  testing::WriteChunkedTestBag(later, rosbag::compression::LZ4, 1000, 4096,
                               200.);
  absl::StatusOr<BagFileScan> scan = ScanBagFile(intact);
  ASSERT_TRUE(scan.ok()) << scan.status();
  ASSERT_GE(scan->chunks.size(), 10u);
  const BagChunk& chunk = scan->chunks[scan->chunks.size() / 2];
  int64_t lost_imu = 0;
  for (const BagMessageRecord& m : chunk.messages) {
    lost_imu += scan->connections.at(m.connection).topic == "/imu";
  }
  std::string bytes = Slurp(intact);
  testing::FlipChunkData(&bytes, chunk.data_position, chunk.compressed_size);
  const std::string damaged = TempDir() + "chunked_damaged.bag";
  Spit(damaged, bytes);
  const ReadResult result = ReadAll(Options(), {damaged, later});
  EXPECT_EQ(result.status.code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(std::string(result.status.message()),
              HasSubstr(absl::StrCat(damaged, ": byte ", chunk.position)));
  EXPECT_EQ(result.counts.at("/imu"), 2000 - lost_imu);
  EXPECT_EQ(result.counts.at("/scan"),
            200 - static_cast<int64_t>(chunk.messages.size()) + lost_imu);
  ASSERT_EQ(result.report.damaged_parts.size(), 1u);
  const sensor::DamagedPart& part = result.report.damaged_parts[0];
  EXPECT_EQ(part.path, damaged);
  EXPECT_EQ(part.position, static_cast<int64_t>(chunk.position));
  EXPECT_EQ(part.messages_lost, static_cast<int64_t>(chunk.messages.size()));
  // Time order per sensor, across the damaged part too.
  std::map<std::string, common::Time> last;
  for (const sensor::SensorMessage& message : result.messages) {
    const common::Time time = sensor::GetTime(message);
    if (last.count(message.sensor_id)) {
      EXPECT_GT(time, last[message.sensor_id]);
    }
    last[message.sensor_id] = time;
  }
}

// Bytes that do not decode inside an intact record (a LaserScan's ranges
// length) lose that message alone.
TEST(RosbagSourceTest, MessageThatDoesNotDecodeIsLostAlone) {
  const std::string intact = TempDir() + "undecodable.bag";
  testing::WriteChunkedTestBag(intact, rosbag::compression::Uncompressed, 1000,
                               4096);
  absl::StatusOr<BagFileScan> scan = ScanBagFile(intact);
  ASSERT_TRUE(scan.ok()) << scan.status();
  const BagChunk& chunk = scan->chunks[scan->chunks.size() / 2];
  const BagMessageRecord* scan_record = nullptr;
  for (const BagMessageRecord& m : chunk.messages) {
    if (scan->connections.at(m.connection).topic == "/scan") scan_record = &m;
  }
  ASSERT_NE(scan_record, nullptr);
  std::string bytes = Slurp(intact);
  // The record's header length, then the serialized LaserScan: header (seq,
  // stamp, frame_id "laser"), seven floats, then the ranges' length.
  const uint64_t record = chunk.data_position + scan_record->offset;
  uint32_t header_size;
  std::memcpy(&header_size, bytes.data() + record, 4);
  const uint64_t ranges = record + 4 + header_size + 4 + 4 + 8 + 4 + 5 + 28;
  uint32_t num_ranges;
  std::memcpy(&num_ranges, bytes.data() + ranges, 4);
  ASSERT_EQ(num_ranges, 90u);
  const uint32_t huge = 0x7ffffff0u;
  std::memcpy(bytes.data() + ranges, &huge, 4);
  const std::string damaged = TempDir() + "undecodable_damaged.bag";
  Spit(damaged, bytes);
  const ReadResult result = ReadAll(Options(), {damaged});
  EXPECT_EQ(result.status.code(), absl::StatusCode::kDataLoss);
  EXPECT_EQ(result.counts.at("/imu"), 1000);
  EXPECT_EQ(result.counts.at("/scan"), 99);
  ASSERT_EQ(result.report.damaged_parts.size(), 1u);
  const sensor::DamagedPart& part = result.report.damaged_parts[0];
  EXPECT_EQ(part.messages_lost, 1);
  EXPECT_THAT(part.reason, HasSubstr("topic /scan"));
  EXPECT_THAT(part.reason, HasSubstr("does not decode"));
}

// Multi-echo scans decode (their nested lengths are walked before ROS's
// deserializer allocates), and one whose first beam claims 2^30 echoes is
// lost alone.
TEST(RosbagSourceTest, MultiEchoScansAndADamagedEchoLength) {
  const std::string path = TempDir() + "multi_echo.bag";
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (int k = 0; k < 3; ++k) {
      sensor_msgs::MultiEchoLaserScan scan;
      scan.header.stamp = ros::Time(100. + 0.1 * k);
      scan.header.frame_id = "laser";
      scan.angle_min = -0.1f;
      scan.angle_increment = 0.1f;
      scan.angle_max = 0.1f;
      scan.range_min = 0.1f;
      scan.range_max = 20.f;
      for (int b = 0; b < 3; ++b) {
        sensor_msgs::LaserEcho echo;
        echo.echoes = {1.f + b, 2.f + b};
        scan.ranges.push_back(echo);
        scan.intensities.push_back(echo);
      }
      bag.write("/scan", scan.header.stamp, scan);
    }
  }
  const ReadResult intact = ReadAll(Options(), {path});
  ASSERT_TRUE(intact.status.ok()) << intact.status;
  EXPECT_EQ(intact.counts.at("/scan"), 3);
  // The second scan's first echo count: after the header (seq, stamp,
  // "laser"), seven floats and the ranges' length.
  std::string bytes = Slurp(path);
  absl::StatusOr<BagFileScan> scan = ScanBagFile(path);
  ASSERT_TRUE(scan.ok()) << scan.status();
  const BagChunk& chunk = scan->chunks.at(0);
  ASSERT_EQ(chunk.compression, "none");
  const uint64_t record = chunk.data_position + chunk.messages.at(1).offset;
  uint32_t header_size;
  std::memcpy(&header_size, bytes.data() + record, 4);
  const uint64_t echoes = record + 4 + header_size + 4 + 12 + 4 + 5 + 28 + 4;
  uint32_t count;
  std::memcpy(&count, bytes.data() + echoes, 4);
  ASSERT_EQ(count, 2u);
  const uint32_t huge = 1u << 30;
  std::memcpy(bytes.data() + echoes, &huge, 4);
  const std::string damaged = TempDir() + "multi_echo_damaged.bag";
  Spit(damaged, bytes);
  const ReadResult result = ReadAll(Options(), {damaged});
  EXPECT_EQ(result.status.code(), absl::StatusCode::kDataLoss);
  EXPECT_EQ(result.counts.at("/scan"), 2);
  ASSERT_EQ(result.report.damaged_parts.size(), 1u);
  EXPECT_THAT(result.report.damaged_parts[0].reason,
              HasSubstr("a length field asks for more than"));
}

TEST(RosbagSourceTest, FlippedBytesNeverCrash) {
  const std::string files[] = {"laser_scan_matcher_demo.bag",
                               "sparkfun_razor.bag"};
  std::mt19937 random(42);
  for (const std::string& file : files) {
    ASSERT_TRUE(DataFileExists(kBags + file));
    const std::string original = Slurp(kBags + file);
    auto options = Options();
    options.mutable_sensors()->mutable_imu()->set_topic("/imu/data_raw");
    const int64_t total = file == files[0] ? 360 : 2144;
    int errors = 0;
    for (int trial = 0; trial < 25; ++trial) {
      std::string bytes = original;
      const int flips = 1 + trial % 8;
      for (int f = 0; f < flips; ++f) {
        const size_t at = random() % bytes.size();
        bytes[at] = static_cast<char>(bytes[at] ^ (1 << (random() % 8)));
      }
      const std::string path = TempDir() + "flipped.bag";
      Spit(path, bytes);
      const ReadResult result = ReadAll(options, {path});
      EXPECT_LE(static_cast<int64_t>(result.messages.size()), total);
      if (!result.status.ok()) {
        ++errors;
        EXPECT_THAT(std::string(result.status.message()), HasSubstr(path));
      }
    }
    EXPECT_GT(errors, 0) << file;
  }
}

TEST(RosbagSourceTest, ConfigurationErrors) {
  EXPECT_FALSE(RosbagSource::Create(Options(), {}).ok());
  auto no_topics = Options();
  no_topics.mutable_sensors()->Clear();
  const std::string bag = WriteTestBag("config.bag", "none");
  EXPECT_FALSE(RosbagSource::Create(no_topics, {bag}).ok());
}

TEST(RosbagSourceTest, RegisteredAsRosbag) {
  RegisterRosbagSource();
  const auto types = sensor::RegisteredSensorSources();
  EXPECT_NE(std::find(types.begin(), types.end(), "rosbag"), types.end());
  const std::string bag = WriteTestBag("registered.bag", "none");
  auto source = sensor::CreateSensorSource(Options(), {bag});
  ASSERT_TRUE(source.ok()) << source.status();
  auto first = (*source)->Next();
  ASSERT_TRUE(first.ok());
  EXPECT_TRUE(first->has_value());
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
