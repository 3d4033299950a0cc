#include "io/image_writer.h"

#include <filesystem>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "io/atomic_file.h"
#include "opencv2/imgcodecs.hpp"

namespace thermal_slam {
namespace io {

absl::Status WritePng(const std::string& path, const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U ||
      (image.channels() != 1 && image.channels() != 3)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "WritePng(", path, "): expected a non-empty 8-bit grey or BGR image"));
  }
  std::vector<uchar> buffer;
  if (!cv::imencode(".png", image, buffer)) {
    return absl::InternalError(absl::StrCat("cannot encode PNG for ", path));
  }
  return WriteFileAtomically(path, std::string(buffer.begin(), buffer.end()));
}

absl::Status WriteRosMap(const std::string& path_stem, const cv::Mat& occupancy,
                         const double resolution, const Eigen::Vector2d& origin,
                         const std::string& comment) {
  if (occupancy.empty() || occupancy.type() != CV_8UC1) {
    return absl::InvalidArgumentError(absl::StrCat(
        "WriteRosMap(", path_stem, "): expected an 8-bit grey image"));
  }
  std::string pgm =
      absl::StrFormat("P5\n%d %d\n255\n", occupancy.cols, occupancy.rows);
  for (int row = 0; row < occupancy.rows; ++row) {
    pgm.append(reinterpret_cast<const char*>(occupancy.ptr<uchar>(row)),
               static_cast<size_t>(occupancy.cols));
  }
  const absl::Status status = WriteFileAtomically(path_stem + ".pgm", pgm);
  if (!status.ok()) return status;
  const std::string image_name =
      std::filesystem::path(path_stem).filename().string();
  std::string yaml;
  if (!comment.empty()) {
    for (const absl::string_view line : absl::StrSplit(comment, '\n')) {
      absl::StrAppend(&yaml, "# ", line, "\n");
    }
  }
  absl::StrAppendFormat(
      &yaml,
      "image: %s.pgm\nresolution: %.6f\norigin: [%.6f, %.6f, 0.0]\nnegate: 0\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.196\n",
      image_name, resolution, origin.x(), origin.y());
  return WriteFileAtomically(path_stem + ".yaml", yaml);
}

}  // namespace io
}  // namespace thermal_slam
