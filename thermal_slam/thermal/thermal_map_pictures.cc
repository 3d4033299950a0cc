#include "thermal_slam/thermal/thermal_map_pictures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "absl/strings/str_format.h"
#include "common/colour_map.h"
#include "common/math.h"
#include "opencv2/imgproc.hpp"

namespace thermal_slam {
namespace thermal {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A 20 m wall is at least 800 px wide; very long walls stop growing here.
constexpr double kMinPixelsPerMetre = 40.;
constexpr int kMaxImageWidth = 4000;
// Cells between extruded rows (or voxel columns) this close are filled; a
// wider hole is real (an opening, a part no camera saw).
constexpr int kMaxFillCells = 3;
// Layout (pixels).
constexpr int kLineHeight = 20;
constexpr int kTitleLines = 2;
constexpr int kAxisMargin = 58;    // left of the wall, for the height axis
constexpr int kBottomMargin = 46;  // below it, for the axis along it
constexpr int kColourBarArea = 96;
constexpr int kColourBarWidth = 18;
constexpr int kMinPlotHeight = 160;
constexpr double kTopViewMargin = 1.;  // m around the points
constexpr double kTopViewBin = 0.25;   // m, along a wall in the top view
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kNoData(200, 200, 200);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kFontScale = 0.45;

cv::Scalar Bgr(double celsius, const proto::ThermalOutputOptions& options) {
  const std::array<uint8_t, 3> rgb = common::ColourOf(
      celsius, options.colour_scale_min(), options.colour_scale_max());
  return cv::Scalar(rgb[2], rgb[1], rgb[0]);
}

int TextWidth(const std::string& text) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, kFontScale, 1, &baseline).width;
}

void Text(cv::Mat* canvas, const std::string& text, cv::Point at) {
  cv::putText(*canvas, text, at, kFont, kFontScale, kBlack, 1, cv::LINE_AA);
}

// Text centred on x.
void CentredText(cv::Mat* canvas, const std::string& text, cv::Point at) {
  Text(canvas, text, cv::Point(at.x - TextWidth(text) / 2, at.y));
}

// "deg C" the way a reader writes it: a small ring, then C.
void Celsius(cv::Mat* canvas, cv::Point at) {
  cv::circle(*canvas, cv::Point(at.x + 2, at.y - 8), 2, kBlack, 1, cv::LINE_AA);
  Text(canvas, "C", cv::Point(at.x + 6, at.y));
}

// 1, 2 or 5 times a power of ten, giving about 'ticks' ticks over 'span'.
double NiceStep(double span, int ticks) {
  const double raw = std::max(span, 1e-6) / ticks;
  const double power = std::pow(10., std::floor(std::log10(raw)));
  for (const double m : {1., 2., 5.}) {
    if (m * power >= raw) return m * power;
  }
  return 10. * power;
}

std::string Number(double value, double step) {
  return step >= 1. ? absl::StrFormat("%.0f", value)
                    : absl::StrFormat("%.1f", value);
}

// The colour bar right of the plot, from max (top) to min (bottom), its ticks
// labelled in degrees Celsius.
void DrawColourBar(cv::Mat* canvas, int x, int top, int height,
                   const proto::ThermalOutputOptions& options) {
  const double min = options.colour_scale_min();
  const double max = options.colour_scale_max();
  for (int y = 0; y < height; ++y) {
    const double t = max - (max - min) * y / std::max(1, height - 1);
    cv::line(*canvas, cv::Point(x, top + y),
             cv::Point(x + kColourBarWidth - 1, top + y), Bgr(t, options));
  }
  cv::rectangle(*canvas, cv::Rect(x, top, kColourBarWidth, height), kBlack);
  const double step = NiceStep(max - min, 4);
  for (double t = std::ceil(min / step) * step; t <= max + 1e-9; t += step) {
    const int y =
        top +
        static_cast<int>(std::lround((max - t) / (max - min) * (height - 1)));
    cv::line(*canvas, cv::Point(x + kColourBarWidth, y),
             cv::Point(x + kColourBarWidth + 4, y), kBlack);
    const std::string label = Number(t, step);
    Text(canvas, label, cv::Point(x + kColourBarWidth + 7, y + 5));
    Celsius(canvas,
            cv::Point(x + kColourBarWidth + 9 + TextWidth(label), y + 5));
  }
}

