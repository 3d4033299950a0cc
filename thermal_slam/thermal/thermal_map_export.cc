#include "thermal_slam/thermal/thermal_map_export.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "io/atomic_file.h"
#include "io/image_writer.h"
#include "io/ply_writer.h"
#include "opencv2/imgproc.hpp"

namespace thermal_slam {
namespace thermal {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Layout of the pictures (pixels).
constexpr int kColourBarWidth = 20;
constexpr int kColourBarMargin = 70;
constexpr int kTitleHeight = 24;
constexpr int kMinImageHeight = 160;
// Normals within this angle vote for the same wall line.
constexpr double kNormalToleranceRadians = 10. * kPi / 180.;
// Gap along a wall line (m) that splits it into separate faces.
constexpr double kMaxGapAlongWall = 1.0;

cv::Vec3b Bgr(double celsius, const proto::ThermalOutputOptions& options) {
  const std::array<uint8_t, 3> rgb = RainbowColour(
      celsius, options.colour_scale_min(), options.colour_scale_max());
  return cv::Vec3b(rgb[2], rgb[1], rgb[0]);
}

// Adds a colour bar with labels on the right of 'image' (BGR).
cv::Mat WithColourBar(const cv::Mat& image, const std::string& title,
                      const proto::ThermalOutputOptions& options) {
  const int height = std::max(image.rows, kMinImageHeight);
  cv::Mat canvas(height + kTitleHeight, image.cols + kColourBarMargin + 40,
                 CV_8UC3, cv::Scalar(255, 255, 255));
  image.copyTo(canvas(cv::Rect(0, kTitleHeight, image.cols, image.rows)));
  cv::putText(canvas, title, cv::Point(4, kTitleHeight - 7),
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  const int bar_x = image.cols + 10;
  const int bar_top = kTitleHeight + 8;
  const int bar_height = height - 16;
  const double min = options.colour_scale_min();
  const double max = options.colour_scale_max();
  for (int y = 0; y < bar_height; ++y) {
    const double t = max - (max - min) * y / std::max(1, bar_height - 1);
    const cv::Vec3b colour = Bgr(t, options);
    for (int x = 0; x < kColourBarWidth; ++x) {
      canvas.at<cv::Vec3b>(bar_top + y, bar_x + x) = colour;
    }
  }
  for (int k = 0; k <= 3; ++k) {
    const double t = max - (max - min) * k / 3.;
    const int y = bar_top + (bar_height - 1) * k / 3;
    cv::putText(canvas, absl::StrFormat("%.0f C", t),
                cv::Point(bar_x + kColourBarWidth + 4, y + 4),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
  }
  return canvas;
}

}  // namespace

std::array<uint8_t, 3> RainbowColour(const double celsius, const double min,
                                     const double max) {
  double t = max > min ? (celsius - min) / (max - min) : 0.;
  if (!std::isfinite(t)) t = 0.;
  t = std::clamp(t, 0., 1.);
  // Hue from 240 degrees (blue) down to 0 (red), full saturation and value.
  const double hue = (1. - t) * 4.;  // sectors of 60 degrees
  const int sector = std::min(3, static_cast<int>(hue));
  const double f = hue - sector;
  double r = 0., g = 0., b = 0.;
  switch (sector) {
    case 0:
      r = 1.;
      g = f;
      b = 0.;
      break;  // red -> yellow
    case 1:
      r = 1. - f;
      g = 1.;
      b = 0.;
      break;  // yellow -> green
    case 2:
      r = 0.;
      g = 1.;
      b = f;
      break;  // green -> cyan
    default:
      r = 0.;
      g = 1. - f;
      b = 1.;
      break;  // cyan -> blue
  }
  const auto byte = [](double v) {
    return static_cast<uint8_t>(std::lround(255. * v));
  };
  return {byte(r), byte(g), byte(b)};
}

// The frame of both files' points, in their header comments.
constexpr char kFrameComment[] =
    "map frame, z up, the floor at z = 0 (x, y: those of the poses the clouds "
    "were placed with, trajectory.tum's for thermal_map.ply)";

absl::Status WriteThermalMapPly(const std::string& path,
                                const std::vector<ThermalMapPoint>& points,
                                const proto::ThermalOutputOptions& options) {
  std::vector<float> x, y, z, temperature, views, stddev;
  std::vector<uint8_t> red, green, blue;
  for (const ThermalMapPoint& p : points) {
    x.push_back(p.position.x());
    y.push_back(p.position.y());
    z.push_back(p.position.z());
    temperature.push_back(p.temperature);
    const std::array<uint8_t, 3> rgb = RainbowColour(
        p.temperature, options.colour_scale_min(), options.colour_scale_max());
    red.push_back(rgb[0]);
    green.push_back(rgb[1]);
    blue.push_back(rgb[2]);
    views.push_back(static_cast<float>(p.num_views));
    stddev.push_back(p.standard_deviation);
  }
  io::PlyVertices vertices;
  for (const absl::Status& status :
       {vertices.AddFloatProperty("x", std::move(x)),
        vertices.AddFloatProperty("y", std::move(y)),
        vertices.AddFloatProperty("z", std::move(z)),
        vertices.AddFloatProperty("temperature", std::move(temperature)),
        vertices.AddUcharProperty("red", std::move(red)),
        vertices.AddUcharProperty("green", std::move(green)),
        vertices.AddUcharProperty("blue", std::move(blue)),
        vertices.AddFloatProperty("view_count", std::move(views)),
        vertices.AddFloatProperty("temperature_std", std::move(stddev))}) {
    if (!status.ok()) return status;
  }
  return io::WritePly(
      path, vertices,
      absl::StrFormat("thermal_slam thermal map: %s; temperature in degC, "
                      "colours on a fixed %g-%g degC rainbow",
                      kFrameComment, options.colour_scale_min(),
                      options.colour_scale_max()));
}

absl::Status WriteThermalMapPcd(const std::string& path,
                                const std::vector<ThermalMapPoint>& points,
                                const proto::ThermalOutputOptions& options) {
  std::string bytes = absl::StrCat(
      "# .PCD v0.7 - thermal_slam thermal map (temperature in degC)\n"
      "# ",
      kFrameComment,
      "\n"
      "VERSION 0.7\n"
      "FIELDS x y z temperature rgb view_count temperature_std\n"
      "SIZE 4 4 4 4 4 4 4\n"
      "TYPE F F F F F U F\n"
      "COUNT 1 1 1 1 1 1 1\n",
      "WIDTH ", points.size(), "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n",
      "POINTS ", points.size(), "\nDATA binary\n");
  const size_t header = bytes.size();
  constexpr size_t kPointSize = 7 * 4;
  bytes.resize(header + points.size() * kPointSize);
  char* out = bytes.data() + header;
  // Host byte order is little endian on every platform we build for (PCD
  // binary is host order; PCL assumes little endian).
  for (const ThermalMapPoint& p : points) {
    const std::array<uint8_t, 3> rgb = RainbowColour(
        p.temperature, options.colour_scale_min(), options.colour_scale_max());
    const uint32_t packed = (static_cast<uint32_t>(rgb[0]) << 16) |
                            (static_cast<uint32_t>(rgb[1]) << 8) | rgb[2];
    const uint32_t views = static_cast<uint32_t>(p.num_views);
    const float fields[5] = {p.position.x(), p.position.y(), p.position.z(),
                             p.temperature, 0.f};
    std::memcpy(out, fields, 16);
    std::memcpy(out + 16, &packed, 4);
    std::memcpy(out + 20, &views, 4);
    std::memcpy(out + 24, &p.standard_deviation, 4);
    out += kPointSize;
  }
  return io::WriteFileAtomically(path, bytes);
}

std::vector<WallFace> ExtractWallFaces(
    const std::vector<ThermalMapPoint>& points,
    const proto::ThermalOutputOptions& options) {
  const double tolerance = options.wall_line_tolerance();
  std::vector<bool> assigned(points.size(), false);
  // Votes: (normal angle bin, offset bin) -> count.
  const double angle_bin = kNormalToleranceRadians;
  std::map<std::pair<int, int>, int> votes;
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d n = points[i].normal.cast<double>();
    if (n.squaredNorm() < 0.5) {
      assigned[i] = true;
      continue;
    }
    const double angle = std::atan2(n.y(), n.x());
    const double offset = n.dot(points[i].position.head<2>().cast<double>());
    ++votes[{static_cast<int>(std::floor(angle / angle_bin)),
             static_cast<int>(std::floor(offset / tolerance))}];
  }
  std::vector<std::pair<int, std::pair<int, int>>> ranked;
  for (const auto& [bin, count] : votes) ranked.emplace_back(count, bin);
  std::sort(ranked.rbegin(), ranked.rend());
  const int min_points = static_cast<int>(options.min_wall_length() /
                                          options.elevation_resolution());
  std::vector<WallFace> faces;
  for (const auto& [count, bin] : ranked) {
    if (count < min_points) break;
    const double angle = (bin.first + 0.5) * angle_bin;
    const double offset = (bin.second + 0.5) * tolerance;
    const Eigen::Vector2d normal(std::cos(angle), std::sin(angle));
    // Refine the line from its members.
    std::vector<int> members;
    double offset_sum = 0.;
    Eigen::Vector2d normal_sum = Eigen::Vector2d::Zero();
    for (size_t i = 0; i < points.size(); ++i) {
      if (assigned[i]) continue;
      const Eigen::Vector2d n = points[i].normal.cast<double>();
      const Eigen::Vector2d p = points[i].position.head<2>().cast<double>();
      if (n.dot(normal) < std::cos(angle_bin)) continue;
      if (std::abs(normal.dot(p) - offset) > tolerance) continue;
      members.push_back(static_cast<int>(i));
      offset_sum += normal.dot(p);
      normal_sum += n;
    }
    if (static_cast<int>(members.size()) < min_points) continue;
    const Eigen::Vector2d line_normal = normal_sum.normalized();
    const Eigen::Vector2d tangent(-line_normal.y(), line_normal.x());
    const double line_offset = offset_sum / members.size();
    std::sort(members.begin(), members.end(), [&](int a, int b) {
      return tangent.dot(points[a].position.head<2>().cast<double>()) <
             tangent.dot(points[b].position.head<2>().cast<double>());
    });
    // Split at gaps.
    size_t begin = 0;
    for (size_t k = 1; k <= members.size(); ++k) {
      const bool split = k == members.size() ||
                         tangent.dot((points[members[k]].position -
                                      points[members[k - 1]].position)
                                         .head<2>()
                                         .cast<double>()) > kMaxGapAlongWall;
      if (!split) continue;
      const double u0 =
          tangent.dot(points[members[begin]].position.head<2>().cast<double>());
      const double u1 =
          tangent.dot(points[members[k - 1]].position.head<2>().cast<double>());
      if (u1 - u0 >= options.min_wall_length()) {
        WallFace face;
        face.normal = line_normal;
        face.start = line_offset * line_normal + u0 * tangent;
        face.end = line_offset * line_normal + u1 * tangent;
        face.points.assign(members.begin() + begin, members.begin() + k);
        for (const int i : face.points) assigned[i] = true;
        faces.push_back(std::move(face));
      }
      begin = k;
    }
  }
  std::sort(faces.begin(), faces.end(),
            [](const WallFace& a, const WallFace& b) {
              return (a.end - a.start).norm() > (b.end - b.start).norm();
            });
  return faces;
}

cv::Mat RenderWallElevation(const WallFace& wall,
                            const std::vector<ThermalMapPoint>& points,
                            const proto::ThermalOutputOptions& options) {
  const double resolution = options.elevation_resolution();
  const Eigen::Vector2d tangent = (wall.end - wall.start).normalized();
  double z_min = std::numeric_limits<double>::max();
  double z_max = std::numeric_limits<double>::lowest();
  for (const int i : wall.points) {
    z_min = std::min(z_min, static_cast<double>(points[i].position.z()));
    z_max = std::max(z_max, static_cast<double>(points[i].position.z()));
  }
  const int width =
      static_cast<int>(std::ceil((wall.end - wall.start).norm() / resolution)) +
      1;
  const int height =
      static_cast<int>(std::ceil((z_max - z_min) / resolution)) + 1;
  cv::Mat sum(height, width, CV_64FC1, cv::Scalar(0.));
  cv::Mat count(height, width, CV_32SC1, cv::Scalar(0));
  for (const int i : wall.points) {
    const ThermalMapPoint& p = points[i];
    const double u =
        tangent.dot(p.position.head<2>().cast<double>() - wall.start);
    const int x =
        std::clamp(static_cast<int>(std::lround(u / resolution)), 0, width - 1);
    const int y = std::clamp(
        static_cast<int>(std::lround((z_max - p.position.z()) / resolution)), 0,
        height - 1);
    sum.at<double>(y, x) += p.temperature;
    ++count.at<int>(y, x);
  }
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(200, 200, 200));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const int n = count.at<int>(y, x);
      if (n > 0)
        image.at<cv::Vec3b>(y, x) = Bgr(sum.at<double>(y, x) / n, options);
    }
  }
  // Small walls are hard to read: scale up to a readable height.
  const int scale = std::max(1, kMinImageHeight / std::max(1, height));
  if (scale > 1) {
    cv::resize(image, image, cv::Size(width * scale, height * scale), 0, 0,
               cv::INTER_NEAREST);
  }
  const std::string title = absl::StrFormat(
      "wall (%.1f, %.1f) -> (%.1f, %.1f), height %.1f..%.1f m, %d points",
      wall.start.x(), wall.start.y(), wall.end.x(), wall.end.y(), z_min, z_max,
      static_cast<int>(wall.points.size()));
  return WithColourBar(image, title, options);
}

