#include "thermal_slam/thermal/thermal_map_export.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>

#include "Eigen/Eigenvalues"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "common/colour_map.h"
#include "common/math.h"
#include "io/atomic_file.h"
#include "io/image_writer.h"
#include "io/ply_writer.h"
#include "thermal_slam/thermal/thermal_map_pictures.h"

namespace thermal_slam {
namespace thermal {
namespace {

// Normals within this angle vote for the same wall line.
constexpr double kNormalToleranceRadians = 10. * common::kPi / 180.;
// Gap along a wall line (m) that splits it into separate faces.
constexpr double kMaxGapAlongWall = 1.0;

}  // namespace

// The frame of both files' points, in their header comments.
constexpr char kFrameComment[] =
    "map frame, z up, the floor at z = 0 (x, y: those of the poses the clouds "
    "were placed with, trajectory.tum's for thermal_map.ply)";

absl::Status WriteThermalMapPly(const std::string& path,
                                const std::vector<ThermalMapPoint>& points,
                                const proto::ThermalOutputOptions& options,
                                const std::string& extra_comment) {
  std::vector<float> x, y, z, temperature, views, stddev;
  std::vector<uint8_t> red, green, blue;
  for (const ThermalMapPoint& p : points) {
    x.push_back(p.position.x());
    y.push_back(p.position.y());
    z.push_back(p.position.z());
    temperature.push_back(p.temperature);
    const std::array<uint8_t, 3> rgb = common::ColourOf(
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
      absl::StrFormat(
          "thermal_slam thermal map: %s; temperature in degC, "
          "colours on a fixed %g-%g degC scale, dark blue to dark red",
          kFrameComment, options.colour_scale_min(),
          options.colour_scale_max()) +
          (extra_comment.empty() ? "" : "\n" + extra_comment));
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
    const std::array<uint8_t, 3> rgb = common::ColourOf(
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
    // Refine the line from its members: through their centroid, along their
    // principal direction (the mean of their normals can be off by a few
    // degrees, which tilts a long wall visibly off the map's), facing the
    // side their normals face.
    std::vector<int> members;
    Eigen::Vector2d normal_sum = Eigen::Vector2d::Zero();
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (size_t i = 0; i < points.size(); ++i) {
      if (assigned[i]) continue;
      const Eigen::Vector2d n = points[i].normal.cast<double>();
      const Eigen::Vector2d p = points[i].position.head<2>().cast<double>();
      if (n.dot(normal) < std::cos(angle_bin)) continue;
      if (std::abs(normal.dot(p) - offset) > tolerance) continue;
      members.push_back(static_cast<int>(i));
      normal_sum += n;
      centroid += p;
    }
    if (static_cast<int>(members.size()) < min_points) continue;
    centroid /= static_cast<double>(members.size());
    Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
    for (const int i : members) {
      const Eigen::Vector2d d =
          points[i].position.head<2>().cast<double>() - centroid;
      covariance += d * d.transpose();
    }
    const Eigen::Vector2d direction =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(covariance)
            .eigenvectors()
            .col(1);
    Eigen::Vector2d line_normal(-direction.y(), direction.x());
    if (line_normal.dot(normal_sum) < 0.) line_normal = -line_normal;
    const Eigen::Vector2d tangent(-line_normal.y(), line_normal.x());
    const double line_offset = line_normal.dot(centroid);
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

absl::Status WriteThermalMapOutputs(const std::string& output_dir,
                                    const std::vector<ThermalMapPoint>& points,
                                    const proto::ThermalOutputOptions& options,
                                    const OccupancyImage* occupancy,
                                    const std::string& ply_comment) {
  const std::filesystem::path out(output_dir);
  absl::Status status = WriteThermalMapPly((out / "thermal_map.ply").string(),
                                           points, options, ply_comment);
  if (!status.ok()) return status;
  status =
      WriteThermalMapPcd((out / "thermal_map.pcd").string(), points, options);
  if (!status.ok()) return status;
  const std::vector<WallFace> walls = ExtractWallFaces(points, options);
  status = io::WritePng((out / "thermal_top_view.png").string(),
                        RenderTopView(points, walls, options, occupancy));
  if (!status.ok()) return status;
  // Numbered like the top view. A folder of our own, emptied of older wall
  // pictures first: a file must never show another run's wall of that number.
  const std::filesystem::path folder = out / kWallPictureFolder;
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) {
    return absl::UnavailableError(
        absl::StrCat("cannot create ", folder.string(), ": ", error.message()));
  }
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (absl::StartsWith(name, "wall_") && absl::EndsWith(name, ".png")) {
      std::filesystem::remove(entry.path(), error);
    }
  }
  for (size_t i = 0; i < walls.size(); ++i) {
    const int number = static_cast<int>(i) + 1;
    status = io::WritePng(
        (folder / absl::StrFormat("wall_%02d.png", number)).string(),
        RenderWallElevation(walls[i], number, points, options));
    if (!status.ok()) return status;
  }
  return absl::OkStatus();
}

}  // namespace thermal
}  // namespace thermal_slam