// Fills the NaN cells of each row ('rows' false: each column) that lie
// between two values at most kMaxFillCells + 1 apart, linearly.
void FillShortGaps(cv::Mat* grid, bool rows) {
  const int lines = rows ? grid->rows : grid->cols;
  const int length = rows ? grid->cols : grid->rows;
  const auto at = [&](int line, int k) -> double& {
    return rows ? grid->at<double>(line, k) : grid->at<double>(k, line);
  };
  for (int line = 0; line < lines; ++line) {
    int last = -1;  // the last filled cell
    for (int k = 0; k < length; ++k) {
      if (std::isnan(at(line, k))) continue;
      if (last >= 0 && k - last > 1 && k - last <= kMaxFillCells + 1) {
        for (int j = last + 1; j < k; ++j) {
          const double f = static_cast<double>(j - last) / (k - last);
          at(line, j) = at(line, last) + f * (at(line, k) - at(line, last));
        }
      }
      last = k;
    }
  }
}

// The wall's cells: mean temperature per (height, along) cell, NaN where no
// point fell, then the short gaps filled. Row r's centre is at z_top - r *
// resolution.
struct WallCells {
  cv::Mat grid;  // CV_64FC1, row 0 at the top
  double z_top = 0.;
  double z_bottom = 0.;
};

// The heights of the rows the extrusion made, modulo 'resolution': their
// circular mean. Cells centred on the rows take each row whole even where
// the fused voxels' heights wander by a centimetre or two; cells on any other
// lattice split some rows and leave stripes of empty cells.
double RowPhase(const WallFace& wall,
                const std::vector<ThermalMapPoint>& points, double resolution) {
  double sine = 0., cosine = 0.;
  for (const int i : wall.points) {
    const double angle = 2. * common::kPi * points[i].position.z() / resolution;
    sine += std::sin(angle);
    cosine += std::cos(angle);
  }
  return std::atan2(sine, cosine) / (2. * common::kPi) * resolution;
}

WallCells MakeWallCells(const WallFace& wall,
                        const std::vector<ThermalMapPoint>& points,
                        double resolution) {
  const double phase = RowPhase(wall, points, resolution);
  const auto row_of = [&](double z) {
    return static_cast<int>(std::lround((z - phase) / resolution));
  };
  int k_min = std::numeric_limits<int>::max();
  int k_max = std::numeric_limits<int>::lowest();
  for (const int i : wall.points) {
    k_min = std::min(k_min, row_of(points[i].position.z()));
    k_max = std::max(k_max, row_of(points[i].position.z()));
  }
  const Eigen::Vector2d tangent = (wall.end - wall.start).normalized();
  const int width =
      static_cast<int>(std::ceil((wall.end - wall.start).norm() / resolution)) +
      1;
  const int height = k_max - k_min + 1;
  cv::Mat sum(height, width, CV_64FC1, cv::Scalar(0.));
  cv::Mat count(height, width, CV_32SC1, cv::Scalar(0));
  for (const int i : wall.points) {
    const ThermalMapPoint& p = points[i];
    const double u =
        tangent.dot(p.position.head<2>().cast<double>() - wall.start);
    const int x =
        std::clamp(static_cast<int>(std::lround(u / resolution)), 0, width - 1);
    const int y = k_max - row_of(p.position.z());
    sum.at<double>(y, x) += p.temperature;
    ++count.at<int>(y, x);
  }
  WallCells cells;
  cells.grid = cv::Mat(height, width, CV_64FC1, cv::Scalar(kNaN));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const int n = count.at<int>(y, x);
      if (n > 0) cells.grid.at<double>(y, x) = sum.at<double>(y, x) / n;
    }
  }
  FillShortGaps(&cells.grid, /*rows=*/false);  // between extruded rows first
  FillShortGaps(&cells.grid, /*rows=*/true);
  cells.z_top = phase + k_max * resolution;
  cells.z_bottom = phase + k_min * resolution;
  return cells;
}

