#include "sensor/simulation/scenario.h"

#include <filesystem>
#include <fstream>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace thermal_slam {
namespace sensor {
namespace simulation {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string kShipped =
    std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files";

common::ConfigurationFileResolver Shipped() {
  return common::ConfigurationFileResolver({kShipped});
}

TEST(ScenarioTest, ShippedScenariosLoadAndMeetTheirBrief) {
  const absl::StatusOr<proto::SimulationOptions> site =
      LoadScenario(Shipped(), "site_floor");
  ASSERT_TRUE(site.ok()) << site.status();
  EXPECT_EQ(site->name(), "site_floor");
  EXPECT_GE(site->duration_s(), 300.);
  EXPECT_GE(site->site().columns_size(), 1);
  EXPECT_GE(site->site().obstacles_size(), 1);
  int doors = 0, windows = 0;
  for (const auto& wall : site->site().walls()) {
    for (const auto& opening : wall.openings()) {
      (opening.kind() == proto::SimOpeningOptions::DOOR ? doors : windows)++;
    }
  }
  EXPECT_GE(doors, 2);
  EXPECT_GE(windows, 2);

  const absl::StatusOr<proto::SimulationOptions> corridor =
      LoadScenario(Shipped(), "corridor");
  ASSERT_TRUE(corridor.ok()) << corridor.status();
  for (const auto& wall : corridor->site().walls()) {
    EXPECT_EQ(wall.openings_size(), 0) << wall.name();
  }
  // The same corridor, thermally flat.
  const absl::StatusOr<proto::SimulationOptions> flat =
      LoadScenario(Shipped(), "corridor_flat");
  ASSERT_TRUE(flat.ok()) << flat.status();
  ASSERT_EQ(flat->site().walls_size(), corridor->site().walls_size());
  for (const auto& wall : flat->site().walls()) {
    EXPECT_EQ(wall.pour_offset_hours(), 0.) << wall.name();
  }
  EXPECT_EQ(flat->temperature().texture_amplitude(), 0.);
  EXPECT_EQ(flat->temperature().patches_size(), 0);
  EXPECT_GT(corridor->temperature().patches_size(), 0);
  EXPECT_EQ(flat->trajectory().waypoints_size(),
            corridor->trajectory().waypoints_size());
  const absl::StatusOr<proto::SimulationOptions> large =
      LoadScenario(Shipped(), "large_site");
  ASSERT_TRUE(large.ok()) << large.status();
  EXPECT_GE(large->duration_s(), 1800.);
}

TEST(ScenarioTest, DefaultsMatchSimRobot) {
  const absl::StatusOr<proto::SimulationOptions> site =
      LoadScenario(Shipped(), "site_floor");
  ASSERT_TRUE(site.ok()) << site.status();
  EXPECT_EQ(site->topics().laser(), "/scan");
  EXPECT_EQ(site->topics().imu(), "/imu");
  EXPECT_EQ(site->topics().thermal_image(), "/thermal/image_raw");
  EXPECT_EQ(site->topics().thermal_camera_info(), "/thermal/camera_info");
  EXPECT_DOUBLE_EQ(site->laser().height_above_floor(), 0.40);
  EXPECT_DOUBLE_EQ(site->site().ceiling().height(), 3.00);
  EXPECT_DOUBLE_EQ(site->thermal_camera().laser_from_camera().translation().x(),
                   0.05);
  EXPECT_DOUBLE_EQ(site->thermal_camera().laser_from_camera().translation().z(),
                   0.10);
  EXPECT_EQ(site->thermal_camera().width(), 160);
  EXPECT_EQ(site->thermal_camera().height(), 120);
}

class UserScenarioTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& name, const std::string& body) {
    const std::filesystem::path directory =
        std::filesystem::path(::testing::TempDir()) / "scenario_test";
    std::filesystem::create_directories(directory);
    const std::string path = (directory / name).string();
    std::ofstream(path)
        << "include \"scenarios/scenario_defaults.lua\"\n"
        << "scenario = SCENARIO\n"
        << "scenario.trajectory.waypoints = { P(1, 1), P(5, 1) }\n"
        << body << "\nreturn scenario\n";
    return path;
  }
};

TEST_F(UserScenarioTest, LoadsAUserFileByPath) {
  const std::string path =
      Write("mine.lua", "scenario.site.walls = { WALL(0, 0, 10, 0) }");
  const absl::StatusOr<proto::SimulationOptions> options =
      LoadScenario(Shipped(), path);
  ASSERT_TRUE(options.ok()) << options.status();
  EXPECT_EQ(options->site().walls_size(), 1);
}

TEST_F(UserScenarioTest, OpeningOutsideItsWallIsAnError) {
  const std::string path =
      Write("bad_opening.lua",
            "scenario.site.walls = { WALL(0, 0, 4, 0, { DOOR(3.5) }) }");
  const absl::StatusOr<proto::SimulationOptions> options =
      LoadScenario(Shipped(), path);
  ASSERT_FALSE(options.ok());
  EXPECT_THAT(options.status().message(),
              AllOf(HasSubstr("bad_opening.lua"),
                    HasSubstr("site.walls[1].openings[1].offset + width")));
}

TEST_F(UserScenarioTest, OverlappingOpeningsAreAnError) {
  const std::string path = Write(
      "overlap.lua",
      "scenario.site.walls = { WALL(0, 0, 10, 0, { DOOR(1), DOOR(1.5) }) }");
  const absl::StatusOr<proto::SimulationOptions> options =
      LoadScenario(Shipped(), path);
  ASSERT_FALSE(options.ok());
  EXPECT_THAT(options.status().message(), HasSubstr("site.walls[1].openings"));
}

TEST_F(UserScenarioTest, TypoNamesTheKey) {
  const std::string path = Write("typo.lua", "scenario.laser.num_beam = 3");
  const absl::StatusOr<proto::SimulationOptions> options =
      LoadScenario(Shipped(), path);
  ASSERT_FALSE(options.ok());
  EXPECT_THAT(options.status().message(),
              AllOf(HasSubstr("num_beam"), HasSubstr("did you mean")));
}

TEST_F(UserScenarioTest, BadProbabilityIsAnError) {
  const std::string path =
      Write("probability.lua", "scenario.laser.dropout_probability = 1.5");
  const absl::StatusOr<proto::SimulationOptions> options =
      LoadScenario(Shipped(), path);
  ASSERT_FALSE(options.ok());
  EXPECT_THAT(
      options.status().message(),
      AllOf(HasSubstr("laser.dropout_probability"), HasSubstr("[0, 1]")));
}

TEST(ScenarioTest, UnknownScenarioListsPathsTried) {
  const absl::StatusOr<proto::SimulationOptions> options =
      LoadScenario(Shipped(), "no_such_site");
  ASSERT_FALSE(options.ok());
  EXPECT_THAT(options.status().message(),
              HasSubstr("scenarios/no_such_site.lua"));
}

}  // namespace
}  // namespace simulation
}  // namespace sensor
}  // namespace thermal_slam
