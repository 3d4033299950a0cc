#include "thermal_slam/curing/view3d.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "thermal_slam/curing/curing_test_util.h"

namespace thermal_slam {
namespace curing {
namespace {

using testing::DefaultCuringOptions;
using ::testing::HasSubstr;
using testing::MakeSample;
using ::testing::Not;

// 'n' points on a 10 cm grid of one wall, each read once.
SiteSeries GridSite(int n) {
  SiteSeries site;
  site.walls.resize(1);
  site.walls[0].id = 1;
  site.walls[0].name = "wall \"A\"";
  site.sessions.resize(1);
  site.sessions[0].id = 1;
  site.sessions[0].time = testing::Hours(24.);
  for (int i = 0; i < n; ++i) {
    MeasurementPoint point;
    point.id = i + 1;
    point.wall_id = 1;
    point.u = 0.1 * (i % 100);
    point.v = 0.1 * (i / 100);
    point.position = Eigen::Vector3d(point.u, 0., point.v);
    point.samples = {MakeSample(1, 24., 15. + 0.01 * i)};
    site.points.push_back(point);
  }
  return site;
}

TEST(View3dTest, ThinsEvenlyAndEscapesTheScripts) {
  const SiteSeries site = GridSite(5000);  // 10 m x 5 m
  proto::CuringOptions options = DefaultCuringOptions();
  options.mutable_report()->set_view3d_max_points(1000);
  const auto analysis = AnalyseSite(site, options);
  ASSERT_TRUE(analysis.ok()) << analysis.status();
  const std::string html = View3dSection(
      site, *analysis, options, std::string("export const s = \"</script>\";"));
  // Voxels of 0.1, 0.125, ... m until at most 1000 remain: 0.2441 m voxels
  // keep 41 x 21 = 861 of the points.
  EXPECT_THAT(html, HasSubstr("861 of the 5000 measurement points"));
  EXPECT_THAT(html, HasSubstr("export const s = \"<\\/script>\";"));
  EXPECT_THAT(html, HasSubstr("\"wallNames\":[\"wall \\\"A\\\"\"]"));
  EXPECT_THAT(html, HasSubstr("\"key\":\"temperature\""));
  // One "</script" per script element: data, module, viewer.
  size_t closes = 0;
  for (size_t at = html.find("</script"); at != std::string::npos;
       at = html.find("</script", at + 1)) {
    ++closes;
  }
  EXPECT_EQ(closes, 3u);
}

TEST(View3dTest, WithoutThreeJsItSaysHowToInstallIt) {
  const SiteSeries site = GridSite(10);
  const auto analysis = AnalyseSite(site, DefaultCuringOptions());
  ASSERT_TRUE(analysis.ok());
  const std::string html =
      View3dSection(site, *analysis, DefaultCuringOptions(), std::nullopt);
  EXPECT_THAT(html, HasSubstr("run scripts/install_dependencies.sh"));
  EXPECT_THAT(html, Not(HasSubstr("<canvas")));
}

}  // namespace
}  // namespace curing
}  // namespace thermal_slam