// The axis along the wall under the plot: ticks every nice step of metres.
void DrawAlongAxis(cv::Mat* canvas, cv::Point origin, double length_m,
                   double pixels_per_metre) {
  const int right = origin.x + static_cast<int>(length_m * pixels_per_metre);
  cv::line(*canvas, origin, cv::Point(right, origin.y), kBlack);
  const double step = NiceStep(length_m, std::max(2, (right - origin.x) / 90));
  for (double u = 0.; u <= length_m + 1e-9; u += step) {
    const int x =
        origin.x + static_cast<int>(std::lround(u * pixels_per_metre));
    cv::line(*canvas, cv::Point(x, origin.y), cv::Point(x, origin.y + 5),
             kBlack);
    CentredText(canvas, Number(u, step), cv::Point(x, origin.y + 19));
  }
  CentredText(canvas, "along the wall from its start (m)",
              cv::Point((origin.x + right) / 2, origin.y + 38));
}

// The height axis left of the plot (z in the map frame, m).
void DrawHeightAxis(cv::Mat* canvas, cv::Point bottom, double z_min,
                    double z_max, double pixels_per_metre) {
  const int top =
      bottom.y - static_cast<int>((z_max - z_min) * pixels_per_metre);
  cv::line(*canvas, cv::Point(bottom.x, top), bottom, kBlack);
  const double step = NiceStep(z_max - z_min, 4);
  for (double z = std::ceil(z_min / step) * step; z <= z_max + 1e-9;
       z += step) {
    const int y = bottom.y -
                  static_cast<int>(std::lround((z - z_min) * pixels_per_metre));
    cv::line(*canvas, cv::Point(bottom.x - 5, y), cv::Point(bottom.x, y),
             kBlack);
    const std::string label = Number(z, step);
    Text(canvas, label, cv::Point(bottom.x - 8 - TextWidth(label), y + 5));
  }
  Text(canvas, "z (m)", cv::Point(4, top - 6));
}

// A blank canvas with the title lines on top.
cv::Mat TitledCanvas(int width, int height,
                     const std::vector<std::string>& title) {
  int title_width = 0;
  for (const std::string& line : title) {
    title_width = std::max(title_width, TextWidth(line) + 12);
  }
  cv::Mat canvas(height, std::max(width, title_width), CV_8UC3, kWhite);
  for (size_t k = 0; k < title.size(); ++k) {
    Text(&canvas, title[k],
         cv::Point(6, static_cast<int>(k + 1) * kLineHeight - 4));
  }
  return canvas;
}

// The map's grey for an occupancy value: walls dark, free white, unknown
// light grey (the coloured walls stand out on all three).
uint8_t MapGrey(uint8_t value) {
  if (value == 205) return 228;
  if (value >= 254) return 255;
  return static_cast<uint8_t>(110 + 145 * value / 254);
}

}  // namespace

