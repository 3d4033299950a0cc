#include "io/relations_file.h"

#include <fstream>
#include <sstream>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"

namespace thermal_slam {
namespace io {

absl::StatusOr<std::vector<Relation>> ReadRelationsFile(
    const std::string& path) {
  std::ifstream stream(path);
  if (!stream)
    return absl::NotFoundError(
        absl::StrCat("cannot open relations file ", path));
  std::vector<Relation> relations;
  std::string line;
  int line_number = 0;
  while (std::getline(stream, line)) {
    ++line_number;
    const absl::string_view stripped = absl::StripAsciiWhitespace(line);
    if (stripped.empty() || stripped.front() == '#') continue;
    const std::vector<absl::string_view> fields =
        absl::StrSplit(stripped, absl::ByAnyChar(" \t"), absl::SkipEmpty());
    double values[8];
    bool ok = fields.size() == 8;
    for (size_t i = 0; ok && i < 8; ++i)
      ok = absl::SimpleAtod(fields[i], &values[i]);
    if (!ok) {
      return absl::InvalidArgumentError(absl::StrCat(
          path, ":", line_number,
          ": expected 8 numbers `t1 t2 x y z roll pitch yaw`, got \"", stripped,
          "\""));
    }
    relations.push_back(Relation{
        common::TimeFromSeconds(values[0]), common::TimeFromSeconds(values[1]),
        common::Rigid3d::FromRollPitchYaw(
            Eigen::Vector3d(values[2], values[3], values[4]), values[5],
            values[6], values[7])});
  }
  return relations;
}

}  // namespace io
}  // namespace thermal_slam
