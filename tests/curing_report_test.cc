// The curing report on a synthetic site: 2 walls, 360 points, 3 sessions.
// Checks points.csv and renders report.html in headless Chromium.

#include "thermal_slam/curing/curing_report.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "absl/strings/str_split.h"
#include "common/lua_configuration.h"
#include "glog/logging.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "opencv2/imgcodecs.hpp"
#include "opencv2/imgproc.hpp"
#include "tests/testing/run_program.h"
#include "thermal_slam/curing/points_csv.h"
#include "thermal_slam/curing/report_pdf.h"

namespace thermal_slam {
namespace {

using ::testing::HasSubstr;

proto::CuringOptions Options() {
  const common::ConfigurationFileResolver resolver(
      {std::string(THERMAL_SLAM_SOURCE_DIR) + "/configuration_files"});
  proto::CuringOptions options;
  const absl::Status status = common::LoadLuaConfigurationFromString(
      resolver,
      "include \"curing.lua\"\n"
      "CURING.pour.default_pour_time = \"2026-06-01T08:00:00Z\"\n"
      "CURING.pour.pour_time_by_wall = { [\"core B\"] = "
      "\"2026-06-01T20:00:00Z\" }\n"
      "return CURING",
      "test", &options);
  CHECK(status.ok()) << status;
  return options;
}

common::Time Hours(double h) {
  return common::TimeFromSeconds(1780300800. + 3600. * h);
}

// Wall 1 "north" (6 m x 2.5 m), wall 2 "core B" (3 m x 2.5 m), 0.25 m grid:
// 24 x 10 + 12 x 10 = 360 points. Sessions at 24, 48, 72 h. Temperatures: a
// warm core in the middle of each wall cooling over time; on "north" one corner
// drops below 5 degC in session 3 and one point is missing from session 2.
curing::SiteSeries MakeSite() {
  curing::SiteSeries site;
  site.site_name = "synthetic site";
  site.walls.resize(2);
  site.walls[0] = {1, "north", {0., 0.}, {6., 0.}, {0., 1.}, 0., 2.5};
  site.walls[1] = {2, "core B", {7., 1.}, {7., 4.}, {-1., 0.}, 0., 2.5};
  for (int s = 0; s < 3; ++s) {
    curing::Session session;
    session.id = s + 1;
    session.time = Hours(24. * (s + 1));
    session.state_path = "/data/session" + std::to_string(s + 1) + ".state";
    session.registration_rms_m = 0.02 * s;
    session.registration_fitness = s == 0 ? 1. : 0.93;
    if (s == 1) {  // anchored to two probes
      session.probes.push_back({2, {1., 0., 1.2}, 18.4, 21.6, 18.43});
      session.probes.push_back({3, {7., 2., 0.6}, 16.9, 20.0, 16.85});
    }
    site.sessions.push_back(session);
  }
  // Session 1's occupancy map (0.05 m pixels from (-1, -1)): free inside the
  // two walls' room, their faces occupied.
  cv::Mat grey(120, 200, CV_8UC1, cv::Scalar(205));
  const auto pixel = [](double x, double y) {
    return cv::Point(static_cast<int>((x + 1.) / 0.05),
                     static_cast<int>(119 - (y + 1.) / 0.05));
  };
  cv::rectangle(grey, pixel(0., 4.), pixel(7., 0.), cv::Scalar(254),
                cv::FILLED);
  cv::line(grey, pixel(0., -0.05), pixel(6., -0.05), cv::Scalar(0), 2);
  cv::line(grey, pixel(7.05, 1.), pixel(7.05, 4.), cv::Scalar(0), 2);
  std::vector<unsigned char> png;
  CHECK(cv::imencode(".png", grey, png));
  site.maps.push_back({1, 0.05, Eigen::Vector2d(-1., -1.),
                       std::string(png.begin(), png.end())});
  int64_t id = 1;
  for (const curing::Wall& wall : site.walls) {
    const double length = (wall.end - wall.start).norm();
    const Eigen::Vector2d along = (wall.end - wall.start).normalized();
    for (double u = 0.125; u < length; u += 0.25) {
      for (double v = 0.125; v < wall.height; v += 0.25) {
        curing::MeasurementPoint point;
        point.id = id++;
        point.wall_id = wall.id;
        point.u = u;
        point.v = v;
        const Eigen::Vector2d xy = wall.start + u * along;
        point.position = Eigen::Vector3d(xy.x(), xy.y(), v);
        const double r2 = std::pow((u - 0.5 * length) / length, 2) +
                          std::pow((v - 1.25) / 2.5, 2);
        for (int s = 0; s < 3; ++s) {
          if (wall.id == 1 && point.id == 5 && s == 1) continue;
          curing::Sample sample;
          sample.session_id = s + 1;
          sample.time = site.sessions[s].time + common::FromSeconds(point.id);
          sample.temperature =
              static_cast<float>(15. + (30. - 6. * s) * std::exp(-4. * r2));
          if (wall.id == 1 && u < 0.5 && v < 0.5 && s == 2) {
            sample.temperature = 3.f;
          }
          sample.standard_deviation = 0.3f;
          sample.num_views = 4;
          point.samples.push_back(sample);
        }
        site.points.push_back(point);
      }
    }
  }
  return site;
}

TEST(CuringReportTest, WritesCsvAndAReportThatRendersInChromium) {
  const curing::SiteSeries site = MakeSite();
  ASSERT_EQ(site.points.size(), 24u * 10u + 12u * 10u);
  const std::string dir = testing::MakeTemporaryDirectory("curing_report");
  const absl::Status status = curing::WriteCuringReport(site, Options(), dir);
  ASSERT_TRUE(status.ok()) << status;

  // points.csv: header, 3 rows per point but one missing sample.
  const std::string csv = testing::ReadFileOrEmpty(dir + "/points.csv");
  const std::vector<std::string> lines =
      absl::StrSplit(csv, '\n', absl::SkipEmpty());
  ASSERT_EQ(lines.size(), 1u + 3u * 360u - 1u);
  EXPECT_EQ(lines[0], curing::kPointsCsvHeader);
  // Point 1 on "north" at u = v = 0.125, first sample at 24 h after the pour:
  // ramp 20 degC -> T1 over 24 h; T1 = 15 + 30 exp(-4 (0.4792^2 + 0.45^2))
  // = 15 + 30 exp(-1.7285) = 20.33 degC (it is not in the cold corner at
  // 24 h); M = 24 h * ((20 + 20.33) / 2 + 10) = 723.9 degC h.
  const std::vector<std::string> first = absl::StrSplit(lines[1], ',');
  ASSERT_EQ(first.size(), 20u);
  EXPECT_EQ(first[0], "1");
  EXPECT_EQ(first[2], "\"north\"");
  EXPECT_EQ(first[3], "0.125");  // x
  EXPECT_EQ(first[5], "0.125");  // z
  EXPECT_EQ(first[8], "1");      // session
  EXPECT_EQ(first[9], "2026-06-02T08:00:01Z");
  EXPECT_NEAR(std::stod(first[10]), 24., 1e-3);
  EXPECT_NEAR(std::stod(first[11]), 20.33, 0.01);
  EXPECT_NEAR(std::stod(first[14]), 24., 1e-2);  // gap from the pour
  EXPECT_NEAR(std::stod(first[15]), 723.9, 0.2);
  // "core B" points are 12 h younger: hours since pour 12 at session 1.
  bool found_core = false;
  for (const std::string& line : lines) {
    if (line.find("\"core B\"") == std::string::npos) continue;
    const std::vector<std::string> f = absl::StrSplit(line, ',');
    EXPECT_NEAR(std::stod(f[10]), 12., 0.1);  // + id seconds
    found_core = true;
    break;
  }
  EXPECT_TRUE(found_core);

  const std::string html = testing::ReadFileOrEmpty(dir + "/report.html");
  EXPECT_THAT(html, HasSubstr("below minimum"));
  EXPECT_THAT(html, HasSubstr("core B"));
  // Session 2's probes and the residual each left.
  EXPECT_THAT(html, HasSubstr("<h3>Contact probes</h3>"));
  EXPECT_THAT(html, HasSubstr("<tr><td>2</td><td>3</td><td>(7.00, 2.00, "
                              "0.60)</td><td>16.90</td><td>20.00</td><td>"
                              "16.85</td><td>-0.05</td></tr>"));
  // In plain words: the alerts of the latest session and what to do, and
  // what the long gap of point 5 (missing from session 2) means.
  EXPECT_THAT(html, HasSubstr("<section id=\"actions\"><h2>What to do</h2>"));
  EXPECT_THAT(html, HasSubstr("<li><b>below minimum</b>: Below 5 °C"));
  EXPECT_THAT(html, HasSubstr("1 point had a gap between readings in the "
                              "past only (the longest 48 h)"));
  // The plan comes first, then the pour times (curing.lua here) and where
  // maturity counts from.
  EXPECT_LT(html.find("<section id=\"plan\">"),
            html.find("<section id=\"pour\">"));
  EXPECT_THAT(html, HasSubstr("Walls poured at different times. north: "
                              "2026-06-01T08:00:00Z (curing.lua); core B: "
                              "2026-06-01T20:00:00Z (curing.lua)."));
  // The readiness forecast: every point reached 5 MPa (within a day at
  // 15 degC and more), so both walls are ready; north had a cold corner
  // (below minimum) in its latest session: alert.
  EXPECT_THAT(html, HasSubstr("<section id=\"readiness\"><h2>Readiness: 5.0 "
                              "MPa</h2>"));
  EXPECT_THAT(html, HasSubstr(">alert</span>"));
  EXPECT_THAT(html, HasSubstr(">ready</span>"));
  const std::string forecast = testing::ReadFileOrEmpty(dir + "/forecast.csv");
  EXPECT_THAT(forecast, HasSubstr("1,\"north\",alert,240,240,240,1,"));
  EXPECT_THAT(forecast, HasSubstr("2,\"core B\",ready,120,120,120,1,"));
  const std::vector<std::string> point_rows =
      absl::StrSplit(testing::ReadFileOrEmpty(dir + "/forecast_points.csv"),
                     '\n', absl::SkipEmpty());
  EXPECT_EQ(point_rows.size(), 1u + 360u);
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg"));
  EXPECT_EQ(html.find("https://"), std::string::npos);

  // Headless Chromium: every image decodes.
  const testing::ProgramResult which =
      testing::RunCommand("command -v chromium");
  ASSERT_EQ(which.exit_code, 0)
      << "chromium is not installed: run scripts/install_dependencies.sh";
  const std::string flags =
      "--headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update "
      "--disable-sync --user-data-dir=" +
      dir + "/chromium-profile ";
  const std::string phone = "--window-size=412,2000 ";
  const testing::ProgramResult dom =
      testing::RunCommand("chromium " + flags + phone + "--dump-dom file://" +
                          dir + "/report.html");
  ASSERT_EQ(dom.exit_code, 0) << dom.output;
  // 2 walls x 3 images.
  EXPECT_THAT(dom.output, HasSubstr("data-images-total=\"6\""));
  EXPECT_THAT(dom.output, HasSubstr("data-images-decoded=\"6\""));
  // The site plan: each wall's line and number link to its section; nothing
  // is wider than the phone.
  EXPECT_THAT(dom.output, HasSubstr("data-plan-links=\"4\""));
  EXPECT_THAT(dom.output, HasSubstr("data-plan-targets=\"4\""));
  EXPECT_THAT(dom.output, HasSubstr("data-page-overflow=\"0\""));
  // Screenshots on a phone and a desktop.
  for (const std::string size : {"412,2000", "1280,1600"}) {
    const std::string png =
        dir + "/report_" + size.substr(0, size.find(',')) + ".png";
    const testing::ProgramResult shot = testing::RunCommand(
        "chromium " + flags + "--window-size=" + size + " --screenshot=" + png +
        " file://" + dir + "/report.html");
    ASSERT_EQ(shot.exit_code, 0) << shot.output;
    EXPECT_GT(std::filesystem::file_size(png), 10000u) << png;
  }

  // The 3D view (three.js inlined, no network): WebGL in headless Chromium
  // through SwiftShader; the page reads its first frame back and writes how
  // many pixels are not the background.
  EXPECT_THAT(html, HasSubstr("<section id=\"view3d\"><h2>3D view</h2>"));
  EXPECT_THAT(html, HasSubstr("360 of the 360 measurement points"));
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  const std::string webgl =
      "--headless --no-sandbox --use-gl=swiftshader "
      "--enable-unsafe-swiftshader --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update "
      "--disable-sync --virtual-time-budget=20000 --window-size=800,700 "
      "--user-data-dir=" +
      dir + "/chromium-webgl ";
  const std::string view_only = "'file://" + dir + "/report.html#view3d-only'";
  const testing::ProgramResult view =
      testing::RunCommand("chromium " + webgl + "--dump-dom " + view_only);
  ASSERT_EQ(view.exit_code, 0) << view.output;
  EXPECT_THAT(view.output, HasSubstr("data-webgl=\"ok\""));
  const size_t at = view.output.find("data-webgl-pixels=\"");
  ASSERT_NE(at, std::string::npos);
  EXPECT_GT(std::stoi(view.output.substr(at + 19)), 2000);
  // Pointing at a point shows its values.
  EXPECT_THAT(view.output, HasSubstr("data-webgl-hover=\"point "));
  EXPECT_THAT(view.output, ::testing::ContainsRegex(
                               "data-webgl-hover=\"point [0-9]+, [a-zA-Z ]+: "
                               "[0-9.]+ °C, [0-9]+ °C·h, [0-9.]+ MPa\""));
  const testing::ProgramResult view_shot = testing::RunCommand(
      "chromium " + webgl + "--screenshot=" + dir + "/view3d.png " + view_only);
  ASSERT_EQ(view_shot.exit_code, 0) << view_shot.output;
  EXPECT_GT(std::filesystem::file_size(dir + "/view3d.png"), 10000u);

  // Printed to PDF; its first page rendered back (poppler's pdftoppm) shows
  // the report, not a blank page.
  const absl::Status printed =
      curing::PrintReportToPdf(dir + "/report.html", dir + "/report.pdf");
  ASSERT_TRUE(printed.ok()) << printed;
  const testing::ProgramResult page =
      testing::RunCommand("pdftoppm -png -r 60 -f 1 -l 1 -singlefile " + dir +
                          "/report.pdf " + dir + "/page1");
  ASSERT_EQ(page.exit_code, 0)
      << page.output << " (pdftoppm: scripts/install_dependencies.sh)";
  const cv::Mat first_page = cv::imread(dir + "/page1.png");
  ASSERT_FALSE(first_page.empty());
  EXPECT_GT(first_page.cols, 400);  // A4 at 60 dpi: 496 x 702
  cv::Scalar mean, deviation;
  cv::meanStdDev(first_page, mean, deviation);
  EXPECT_GT(deviation[0], 20.) << "a blank first page";
}

TEST(CuringReportTest, StatusTable) {
  const std::string table = curing::FormatStatusTable(MakeSite(), Options());
  EXPECT_THAT(table, HasSubstr("site synthetic site: 2 walls, 360 points, 3 "
                               "sessions"));
  EXPECT_THAT(table, HasSubstr("north"));
  EXPECT_THAT(table, HasSubstr("core B"));
  proto::CuringOptions bad = Options();
  bad.mutable_pour()->set_default_pour_time("June");
  EXPECT_THAT(curing::FormatStatusTable(MakeSite(), bad),
              HasSubstr("error: pour.default_pour_time: \"June\""));
}

}  // namespace
}  // namespace thermal_slam