cv::Mat RenderWallElevation(const WallFace& wall, int number,
                            const std::vector<ThermalMapPoint>& points,
                            const proto::ThermalOutputOptions& options) {
  const double resolution = options.elevation_resolution();
  double z_min = std::numeric_limits<double>::max();
  double z_max = std::numeric_limits<double>::lowest();
  for (const int i : wall.points) {
    z_min = std::min(z_min, static_cast<double>(points[i].position.z()));
    z_max = std::max(z_max, static_cast<double>(points[i].position.z()));
  }
  const WallCells cells = MakeWallCells(wall, points, resolution);
  const cv::Mat& grid = cells.grid;
  // An integer number of pixels per cell (crisp cells): at least 40 px/m
  // and kMinPlotHeight tall, unless that makes a long wall too wide.
  int scale = std::max(
      {1, static_cast<int>(std::ceil(kMinPixelsPerMetre * resolution - 1e-9)),
       (kMinPlotHeight + grid.rows - 1) / grid.rows});
  while (scale > 1 && grid.cols * scale > kMaxImageWidth) --scale;
  cv::Mat plot(grid.rows * scale, grid.cols * scale, CV_8UC3, kNoData);
  for (int y = 0; y < grid.rows; ++y) {
    for (int x = 0; x < grid.cols; ++x) {
      const double t = grid.at<double>(y, x);
      if (std::isnan(t)) continue;
      plot(cv::Rect(x * scale, y * scale, scale, scale)).setTo(Bgr(t, options));
    }
  }
  const double pixels_per_metre = scale / resolution;
  const double length = (wall.end - wall.start).norm();
  const std::vector<std::string> title = {
      absl::StrFormat("wall %d: (%.1f, %.1f) -> (%.1f, %.1f) m, %.1f m long",
                      number, wall.start.x(), wall.start.y(), wall.end.x(),
                      wall.end.y(), length),
      absl::StrFormat("height %.2f to %.2f m, %d map points; grey: no value",
                      z_min, z_max, static_cast<int>(wall.points.size()))};
  const int top = kTitleLines * kLineHeight + 24;
  cv::Mat canvas = TitledCanvas(kAxisMargin + plot.cols + kColourBarArea,
                                top + plot.rows + kBottomMargin, title);
  plot.copyTo(canvas(cv::Rect(kAxisMargin, top, plot.cols, plot.rows)));
  // The axes run between cell centres: they start half a cell inside.
  const int half_cell = scale / 2;
  DrawAlongAxis(&canvas,
                cv::Point(kAxisMargin + half_cell, top + plot.rows + 2), length,
                pixels_per_metre);
  DrawHeightAxis(&canvas,
                 cv::Point(kAxisMargin - 2, top + plot.rows - 1 - half_cell),
                 cells.z_bottom, cells.z_top, pixels_per_metre);
  DrawColourBar(&canvas, kAxisMargin + plot.cols + 14, top,
                std::max(plot.rows, 100), options);
  return canvas;
}

