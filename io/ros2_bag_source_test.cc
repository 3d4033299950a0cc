#include "io/ros2_bag_source.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"
#include "common/testing/scratch_directory.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "io/builtin_sources.h"
#include "io/ros2_bag_writer.h"
#include "sqlite3.h"

namespace thermal_slam {
namespace io {
namespace {

using ::testing::HasSubstr;

std::string TempDir() {
  return common::testing::ScratchDirectory("ros2_bag_source_test").string() +
         "/";
}

proto::ThermalSlamOptions Options(const std::string& type = "mcap") {
  proto::ThermalSlamOptions options;
  auto* sensors = options.mutable_sensors();
  sensors->mutable_laser()->set_topic("/scan");
  sensors->mutable_laser()->set_min_range(0.1);
  sensors->mutable_laser()->set_max_range(30.);
  sensors->mutable_laser()->add_no_return_codes(29.5);
  sensors->mutable_laser()->set_no_return_code_tolerance(0.001);
  sensors->mutable_imu()->set_topic("/imu");
  sensors->mutable_odometry()->set_topic("/odom");
  sensors->mutable_thermal_camera()->set_image_topic("/thermal/image_raw");
  sensors->mutable_thermal_camera()->set_camera_info_topic(
      "/thermal/camera_info");
  options.mutable_source()->set_type(type);
  options.mutable_source()->mutable_rosbag()->set_ignore_unknown_topics(true);
  options.mutable_source()->mutable_rosbag()->set_orientation_norm_tolerance(
      0.01);
  return options;
}

std_msgs::Header Header(double seconds, const std::string& frame_id) {
  std_msgs::Header header;
  header.stamp = ros::Time(100. + seconds);
  header.frame_id = frame_id;
  return header;
}

// Every supported type, with some messages the source must reject (in MCAP
// also a message of the wrong type on /odom: rosbag2 has one type a topic).
void WriteTestRecording(Ros2BagWriter* writer, bool wrong_type) {
  for (int i = 0; i < 10; ++i) {
    sensor_msgs::Imu imu;
    imu.header = Header(0.1 * i, "imu");
    imu.orientation.w = 1.;
    imu.linear_acceleration.z = 9.81;
    imu.angular_velocity.z = 0.01 * i;
    ASSERT_TRUE(writer->WriteMessage("/imu", imu).ok());
  }
  for (int i = 0; i < 4; ++i) {
    sensor_msgs::LaserScan scan;
    scan.header = Header(0.25 * i + 0.05, "laser");
    scan.angle_min = -1.f;
    scan.angle_increment = 0.5f;
    scan.range_min = 0.05f;
    scan.range_max = 40.f;
    scan.ranges = {1.f, std::nanf(""), 29.5f, 5.f, 50.f};
    ASSERT_TRUE(writer->WriteMessage("/scan", scan).ok());
  }
  for (const std::string encoding :
       {"16UC1", "mono16", "32FC1", "mono8", "rgb8"}) {
    sensor_msgs::Image image;
    image.header = Header(0.5 + 0.01 * encoding.size(), "thermal");
    image.encoding = encoding;
    image.width = 2;
    image.height = 2;
    const int bytes = encoding == "32FC1"   ? 4
                      : encoding == "mono8" ? 1
                      : encoding == "rgb8"  ? 3
                                            : 2;
    image.step = 2 * bytes;
    image.is_bigendian = encoding == "mono16";
    image.data.assign(image.step * 2, 0);
    image.data[0] = 1;
    ASSERT_TRUE(writer->WriteMessage("/thermal/image_raw", image).ok());
  }
  sensor_msgs::CameraInfo info;
  info.header = Header(0.5, "thermal");
  info.width = 160;
  info.height = 120;
  info.distortion_model = "plumb_bob";
  info.D = {0., 0., 0., 0., 0.};
  info.K = {100., 0., 80., 0., 100., 60., 0., 0., 1.};
  ASSERT_TRUE(writer->WriteMessage("/thermal/camera_info", info).ok());
  nav_msgs::Odometry odometry;
  odometry.header = Header(0.3, "odom");
  odometry.child_frame_id = "base_link";
  odometry.pose.pose.position.x = 1.5;
  odometry.pose.pose.orientation.w = 1.;
  ASSERT_TRUE(writer->WriteMessage("/odom", odometry).ok());
  // The wrong type on a topic, and a topic the setup does not name.
  if (wrong_type) {
    ASSERT_TRUE(writer->WriteMessage("/odom", info).ok());
  }
  ASSERT_TRUE(writer->WriteMessage("/other", odometry).ok());
}

std::string WriteRecording(const std::string& name,
                           Ros2BagWriter::Format format) {
  const std::string path = TempDir() + name;
  std::filesystem::remove_all(path);
  auto writer = Ros2BagWriter::Open(path, format);
  EXPECT_TRUE(writer.ok()) << writer.status();
  WriteTestRecording(writer->get(), format == Ros2BagWriter::Format::kMcap);
  EXPECT_TRUE((*writer)->Close().ok());
  return path;
}

struct ReadResult {
  std::vector<sensor::SensorMessage> messages;
  absl::Status status;
  sensor::SourceReport report;
};

ReadResult ReadAll(const proto::ThermalSlamOptions& options,
                   const std::vector<std::string>& paths) {
  ReadResult result;
  RegisterBuiltinSources();
  auto source = sensor::CreateSensorSource(options, paths);
  if (!source.ok()) {
    result.status = source.status();
    return result;
  }
  double progress = 0.;
  for (;;) {
    auto next = (*source)->Next();
    EXPECT_GE((*source)->Progress(), progress);
    progress = (*source)->Progress();
    if (!next.ok()) {
      result.status = next.status();
      EXPECT_EQ((*source)->Next().status(), next.status());
      break;
    }
    if (!next->has_value()) {
      EXPECT_EQ((*source)->Progress(), 1.);
      break;
    }
    result.messages.push_back(std::move(**next));
  }
  result.report = (*source)->report();
  return result;
}

void ExpectTestRecording(const ReadResult& read) {
  ASSERT_TRUE(read.status.ok()) << read.status;
  std::map<std::string, int> counts;
  common::Time last;
  for (const sensor::SensorMessage& message : read.messages) {
    ++counts[message.sensor_id];
    EXPECT_LE(last, sensor::GetTime(message)) << "not in time order";
    last = sensor::GetTime(message);
  }
  EXPECT_EQ(counts["/imu"], 10);
  EXPECT_EQ(counts["/scan"], 4);
  EXPECT_EQ(counts["/thermal/image_raw"], 4);
  EXPECT_EQ(counts["/thermal/camera_info"], 1);
  EXPECT_EQ(counts["/odom"], 1);
  const sensor::TopicReport& scan = read.report.topics.at("/scan");
  EXPECT_EQ(scan.dropped_beams.at("NaN"), 4);
  EXPECT_EQ(scan.dropped_beams.at("a no-return code (laser.no_return_codes)"),
            4);
  EXPECT_EQ(scan.dropped_beams.at("above range_max"), 4);
  const sensor::TopicReport& images =
      read.report.topics.at("/thermal/image_raw");
  EXPECT_EQ(images.rejected, 1);
  EXPECT_THAT(images.rejected_reasons.begin()->first,
              HasSubstr("unsupported encoding 'rgb8'"));
  const sensor::TopicReport& odometry = read.report.topics.at("/odom");
  if (odometry.rejected > 0) {  // MCAP
    EXPECT_EQ(odometry.rejected_reasons.at("type sensor_msgs/msg/CameraInfo "
                                           "is not nav_msgs/msg/Odometry"),
              1);
  }
  EXPECT_FALSE(read.report.topics.count("/other"));
  for (const sensor::SensorMessage& message : read.messages) {
    if (const auto* scan = std::get_if<sensor::LaserScan>(&message.data)) {
      ASSERT_EQ(scan->beams.size(), 2u);
      EXPECT_EQ(scan->beams[0].range, 1.f);
      EXPECT_EQ(scan->beams[1].range, 5.f);
      EXPECT_FLOAT_EQ(scan->beams[1].angle, 0.5f);
    } else if (const auto* odom =
                   std::get_if<sensor::OdometryData>(&message.data)) {
      EXPECT_EQ(odom->pose.translation().x(), 1.5);
      EXPECT_EQ(odom->frame_id, "odom");
    } else if (const auto* image =
                   std::get_if<sensor::ThermalImage>(&message.data)) {
      if (image->encoding == "mono16") {  // big endian: swapped
        EXPECT_EQ(image->pixels.at<uint16_t>(0, 0), 256);
      } else if (image->encoding == "16UC1") {
        EXPECT_EQ(image->pixels.at<uint16_t>(0, 0), 1);
      }
    } else if (const auto* info =
                   std::get_if<sensor::CameraCalibration>(&message.data)) {
      EXPECT_EQ(info->K(0, 2), 80.);
      EXPECT_EQ(info->width, 160);
    }
  }
}

TEST(Ros2BagSourceTest, ReadsMcap) {
  ExpectTestRecording(
      ReadAll(Options("mcap"),
              {WriteRecording("test.mcap", Ros2BagWriter::Format::kMcap)}));
}

TEST(Ros2BagSourceTest, ReadsRosbag2FolderAndDb3File) {
  const std::string folder =
      WriteRecording("test_bag", Ros2BagWriter::Format::kDb3);
  EXPECT_TRUE(std::filesystem::exists(folder + "/metadata.yaml"));
  ExpectTestRecording(ReadAll(Options("rosbag2"), {folder}));
  ExpectTestRecording(
      ReadAll(Options("rosbag2"), {folder + "/test_bag_0.db3"}));
  // Without metadata.yaml the folder's .db3 files are read.
  std::filesystem::remove(folder + "/metadata.yaml");
  ExpectTestRecording(ReadAll(Options("rosbag2"), {folder}));
}

TEST(Ros2BagSourceTest, MultiEchoScansGiveTheirFirstEchoes) {
  for (const auto format :
       {Ros2BagWriter::Format::kMcap, Ros2BagWriter::Format::kDb3}) {
    const std::string path = TempDir() + "multi_echo";
    std::filesystem::remove_all(path);
    auto writer = Ros2BagWriter::Open(path, format);
    ASSERT_TRUE(writer.ok()) << writer.status();
    sensor_msgs::MultiEchoLaserScan multi;
    multi.header = Header(1.1, "laser");
    multi.angle_increment = 0.1f;
    multi.range_max = 40.f;
    multi.ranges.resize(3);
    multi.ranges[0].echoes = {2.f, 3.f};
    multi.ranges[2].echoes = {4.f};
    multi.intensities.resize(3);
    multi.intensities[2].echoes = {70.f};
    ASSERT_TRUE((*writer)->WriteMessage("/scan", multi).ok());
    ASSERT_TRUE((*writer)->Close().ok());
    const ReadResult read = ReadAll(Options(), {path});
    ASSERT_TRUE(read.status.ok()) << read.status;
    ASSERT_EQ(read.messages.size(), 1u);
    const auto& scan = std::get<sensor::LaserScan>(read.messages[0].data);
    ASSERT_EQ(scan.beams.size(), 2u);
    EXPECT_EQ(scan.beams[0].range, 2.f);
    EXPECT_EQ(scan.beams[1].range, 4.f);
    EXPECT_FLOAT_EQ(scan.beams[1].angle, 0.2f);
    EXPECT_EQ(scan.beams[1].intensity, 70.f);
    EXPECT_EQ(read.report.topics.at("/scan").dropped_beams.at("no echo"), 1);
  }
}

TEST(Ros2BagSourceTest, ChosenByFileWithTheRosbagType) {
  const std::string mcap =
      WriteRecording("by_name.mcap", Ros2BagWriter::Format::kMcap);
  ExpectTestRecording(ReadAll(Options("rosbag"), {mcap}));
  const std::string folder =
      WriteRecording("by_name_bag", Ros2BagWriter::Format::kDb3);
  ExpectTestRecording(ReadAll(Options("rosbag"), {folder}));
  const ReadResult mixed =
      ReadAll(Options("rosbag"), {mcap, TempDir() + "some.bag"});
  EXPECT_THAT(mixed.status.message(), HasSubstr("mix ROS 1 bags"));
}

TEST(Ros2BagSourceTest, SeveralFilesInSequence) {
  const std::string mcap =
      WriteRecording("first.mcap", Ros2BagWriter::Format::kMcap);
  const std::string folder =
      WriteRecording("second_bag", Ros2BagWriter::Format::kDb3);
  const ReadResult read = ReadAll(Options("mcap"), {mcap, folder});
  ASSERT_TRUE(read.status.ok()) << read.status;
  // The second file's messages are as old as the first's: only the one at
  // the first file's last stamp is not older.
  EXPECT_EQ(read.report.topics.at("/imu").messages, 11);
  EXPECT_EQ(
      read.report.topics.at("/imu").rejected_reasons.at("time went backwards"),
      9);
}

TEST(Ros2BagSourceTest, Errors) {
  EXPECT_THAT(ReadAll(Options(), {TempDir() + "missing.mcap"}).status.message(),
              HasSubstr("no such MCAP or rosbag2 file"));
  const std::string text = TempDir() + "text.db3";
  std::ofstream(text) << "not a database";
  EXPECT_THAT(ReadAll(Options(), {text}).status.message(),
              HasSubstr("neither an MCAP file nor a rosbag2 SQLite file"));
  std::filesystem::create_directories(TempDir() + "empty_folder");
  EXPECT_THAT(ReadAll(Options(), {TempDir() + "empty_folder"}).status.message(),
              HasSubstr("not a rosbag2 recording"));
  auto no_topics = Options();
  no_topics.mutable_sensors()->Clear();
  EXPECT_FALSE(Ros2BagSource::Create(no_topics, {text}).ok());
}

TEST(Ros2BagSourceTest, CompressedRosbag2IsNamed) {
  const std::string folder =
      WriteRecording("compressed_bag", Ros2BagWriter::Format::kDb3);
  std::ifstream in(folder + "/metadata.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string from = "compression_mode: \"\"";
  yaml.replace(yaml.find(from), from.size(), "compression_mode: FILE");
  std::ofstream(folder + "/metadata.yaml") << yaml;
  EXPECT_THAT(ReadAll(Options(), {folder}).status.message(),
              HasSubstr("compressed rosbag2 files are not read"));
}

// A message whose bytes do not decode is damage: the messages before it are
// delivered, then the error names the file, message and field.
TEST(Ros2BagSourceTest, UndecodableMessageIsDamage) {
  const std::string folder = TempDir() + "damaged_bag";
  const std::string db3 =
      WriteRecording("damaged_bag", Ros2BagWriter::Format::kDb3) +
      "/damaged_bag_0.db3";
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(db3.c_str(), &db), SQLITE_OK);
  // The third IMU message loses its last 10 bytes.
  ASSERT_EQ(sqlite3_exec(db,
                         "UPDATE messages SET data = substr(data, 1, "
                         "length(data) - 10) WHERE id = 3",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  const ReadResult read = ReadAll(Options(), {folder});
  EXPECT_TRUE(absl::IsDataLoss(read.status)) << read.status;
  EXPECT_THAT(read.status.message(), HasSubstr(db3));
  EXPECT_THAT(read.status.message(), HasSubstr("topic /imu"));
  EXPECT_THAT(read.status.message(), HasSubstr("linear_acceleration"));
  EXPECT_GE(read.messages.size(), 2u);
}

TEST(Ros2BagSourceTest, DamagedDb3KeepsWhatIsBeforeTheDamage) {
  const std::string db3 =
      WriteRecording("truncated_bag", Ros2BagWriter::Format::kDb3) +
      "/truncated_bag_0.db3";
  const std::string copy = TempDir() + "truncated.db3";
  std::ifstream in(db3, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  const std::string original = bytes.str();
  for (const double fraction : {0.3, 0.6, 0.9}) {
    std::ofstream(copy, std::ios::binary | std::ios::trunc)
        << original.substr(0, static_cast<size_t>(original.size() * fraction));
    const ReadResult read = ReadAll(Options("rosbag2"), {copy});
    EXPECT_FALSE(read.status.ok()) << fraction;
    EXPECT_THAT(read.status.message(), HasSubstr(copy));
  }
  for (size_t i = 100; i < original.size(); i += 509) {
    std::string flipped = original;
    flipped[i] ^= 0x5a;
    std::ofstream(copy, std::ios::binary | std::ios::trunc) << flipped;
    const ReadResult read = ReadAll(Options("rosbag2"), {copy});
    if (!read.status.ok()) {
      EXPECT_THAT(read.status.message(), HasSubstr(copy));
    }
  }
}

}  // namespace
}  // namespace io
}  // namespace thermal_slam
