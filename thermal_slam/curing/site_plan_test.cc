#include "thermal_slam/curing/site_plan.h"

#include <cmath>

#include "common/math.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "opencv2/imgcodecs.hpp"

namespace thermal_slam {
namespace curing {
namespace {

using ::testing::HasSubstr;

SessionMap Map(int64_t session_id, int cols, int rows, Eigen::Vector2d origin,
               int occupied_col, int occupied_row) {
  cv::Mat grey(rows, cols, CV_8UC1, cv::Scalar(254));
  grey.at<uint8_t>(occupied_row, occupied_col) = 0;
  std::vector<unsigned char> png;
  EXPECT_TRUE(cv::imencode(".png", grey, png));
  return SessionMap{session_id, 0.1, origin,
                    std::string(png.begin(), png.end())};
}

uint8_t GreyAt(const SiteMapImage& map, const Eigen::Vector2d& site_point) {
  const Eigen::Vector2d p = map.ToImage(site_point);
  return map.grey.at<uint8_t>(static_cast<int>(std::floor(p.y())),
                              static_cast<int>(std::floor(p.x())));
}

// Walls from (0, 0) to (4, 0) and from (9, 0) to (10, 0). Session 1 is the
// site frame; session 2's map frame is turned by 90 degrees and 10 m along x.
SiteSeries TwoMapSite() {
  SiteSeries site;
  site.walls.resize(2);
  site.walls[0].id = 1;
  site.walls[0].name = "wall 1";
  site.walls[0].end = Eigen::Vector2d(4., 0.);
  site.walls[0].normal = Eigen::Vector2d(0., 1.);
  site.walls[1].id = 2;
  site.walls[1].name = "wall 2";
  site.walls[1].start = Eigen::Vector2d(9., 0.);
  site.walls[1].end = Eigen::Vector2d(10., 0.);
  site.walls[1].normal = Eigen::Vector2d(0., 1.);
  site.sessions.resize(2);
  site.sessions[0].id = 1;
  site.sessions[1].id = 2;
  site.sessions[1].site_from_session_translation = Eigen::Vector2d(10., 0.);
  site.sessions[1].site_from_session_yaw = 0.5 * common::kPi;
  // Session 1: 4 m x 2 m from (-1, -1); occupied pixel (5, 19), centre
  // (-1 + 0.55, -1 + 0.05) = (-0.45, -0.95).
  site.maps.push_back(Map(1, 40, 20, Eigen::Vector2d(-1., -1.), 5, 19));
  // Session 2: 1 m x 1 m from (0, 0); occupied pixel (2, 9), centre
  // (0.25, 0.05) -> site (10 - 0.05, 0.25).
  site.maps.push_back(Map(2, 10, 10, Eigen::Vector2d(0., 0.), 2, 9));
  return site;
}

TEST(SitePlanTest, PlacesEverySessionsMapInTheSiteFrame) {
  const auto map = ComposeSiteMap(TwoMapSite(), 1000);
  ASSERT_TRUE(map.ok()) << map.status();
  // The walls span x 0..10 at y 0; 1.5 m margin; 0.1 m pixels.
  EXPECT_NEAR(map->resolution, 0.1, 1e-9);
  EXPECT_EQ(map->grey.cols, 130);
  EXPECT_EQ(map->grey.rows, 30);
  EXPECT_EQ(GreyAt(*map, Eigen::Vector2d(-0.45, -0.95)), 0);
  EXPECT_EQ(GreyAt(*map, Eigen::Vector2d(9.95, 0.25)), 0);
  EXPECT_EQ(GreyAt(*map, Eigen::Vector2d(9.95, 0.85)), 254);
  EXPECT_EQ(GreyAt(*map, Eigen::Vector2d(1.05, 0.05)), 254);
  EXPECT_EQ(GreyAt(*map, Eigen::Vector2d(6.05, 0.05)), 205);  // between them

  // Shrunk to 65 px: 0.2 m pixels, the occupied pixel darkens its area.
  const auto small = ComposeSiteMap(TwoMapSite(), 65);
  ASSERT_TRUE(small.ok());
  EXPECT_EQ(small->grey.cols, 65);
  EXPECT_NEAR(small->resolution, 0.2, 1e-9);
  EXPECT_LT(GreyAt(*small, Eigen::Vector2d(9.95, 0.25)), 254);

  // Without walls the maps give the extent: x -1..10, y -1..1.
  SiteSeries no_walls = TwoMapSite();
  no_walls.walls.clear();
  const auto maps_only = ComposeSiteMap(no_walls, 1000);
  ASSERT_TRUE(maps_only.ok());
  EXPECT_EQ(maps_only->grey.cols, 140);
  EXPECT_EQ(maps_only->grey.rows, 50);
}

TEST(SitePlanTest, WallsAreNumberedColouredLinks) {
  SiteForecast forecast;
  forecast.required_strength = "5.0 MPa";
  forecast.walls.resize(2);
  forecast.walls[0].wall_id = 1;
  forecast.walls[0].status = WallStatus::kAtRisk;
  forecast.walls[0].reason = "it may be <late>";
  forecast.walls[1].wall_id = 2;
  forecast.walls[1].status = WallStatus::kReady;
  const auto html = SitePlanHtml(TwoMapSite(), forecast, 1000);
  ASSERT_TRUE(html.ok()) << html.status();
  EXPECT_THAT(*html, HasSubstr("<svg class=\"plan\" viewBox=\"0 0 130 30\""));
  EXPECT_THAT(*html, HasSubstr("href=\"data:image/png;base64,"));
  // The wall from (0, 0) to (4, 0): image x 15..55 at y 15.
  EXPECT_THAT(*html, HasSubstr("<a class=\"plan-wall\" href=\"#wall-1\">"
                               "<title>1 wall 1: at risk (it may be "
                               "&lt;late&gt;)</title><line x1=\"15.0\" "
                               "y1=\"15.0\" x2=\"55.0\" y2=\"15.0\" "
                               "stroke=\"#f08c00\""));
  EXPECT_THAT(*html, HasSubstr(">1</text></a>"));
  EXPECT_THAT(*html, HasSubstr("at risk: 1"));
  EXPECT_THAT(*html, HasSubstr("ready: 1"));
  EXPECT_THAT(*html, HasSubstr(">2</text></a>"));

  SiteSeries broken = TwoMapSite();
  broken.maps[1].png = "not a png";
  EXPECT_THAT(std::string(ComposeSiteMap(broken, 1000).status().message()),
              HasSubstr("map of session 2 does not decode"));
}

}  // namespace
}  // namespace curing
}  // namespace thermal_slam