cv::Mat RenderTopView(const std::vector<ThermalMapPoint>& points,
                      const std::vector<WallFace>& walls,
                      const proto::ThermalOutputOptions& options,
                      const OccupancyImage* occupancy) {
  const double resolution = options.top_view_resolution();
  Eigen::Vector2d min = Eigen::Vector2d::Constant(0.);
  Eigen::Vector2d max = Eigen::Vector2d::Constant(1.);
  if (!points.empty()) {
    min = max = points.front().position.head<2>().cast<double>();
    for (const ThermalMapPoint& p : points) {
      min = min.cwiseMin(p.position.head<2>().cast<double>());
      max = max.cwiseMax(p.position.head<2>().cast<double>());
    }
  }
  min -= Eigen::Vector2d::Constant(kTopViewMargin);
  max += Eigen::Vector2d::Constant(kTopViewMargin);
  const int width =
      static_cast<int>(std::ceil((max.x() - min.x()) / resolution));
  const int height =
      static_cast<int>(std::ceil((max.y() - min.y()) / resolution));
  const auto to_pixel = [&](const Eigen::Vector2d& p) {
    return cv::Point(
        static_cast<int>(std::floor((p.x() - min.x()) / resolution)),
        static_cast<int>(std::floor((max.y() - p.y()) / resolution)));
  };
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(228, 228, 228));
  if (occupancy != nullptr && !occupancy->pixels.empty()) {
    for (int r = 0; r < height; ++r) {
      for (int c = 0; c < width; ++c) {
        const cv::Point m = occupancy->ToPixel(
            min + resolution * Eigen::Vector2d(c + 0.5, height - r - 0.5));
        if (m.x < 0 || m.y < 0 || m.x >= occupancy->pixels.cols ||
            m.y >= occupancy->pixels.rows) {
          continue;
        }
        const uint8_t g = MapGrey(occupancy->pixels.at<uint8_t>(m.y, m.x));
        image.at<cv::Vec3b>(r, c) = cv::Vec3b(g, g, g);
      }
    }
  }
  // Every map point's cell (columns and short pieces included), mean over
  // the height.
  cv::Mat sum(height, width, CV_64FC1, cv::Scalar(0.));
  cv::Mat count(height, width, CV_32SC1, cv::Scalar(0));
  for (const ThermalMapPoint& p : points) {
    const cv::Point q = to_pixel(p.position.head<2>().cast<double>());
    if (q.x < 0 || q.y < 0 || q.x >= width || q.y >= height) continue;
    sum.at<double>(q.y, q.x) += p.temperature;
    ++count.at<int>(q.y, q.x);
  }
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const int n = count.at<int>(y, x);
      if (n == 0) continue;
      cv::circle(image, cv::Point(x, y), 1,
                 Bgr(sum.at<double>(y, x) / n, options), cv::FILLED);
    }
  }
  // The walls: thick lines coloured by the mean temperature of each stretch.
  const int thickness =
      std::max(5, static_cast<int>(std::lround(0.25 / resolution)));
  for (const WallFace& wall : walls) {
    const double length = (wall.end - wall.start).norm();
    const Eigen::Vector2d tangent = (wall.end - wall.start) / length;
    const int bins =
        std::max(1, static_cast<int>(std::ceil(length / kTopViewBin)));
    std::vector<double> bin_sum(bins, 0.);
    std::vector<int> bin_count(bins, 0);
    for (const int i : wall.points) {
      const double u =
          tangent.dot(points[i].position.head<2>().cast<double>() - wall.start);
      const int b = std::clamp(static_cast<int>(u / kTopViewBin), 0, bins - 1);
      bin_sum[b] += points[i].temperature;
      ++bin_count[b];
    }
    for (int b = 0; b < bins; ++b) {
      if (bin_count[b] == 0) continue;
      const Eigen::Vector2d a = wall.start + tangent * (b * kTopViewBin);
      const Eigen::Vector2d e =
          wall.start + tangent * std::min(length, (b + 1) * kTopViewBin);
      cv::line(image, to_pixel(a), to_pixel(e),
               Bgr(bin_sum[b] / bin_count[b], options), thickness, cv::LINE_8);
    }
  }
  // Numbers on the room side of each wall, like the elevation files.
  for (size_t w = 0; w < walls.size(); ++w) {
    const Eigen::Vector2d middle = 0.5 * (walls[w].start + walls[w].end);
    const cv::Point at =
        to_pixel(middle + walls[w].normal * (0.25 + 12. * resolution));
    const std::string label = absl::StrFormat("%d", static_cast<int>(w) + 1);
    const int radius = std::max(8, TextWidth(label) / 2 + 4);
    cv::circle(image, at, radius, kWhite, cv::FILLED, cv::LINE_AA);
    cv::circle(image, at, radius, kBlack, 1, cv::LINE_AA);
    CentredText(&image, label, cv::Point(at.x, at.y + 5));
  }

  const std::vector<std::string> title = {
      absl::StrFormat("thermal map from above: x %.1f..%.1f m, y %.1f..%.1f m",
                      min.x(), max.x(), min.y(), max.y()),
      absl::StrFormat(
          "walls (thick) coloured by their mean temperature over "
          "the height, numbered as thermal_walls/wall_NN.png; grey: "
          "the laser map")};
  const int top = kTitleLines * kLineHeight + 8;
  cv::Mat canvas =
      TitledCanvas(width + kColourBarArea, top + height + 34, title);
  image.copyTo(canvas(cv::Rect(0, top, width, height)));
  // A scale bar of a nice length (about a fifth of the width) below.
  const double bar = NiceStep(0.2 * (max.x() - min.x()), 1);
  const int bar_y = top + height + 14;
  cv::line(
      canvas, cv::Point(10, bar_y),
      cv::Point(10 + static_cast<int>(std::lround(bar / resolution)), bar_y),
      kBlack, 3);
  Text(&canvas, absl::StrFormat("%g m", bar),
       cv::Point(18 + static_cast<int>(std::lround(bar / resolution)),
                 bar_y + 5));
  DrawColourBar(&canvas, width + 14, top, std::max(100, height - 20), options);
  return canvas;
}

}  // namespace thermal
}  // namespace thermal_slam
