#include "io/ply_writer.h"

#include <cstring>
#include <fstream>
#include <sstream>

#include "absl/numeric/int128.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "io/atomic_file.h"

namespace thermal_slam {
namespace io {
namespace {

bool IsPlainWord(const std::string& name) {
  if (name.empty()) return false;
  for (const char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      return false;
  }
  return true;
}

}  // namespace

absl::Status PlyVertices::CheckNewColumn(const std::string& name,
                                         size_t size) const {
  if (!IsPlainWord(name)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "PLY property name '", name, "' must be letters, digits and '_'"));
  }
  for (const Property& property : properties_) {
    if (property.name == name) {
      return absl::InvalidArgumentError(
          absl::StrCat("PLY property '", name, "' added twice"));
    }
  }
  if (!properties_.empty() && size != num_vertices()) {
    return absl::InvalidArgumentError(
        absl::StrFormat("PLY property '%s' has %d values, the others %d", name,
                        size, num_vertices()));
  }
  return absl::OkStatus();
}

absl::Status PlyVertices::AddFloatProperty(const std::string& name,
                                           std::vector<float> values) {
  const absl::Status status = CheckNewColumn(name, values.size());
  if (!status.ok()) return status;
  properties_.push_back(Property{name, Type::kFloat, std::move(values), {}});
  return absl::OkStatus();
}

absl::Status PlyVertices::AddUcharProperty(const std::string& name,
                                           std::vector<uint8_t> values) {
  const absl::Status status = CheckNewColumn(name, values.size());
  if (!status.ok()) return status;
  properties_.push_back(Property{name, Type::kUchar, {}, std::move(values)});
  return absl::OkStatus();
}

size_t PlyVertices::num_vertices() const {
  return properties_.empty() ? 0 : properties_.front().size();
}

const std::vector<float>* PlyVertices::FloatProperty(
    const std::string& name) const {
  for (const Property& property : properties_) {
    if (property.name == name && property.type == Type::kFloat)
      return &property.floats;
  }
  return nullptr;
}

const std::vector<uint8_t>* PlyVertices::UcharProperty(
    const std::string& name) const {
  for (const Property& property : properties_) {
    if (property.name == name && property.type == Type::kUchar)
      return &property.uchars;
  }
  return nullptr;
}

std::string SerializePly(const PlyVertices& vertices,
                         const std::string& comment) {
  std::string header = "ply\nformat binary_little_endian 1.0\n";
  if (!comment.empty()) {
    // One comment line per line of 'comment'.
    for (absl::string_view line : absl::StrSplit(comment, '\n')) {
      std::string text(line);
      for (char& c : text) {
        if (c == '\r') c = ' ';
      }
      absl::StrAppend(&header, "comment ", text, "\n");
    }
  }
  absl::StrAppend(&header, "element vertex ", vertices.num_vertices(), "\n");
  size_t stride = 0;
  for (const auto& property : vertices.properties()) {
    const bool is_float = property.type == PlyVertices::Type::kFloat;
    absl::StrAppend(&header, "property ", is_float ? "float " : "uchar ",
                    property.name, "\n");
    stride += is_float ? 4 : 1;
  }
  absl::StrAppend(&header, "end_header\n");
  std::string bytes = header;
  const size_t begin = bytes.size();
  bytes.resize(begin + stride * vertices.num_vertices());
  char* out = bytes.data() + begin;
  // x86 and ARM Linux are little-endian, the byte order PLY asks for here.
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
                "little-endian host");
  for (size_t i = 0; i < vertices.num_vertices(); ++i) {
    for (const auto& property : vertices.properties()) {
      if (property.type == PlyVertices::Type::kFloat) {
        std::memcpy(out, &property.floats[i], 4);
        out += 4;
      } else {
        *out++ = static_cast<char>(property.uchars[i]);
      }
    }
  }
  return bytes;
}

absl::Status WritePly(const std::string& path, const PlyVertices& vertices,
                      const std::string& comment) {
  return WriteFileAtomically(path, SerializePly(vertices, comment));
}