cv::Mat RenderTopView(const std::vector<ThermalMapPoint>& points,
                      const proto::ThermalOutputOptions& options) {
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
  const int width =
      static_cast<int>(std::ceil((max.x() - min.x()) / resolution)) + 1;
  const int height =
      static_cast<int>(std::ceil((max.y() - min.y()) / resolution)) + 1;
  cv::Mat sum(height, width, CV_64FC1, cv::Scalar(0.));
  cv::Mat count(height, width, CV_32SC1, cv::Scalar(0));
  for (const ThermalMapPoint& p : points) {
    const int x = std::clamp(
        static_cast<int>(std::lround((p.position.x() - min.x()) / resolution)),
        0, width - 1);
    // Image rows grow downwards, y grows upwards.
    const int y = std::clamp(
        static_cast<int>(std::lround((max.y() - p.position.y()) / resolution)),
        0, height - 1);
    sum.at<double>(y, x) += p.temperature;
    ++count.at<int>(y, x);
  }
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const int n = count.at<int>(y, x);
      if (n > 0)
        image.at<cv::Vec3b>(y, x) = Bgr(sum.at<double>(y, x) / n, options);
    }
  }
  const std::string title = absl::StrFormat(
      "thermal map from above: x %.1f..%.1f m, y %.1f..%.1f m (mean over "
      "height)",
      min.x(), max.x(), min.y(), max.y());
  return WithColourBar(image, title, options);
}

absl::Status WriteThermalMapOutputs(
    const std::string& output_dir, const std::vector<ThermalMapPoint>& points,
    const proto::ThermalOutputOptions& options) {
  const std::filesystem::path out(output_dir);
  absl::Status status =
      WriteThermalMapPly((out / "thermal_map.ply").string(), points, options);
  if (!status.ok()) return status;
  status =
      WriteThermalMapPcd((out / "thermal_map.pcd").string(), points, options);
  if (!status.ok()) return status;
  status = io::WritePng((out / "thermal_top_view.png").string(),
                        RenderTopView(points, options));
  if (!status.ok()) return status;
  const std::vector<WallFace> walls = ExtractWallFaces(points, options);
  for (size_t i = 0; i < walls.size(); ++i) {
    status = io::WritePng(
        (out / absl::StrFormat("thermal_wall_%02d.png", i)).string(),
        RenderWallElevation(walls[i], points, options));
    if (!status.ok()) return status;
  }
  return absl::OkStatus();
}

}  // namespace thermal
}  // namespace thermal_slam
