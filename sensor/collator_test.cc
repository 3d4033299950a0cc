#include "sensor/collator.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "gtest/gtest.h"

namespace thermal_slam {
namespace sensor {
namespace {

SensorMessage Odometry(const std::string& id, const double seconds) {
  OdometryData odometry;
  odometry.time = common::TimeFromSeconds(seconds);
  return SensorMessage{id, odometry};
}

SensorMessage Scan(const std::string& id, const double seconds) {
  LaserScan scan;
  scan.time = common::TimeFromSeconds(seconds);
  return SensorMessage{id, scan};
}

// A message of any kind of data, stamped 'seconds'.
template <typename Data>
SensorMessage Message(const std::string& id, const double seconds) {
  Data data;
  data.time = common::TimeFromSeconds(seconds);
  return SensorMessage{id, data};
}

proto::CollatorOptions Options(const int max_queue_size,
                               const double max_lag_seconds) {
  proto::CollatorOptions options;
  options.set_max_queue_size(max_queue_size);
  options.set_max_lag_seconds(max_lag_seconds);
  return options;
}

class CollatorTest : public ::testing::Test {
 protected:
  void Make(const proto::CollatorOptions& options,
            const std::vector<std::string>& expected) {
    auto collator = Collator::Create(
        options, expected,
        [this](SensorMessage message) { out_.push_back(std::move(message)); });
    ASSERT_TRUE(collator.ok()) << collator.status();
    collator_ = std::move(*collator);
  }
  std::vector<double> OutTimes() const {
    std::vector<double> times;
    // In milliseconds, so that 0.3 s survives the nanosecond round trip.
    for (const auto& m : out_) {
      times.push_back(std::round(common::ToSeconds(GetTime(m)) * 1e3) / 1e3);
    }
    return times;
  }
  std::vector<std::string> OutIds() const {
    std::vector<std::string> ids;
    for (const auto& m : out_) ids.push_back(m.sensor_id);
    return ids;
  }
  std::unique_ptr<Collator> collator_;
  std::vector<SensorMessage> out_;
};

TEST_F(CollatorTest, MergesStreamsInTimeOrder) {
  Make(Options(100, 100.), {"scan", "odom"});
  // The scan stream runs ahead of the odometry stream.
  for (double t : {0.0, 0.2, 0.4, 0.6}) collator_->AddMessage(Scan("scan", t));
  EXPECT_TRUE(out_.empty());  // nothing from "odom" yet: wait
  collator_->AddMessage(Odometry("odom", 0.1));
  // 0.0 and 0.1 are safe now; 0.2 must wait for the next odometry.
  EXPECT_EQ(OutTimes(), (std::vector<double>{0.0, 0.1}));
  for (double t : {0.3, 0.5, 0.7}) collator_->AddMessage(Odometry("odom", t));
  EXPECT_EQ(OutTimes(),
            (std::vector<double>{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6}));
  collator_->Flush();
  EXPECT_EQ(OutTimes(),
            (std::vector<double>{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7}));
  EXPECT_EQ(collator_->queued(), 0);
  EXPECT_EQ(collator_->counts().at("scan").dispatched, 4);
  EXPECT_EQ(collator_->counts().at("odom").dispatched, 4);
  EXPECT_TRUE(std::holds_alternative<LaserScan>(out_[0].data));
  EXPECT_TRUE(std::holds_alternative<OdometryData>(out_[1].data));
}

TEST_F(CollatorTest, OneSensorsEqualStampsKeepTheirOrder) {
  Make(Options(100, 100.), {"a"});
  collator_->AddMessage(Scan("a", 1.0));
  collator_->AddMessage(Odometry("a", 1.0));  // equal to its predecessor: kept
  collator_->Flush();
  ASSERT_EQ(out_.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<LaserScan>(out_[0].data));
  EXPECT_TRUE(std::holds_alternative<OdometryData>(out_[1].data));
}

// Equal stamps of different sensors go out by kind (IMU, odometry, scan,
// calibration, image), then by sensor id, in whatever order they arrived
// (each sensor waited for, so that the whole group is queued when it goes).
TEST_F(CollatorTest, EqualStampsOfSensorsGoOutInOneOrderWhateverTheArrival) {
  const std::vector<SensorMessage> messages = {
      Message<ThermalImage>("camera", 1.0),
      Message<CameraCalibration>("camera_info", 1.0),
      Scan("scan_b", 1.0),
      Scan("scan_a", 1.0),
      Odometry("odom", 1.0),
      Message<ImuData>("imu", 1.0),
  };
  const std::vector<std::string> expected = {"imu",    "odom",        "scan_a",
                                             "scan_b", "camera_info", "camera"};
  std::vector<int> arrival = {0, 1, 2, 3, 4, 5};
  int orders = 0;
  do {
    out_.clear();
    Make(Options(100, 100.),
         {"scan_a", "scan_b", "imu", "odom", "camera", "camera_info"});
    for (const int i : arrival) collator_->AddMessage(messages[i]);
    collator_->Flush();
    ASSERT_EQ(OutIds(), expected) << "arrival order " << orders;
    ++orders;
  } while (std::next_permutation(arrival.begin(), arrival.end()));
  EXPECT_EQ(orders, 720);
}

TEST_F(CollatorTest, ASensorWhoseNewestMessageIsNotOlderIsNotWaitedFor) {
  Make(Options(100, 100.), {"scan", "imu"});
  collator_->AddMessage(Scan("imu", 0.995));
  collator_->AddMessage(Scan("imu", 1.0));
  EXPECT_TRUE(out_.empty());  // "scan" has sent nothing yet
  collator_->AddMessage(Scan("scan", 1.0));
  // The IMU's queue is empty then, but its 1.0 went out: nothing older can
  // come from it, so the scan of 1.0 need not wait for the IMU's next one.
  EXPECT_EQ(OutIds(), (std::vector<std::string>{"imu", "imu", "scan"}));
  collator_->AddMessage(Scan("scan", 1.05));
  EXPECT_EQ(out_.size(), 3u);  // the IMU is behind 1.05: wait
  EXPECT_EQ(collator_->counts().at("imu").dispatched_without_waiting, 0);
}

TEST_F(CollatorTest, QueueIsBoundedWhenASensorIsSilent) {
  Make(Options(10, 1e6), {"scan", "imu"});
  for (int i = 0; i < 100; ++i) {
    collator_->AddMessage(Scan("scan", 0.1 * i));
    EXPECT_LE(collator_->queued(), 10);
  }
  EXPECT_EQ(collator_->queued(), 10);
  EXPECT_EQ(out_.size(), 90u);
  EXPECT_EQ(collator_->counts().at("imu").dispatched_without_waiting, 90);
  for (size_t i = 1; i < out_.size(); ++i) {
    EXPECT_LT(GetTime(out_[i - 1]), GetTime(out_[i]));
  }
}

TEST_F(CollatorTest, SilentSensorIsWaitedForAtMostMaxLag) {
  Make(Options(1000, 1.0), {"scan", "odom"});
  collator_->AddMessage(Scan("scan", 0.0));
  collator_->AddMessage(Scan("scan", 0.5));
  collator_->AddMessage(Scan("scan", 1.0));
  EXPECT_TRUE(out_.empty());  // 1.0 - 0.0 is not more than the lag
  collator_->AddMessage(Scan("scan", 1.25));
  EXPECT_EQ(OutTimes(), (std::vector<double>{0.0}));
  collator_->AddMessage(Scan("scan", 3.0));
  EXPECT_EQ(OutTimes(), (std::vector<double>{0.0, 0.5, 1.0, 1.25}));
  EXPECT_EQ(collator_->queued(), 1);
  collator_->Flush();
  EXPECT_EQ(out_.size(), 5u);
}

TEST_F(CollatorTest, LateMessageIsDroppedAndCounted) {
  Make(Options(1000, 1.0), {"scan", "odom"});
  for (double t : {0.0, 1.0, 2.0, 3.0}) collator_->AddMessage(Scan("scan", t));
  // Waited 1 s for "odom": 0.0, 1.0 went out.
  EXPECT_EQ(OutTimes(), (std::vector<double>{0.0, 1.0}));
  collator_->AddMessage(Odometry("odom", 0.5));  // too late
  collator_->AddMessage(Odometry("odom", 1.0));  // not older: kept
  collator_->AddMessage(Odometry("odom", 2.5));
  collator_->Flush();
  EXPECT_EQ(OutTimes(), (std::vector<double>{0.0, 1.0, 1.0, 2.0, 2.5, 3.0}));
  EXPECT_EQ(collator_->counts().at("odom").dropped_older_than_dispatched, 1);
  EXPECT_EQ(collator_->counts().at("odom").added, 2);
  EXPECT_EQ(collator_->counts().at("scan").dropped_older_than_dispatched, 0);
  // After Flush everything older than 3.0 is late too.
  collator_->AddMessage(Scan("scan", 2.9));
  EXPECT_EQ(collator_->counts().at("scan").dropped_older_than_dispatched, 1);
  EXPECT_EQ(out_.size(), 6u);
}

TEST_F(CollatorTest, OutOfOrderMessageOfOneSensorIsDropped) {
  Make(Options(1000, 100.), {"scan", "odom"});
  collator_->AddMessage(Scan("scan", 2.0));
  collator_->AddMessage(Scan("scan", 1.0));  // goes back within its own queue
  collator_->Flush();
  EXPECT_EQ(OutTimes(), (std::vector<double>{2.0}));
  EXPECT_EQ(collator_->counts().at("scan").dropped_out_of_order, 1);
}

TEST_F(CollatorTest, UnexpectedSensorsAreMergedButNotWaitedFor) {
  Make(Options(1000, 100.), {"scan"});
  collator_->AddMessage(Odometry("camera_info", 0.5));
  EXPECT_TRUE(out_.empty());  // "scan" has nothing yet
  collator_->AddMessage(Scan("scan", 1.0));
  // Only "scan" is expected and it has a message: everything can go.
  EXPECT_EQ(OutIds(), (std::vector<std::string>{"camera_info", "scan"}));
}

TEST(CollatorOptionsTest, BadOptionsAreRejected) {
  const auto callback = [](SensorMessage) {};
  EXPECT_FALSE(Collator::Create(Options(0, 1.), {"a"}, callback).ok());
  EXPECT_FALSE(Collator::Create(Options(10, 0.), {"a"}, callback).ok());
  EXPECT_FALSE(Collator::Create(Options(10, 1.), {"a"}, nullptr).ok());
  const auto status =
      Collator::Create(Options(-3, 1.), {"a"}, callback).status();
  EXPECT_NE(std::string(status.message()).find("collator.max_queue_size"),
            std::string::npos);
}

}  // namespace
}  // namespace sensor
}  // namespace thermal_slam