absl::StatusOr<PlyVertices> ParsePly(const std::string& bytes,
                                     const std::string& name) {
  size_t position = 0;
  int line_number = 0;
  const auto next_line = [&](std::string* line) {
    const size_t end = bytes.find('\n', position);
    if (end == std::string::npos) return false;
    *line = bytes.substr(position, end - position);
    if (!line->empty() && line->back() == '\r') line->pop_back();
    position = end + 1;
    ++line_number;
    return true;
  };
  const auto error = [&](const std::string& what) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s: PLY header line %d: %s", name, line_number, what));
  };
  std::string line;
  if (!next_line(&line) || line != "ply") return error("expected 'ply'");
  struct Column {
    std::string name;
    PlyVertices::Type type;
  };
  std::vector<Column> columns;
  int64_t count = -1;
  bool in_vertex = false;
  bool format_seen = false;
  while (true) {
    if (!next_line(&line)) return error("header ends without 'end_header'");
    const std::vector<std::string> words =
        absl::StrSplit(line, ' ', absl::SkipEmpty());
    if (words.empty() || words[0] == "comment" || words[0] == "obj_info")
      continue;
    if (words[0] == "end_header") break;
    if (words[0] == "format") {
      if (words.size() != 3 || words[1] != "binary_little_endian") {
        return error(absl::StrCat("unsupported format '", line,
                                  "' (expected binary_little_endian 1.0)"));
      }
      format_seen = true;
    } else if (words[0] == "element") {
      if (words.size() != 3 || words[1] != "vertex" || count >= 0) {
        return error(absl::StrCat("unsupported element '", line,
                                  "' (expected one 'element vertex N')"));
      }
      if (!absl::SimpleAtoi(words[2], &count) || count < 0) {
        return error(absl::StrCat("bad vertex count '", words[2], "'"));
      }
      in_vertex = true;
    } else if (words[0] == "property") {
      if (!in_vertex || words.size() != 3) {
        return error(absl::StrCat("unexpected '", line, "'"));
      }
      if (words[1] == "float" || words[1] == "float32") {
        columns.push_back({words[2], PlyVertices::Type::kFloat});
      } else if (words[1] == "uchar" || words[1] == "uint8") {
        columns.push_back({words[2], PlyVertices::Type::kUchar});
      } else {
        return error(absl::StrCat("unsupported property type '", words[1],
                                  "' (expected float or uchar)"));
      }
    } else {
      return error(absl::StrCat("unexpected '", line, "'"));
    }
  }
  if (!format_seen) return error("no 'format' line");
  if (count < 0) return error("no 'element vertex' line");
  // Vertices without a property take no bytes: a huge count of them passed the
  // size check and looped for hours (found by the fuzzer).
  if (columns.empty() && count > 0) {
    return error(absl::StrCat("'element vertex ", count,
                              "' has no property (expected e.g. "
                              "'property float x')"));
  }
  size_t stride = 0;
  for (const Column& column : columns) {
    stride += column.type == PlyVertices::Type::kFloat ? 4 : 1;
  }
  // Compared by division: stride * count may not fit into 64 bits.
  const size_t available = bytes.size() - position;
  if (stride > 0 && static_cast<uint64_t>(count) > available / stride) {
    return absl::DataLossError(absl::StrFormat(
        "%s: PLY data truncated: %d vertices of %d bytes need %d bytes after "
        "the header (offset %d), the file has %d",
        name, count, stride,
        absl::uint128(static_cast<uint64_t>(count)) * stride, position,
        available));
  }
  std::vector<std::vector<float>> floats(columns.size());
  std::vector<std::vector<uint8_t>> uchars(columns.size());
  const char* in = bytes.data() + position;
  for (int64_t i = 0; i < count; ++i) {
    for (size_t c = 0; c < columns.size(); ++c) {
      if (columns[c].type == PlyVertices::Type::kFloat) {
        float value;
        std::memcpy(&value, in, 4);
        floats[c].push_back(value);
        in += 4;
      } else {
        uchars[c].push_back(static_cast<uint8_t>(*in++));
      }
    }
  }
  PlyVertices vertices;
  for (size_t c = 0; c < columns.size(); ++c) {
    const absl::Status status =
        columns[c].type == PlyVertices::Type::kFloat
            ? vertices.AddFloatProperty(columns[c].name, std::move(floats[c]))
            : vertices.AddUcharProperty(columns[c].name, std::move(uchars[c]));
    if (!status.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat(name, ": ", status.message()));
    }
  }
  return vertices;
}

absl::StatusOr<PlyVertices> ReadPly(const std::string& path) {
  std::ifstream stream(path, std::ios::binary);
  if (!stream)
    return absl::NotFoundError(absl::StrCat("cannot open '", path, "'"));
  std::stringstream buffer;
  buffer << stream.rdbuf();
  return ParsePly(buffer.str(), path);
}

}  // namespace io
}  // namespace thermal_slam
